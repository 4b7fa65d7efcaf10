//! `pararoll assess` on the shipped C11 stand-in example, and a bad field.

use std::process::Command;

#[test]
fn assess_runs_the_chain() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = std::env::temp_dir().join(format!("pararoll-assess-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["assess", "--config"])
        .arg(root.join("examples/assess_c11_standin.toml"))
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["sea_states"].as_array().unwrap().len(), 2);
    assert_eq!(v["operational"].as_array().unwrap().len(), 3);
    assert!(dir.join("report.md").is_file() && dir.join("result.json").is_file());
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[ship]\noffsets = \"x.csv\"\ndraught_m = 1\ngm_m = 1\nroll_period_s = 10\nbeta1 = 0\nbeta3 = 0\nbogus = 2\n[[sea_states]]\nkind = \"ittc\"\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["assess", "--config"])
        .arg(&bad)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("bogus"));
    let _ = std::fs::remove_dir_all(dir);
}
