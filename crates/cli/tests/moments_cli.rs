//! `pararoll moments` on the shipped Duffing example.

use std::process::Command;

#[test]
fn duffing_closure_improves_with_order() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/moments_duffing.toml");
    let run = |k: &str| -> f64 {
        let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
            .args(["moments", "--closure", k, "--config"])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["newton_converged"], serde_json::Value::Bool(true));
        v["second_moment"][0].as_f64().unwrap()
    };
    // Exact stationary E[x²] = 0.53674 (quadrature of the known density).
    let (k2, k4) = (run("2"), run("4"));
    assert!(
        (k4 - 0.53674).abs() < (k2 - 0.53674).abs(),
        "K=2 {k2}, K=4 {k4}"
    );
    let bad = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["moments", "--closure", "0", "--config"])
        .arg(&path)
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("closure order"));
}
