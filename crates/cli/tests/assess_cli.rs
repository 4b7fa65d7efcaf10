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
    // One roll-PDF figure per sea state, linked from the report.
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    for s in 0..2 {
        let name = format!("sea_state_{s}_roll_pdf");
        assert!(dir.join(format!("{name}.svg")).is_file());
        assert!(dir.join(format!("{name}.png")).is_file());
        assert!(report.contains(&format!("({name}.svg)")), "{report}");
        assert_eq!(v["sea_states"][s]["figure"], format!("{name}.svg"));
    }
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[ship]\noffsets = \"x.csv\"\ndraught_m = 1\ngm_m = 1\nroll_period_s = 10\nbeta1 = 0\nbeta3 = 0\nbogus = 2\n[[sea_states]]\nkind = \"ittc\"\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["assess", "--config"])
        .arg(&bad)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("bogus"));
    // Out-of-range values are named by their path in the file, before any work starts.
    let example = std::fs::read_to_string(root.join("examples/assess_c11_standin.toml")).unwrap();
    for (from, to, path) in [
        ("hs = 8.0", "hs = -8.0", "sea_states[1].hs"),
        ("closure = 2", "closure = 0", "analysis.closure"),
        (
            "roll_period_s = 25.1",
            "roll_period_s = 0",
            "ship.roll_period_s",
        ),
    ] {
        assert!(example.contains(from), "{from}");
        let broken = dir.join(format!("broken-{}.toml", path.len()));
        std::fs::write(&broken, example.replace(from, to)).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
            .args(["assess", "--config"])
            .arg(&broken)
            .output()
            .unwrap();
        let _ = std::fs::remove_file(&broken);
        assert!(!out.status.success());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(path), "{path}: {stderr}");
    }
    let _ = std::fs::remove_dir_all(dir);
}
