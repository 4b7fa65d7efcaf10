//! `pararoll risk` end to end.

use std::process::Command;

fn pararoll(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn poisson_waiting_times_and_pdf_fit() {
    let v: serde_json::Value = serde_json::from_slice(
        &pararoll(&["risk", "poisson", "--rate", "0.01", "--exposure-h", "100"]).stdout,
    )
    .unwrap();
    assert!((v["probability"].as_f64().unwrap() - (1.0 - (-1.0f64).exp())).abs() < 1e-12);
    let dir = std::env::temp_dir();
    let w = dir.join(format!("pararoll-{}-w.csv", std::process::id()));
    std::fs::write(&w, "duration_h,event\n3.2,1\n10,0\n10,0\n7.5,1\n10,0\n").unwrap();
    let out = pararoll(&[
        "risk",
        "waiting-times",
        w.to_str().unwrap(),
        "--max-duration-h",
        "10",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((v["rate_per_h"].as_f64().unwrap() - 2.0 / 40.7).abs() < 1e-12);
    assert!(v["lower_per_h"].as_f64().unwrap() < v["rate_per_h"].as_f64().unwrap());
    let m = dir.join(format!("pararoll-{}-m.json", std::process::id()));
    std::fs::write(&m, r#"{"moments": [0.0, 0.035, 0.0, 0.0045, 0.0, 0.0009]}"#).unwrap();
    let out = pararoll(&[
        "risk",
        "pdf-fit",
        "--moments",
        m.to_str().unwrap(),
        "--family",
        "2",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let bad = dir.join(format!("pararoll-{}-bad.json", std::process::id()));
    std::fs::write(&bad, r#"{"moments": [1.0, 0.5]}"#).unwrap();
    let out = pararoll(&[
        "risk",
        "pdf-fit",
        "--moments",
        bad.to_str().unwrap(),
        "--family",
        "1",
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("E[X^2]"));
    assert!(
        !pararoll(&["risk", "poisson", "--rate", "-1", "--exposure-h", "1"])
            .status
            .success()
    );
    for f in [w, m, bad] {
        let _ = std::fs::remove_file(f);
    }
}
