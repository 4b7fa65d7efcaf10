//! `pararoll hull` end to end on the shipped stand-in offsets.

use std::process::Command;

fn offsets() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/c11_standin_offsets.csv")
}

#[test]
fn particulars_gz_and_gm_wave() {
    let p = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args([
            "hull",
            "particulars",
            "--draught",
            "11.5",
            "--kg",
            "14.9576",
            "--offsets",
        ])
        .arg(offsets())
        .output()
        .unwrap();
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let v: serde_json::Value = serde_json::from_slice(&p.stdout).unwrap();
    assert!((v["cb"].as_f64().unwrap() - 0.562).abs() < 1e-3);
    assert!((v["gm_m"].as_f64().unwrap() - 1.965).abs() < 1e-3);
    let gz = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args([
            "hull",
            "gz",
            "--draught",
            "11.5",
            "--kg",
            "14.9576",
            "--to-deg",
            "20",
            "--step-deg",
            "5",
            "--json",
            "--offsets",
        ])
        .arg(offsets())
        .output()
        .unwrap();
    assert!(
        gz.status.success(),
        "{}",
        String::from_utf8_lossy(&gz.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&gz.stdout).unwrap();
    assert_eq!(v["gz_m"].as_array().unwrap().len(), 5);
    assert_eq!(v["fit"]["gamma"].as_array().unwrap().len(), 5);
    let bad = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args([
            "hull",
            "particulars",
            "--draught",
            "-1",
            "--kg",
            "14",
            "--offsets",
        ])
        .arg(offsets())
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("draught_m"));
}
