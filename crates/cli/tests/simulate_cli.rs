//! `pararoll simulate` with the shipped examples and with bad files.

use std::process::Command;

fn root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

#[test]
fn shipped_examples_run() {
    let pendulum = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["simulate", "--config"])
        .arg(root().join("examples/simulate_pendulum.toml"))
        .output()
        .unwrap();
    assert!(
        pendulum.status.success(),
        "{}",
        String::from_utf8_lossy(&pendulum.stderr)
    );
    let text = String::from_utf8(pendulum.stdout).unwrap();
    assert!(text.starts_with("realisation,t_s,phi_rad,phi_dot_rad_s\n"));
    // 600 s / 0.05 s = 12 000 steps, every 10th kept, plus the start.
    assert_eq!(text.lines().count(), 1 + 1201);
    let roll = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["simulate", "--config"])
        .arg(root().join("examples/simulate_roll_filter.toml"))
        .output()
        .unwrap();
    assert!(
        roll.status.success(),
        "{}",
        String::from_utf8_lossy(&roll.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&roll.stdout).unwrap();
    let r = v["realisations"].as_array().unwrap();
    assert_eq!(r.len(), 4);
    assert!(
        r.iter()
            .all(|x| x["roll_variance_rad2"].as_f64().unwrap() > 0.0)
    );
}

#[test]
fn bad_files_name_the_problem() {
    let dir = std::env::temp_dir();
    let cases = [
        (
            "unknown.toml",
            "duration_s = 10\ndt_s = 0.1\n[model]\nkind = \"mathieu\"\nb = 0\nc = 1\nd = 0\nomega = 1\ninitial = [1, 0]\nbogus = 1\n",
            "bogus",
        ),
        (
            "dt.toml",
            "duration_s = 10\ndt_s = 0\n[model]\nkind = \"mathieu\"\nb = 0\nc = 1\nd = 0\nomega = 1\ninitial = [1, 0]\n",
            "dt_s",
        ),
        (
            "many.toml",
            "duration_s = 10\ndt_s = 0.1\nrealisations = 3\n[model]\nkind = \"mathieu\"\nb = 0\nc = 1\nd = 0\nomega = 1\ninitial = [1, 0]\n",
            "random excitation",
        ),
        (
            "omega.toml",
            "duration_s = 10\ndt_s = 0.1\n[model]\nkind = \"mathieu\"\nb = 0\nc = 1\nd = 0\nomega = -1\ninitial = [1, 0]\n",
            "omega",
        ),
    ];
    for (name, body, needle) in cases {
        let path = dir.join(format!("pararoll-{}-{name}", std::process::id()));
        std::fs::write(&path, body).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
            .args(["simulate", "--config"])
            .arg(&path)
            .output()
            .unwrap();
        assert!(!out.status.success(), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{name}: {err}");
        let _ = std::fs::remove_file(path);
    }
}
