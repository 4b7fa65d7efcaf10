//! `pararoll filter fit` and `pararoll filter simulate` end to end.

use std::process::{Command, Output};

fn pararoll(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(args)
        .output()
        .expect("the pararoll binary runs")
}

#[test]
fn fit_then_simulate() {
    let out = pararoll(&[
        "filter",
        "fit",
        "--order",
        "4",
        "--kind",
        "ittc",
        "--hs",
        "5",
        "--t01",
        "9.99",
        "--effective-wave-length",
        "262",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["alpha"].as_array().unwrap().len(), 4);
    assert!(
        v["poles"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p["re"].as_f64().unwrap() < 0.0)
    );
    assert!(v["relative_l2_error"].as_f64().unwrap() < 0.1);
    let path = std::env::temp_dir().join(format!("pararoll-{}-fit.json", std::process::id()));
    std::fs::write(&path, &out.stdout).unwrap();
    let sim = pararoll(&[
        "filter",
        "simulate",
        "--coefficients",
        path.to_str().unwrap(),
        "--dt",
        "0.5",
        "--duration",
        "100",
        "--seed",
        "2",
    ]);
    assert!(
        sim.status.success(),
        "{}",
        String::from_utf8_lossy(&sim.stderr)
    );
    let text = String::from_utf8(sim.stdout).unwrap();
    assert!(text.starts_with("t_s,x1\n"));
    assert_eq!(text.lines().count(), 201);
    let _ = std::fs::remove_file(path);
}

#[test]
fn bad_filter_requests_fail_with_a_message() {
    let odd = pararoll(&[
        "filter", "fit", "--order", "3", "--kind", "pm", "--hs", "3", "--tp", "9",
    ]);
    assert!(!odd.status.success());
    assert!(String::from_utf8_lossy(&odd.stderr).contains("order 3"));
    let band = pararoll(&[
        "filter", "fit", "--order", "2", "--kind", "pm", "--hs", "3", "--tp", "9", "--band",
        "1:0.5",
    ]);
    assert!(!band.status.success());
    assert!(String::from_utf8_lossy(&band.stderr).contains("band"));
    let path = std::env::temp_dir().join(format!("pararoll-{}-unstable.json", std::process::id()));
    std::fs::write(&path, br#"{"alpha": [-0.1, 1.0], "k": 1.0}"#).unwrap();
    let unstable = pararoll(&[
        "filter",
        "simulate",
        "--coefficients",
        path.to_str().unwrap(),
    ]);
    assert!(!unstable.status.success());
    assert!(String::from_utf8_lossy(&unstable.stderr).contains("unstable"));
    let _ = std::fs::remove_file(path);
}
