//! `pararoll mathieu` end to end.

use std::process::Command;

#[test]
fn characteristic_values_and_a_chart() {
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["mathieu", "characteristic", "--order", "1", "--q", "1"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // Abramowitz & Stegun table 20.1: a1(1) = 1.8591081, b1(1) = −0.1102488.
    assert!((v["a_n"].as_f64().unwrap() - 1.859_108_1).abs() < 1e-6);
    assert!((v["b_n"].as_f64().unwrap() + 0.110_248_8).abs() < 1e-6);
    let chart = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args([
            "mathieu",
            "chart",
            "--form",
            "ship",
            "--x",
            "1.9:2.1:3",
            "--y",
            "0.2:0.3:2",
            "--damping",
            "0.02",
        ])
        .output()
        .unwrap();
    assert!(
        chart.status.success(),
        "{}",
        String::from_utf8_lossy(&chart.stderr)
    );
    let text = String::from_utf8(chart.stdout).unwrap();
    assert_eq!(text.lines().count(), 7);
    // At ω = 2ω0 and p = 0.2 > 4μ/ω0 the motion is unstable.
    assert!(
        text.lines()
            .any(|l| l.starts_with("2,0.2,") && l.ends_with(",0")),
        "{text}"
    );
    let bad = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["mathieu", "chart", "--x", "3:1:5"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
}
