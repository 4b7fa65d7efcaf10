//! `pararoll moments` on the shipped Duffing example and on the parametric roll system.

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
        assert_eq!(v["steady"], "stable root", "{v}");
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

/// p2 eq 20 with real-lines restoring: K = 3 finds a stable rolling root and reports the
/// upright root as unstable; the legacy all-moments field is reported, not used; p2's start,
/// asked for explicitly, is used: at K = 3 it reaches the same root, at K = 4 it gives a typed
/// blow-up naming the violated inequality.
#[test]
fn parametric_roll_closure_reports_roots_and_stability() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let config = root.join("examples/moments_roll_c11_class.toml");
    let text = std::fs::read_to_string(&config).unwrap();
    let dir = std::env::temp_dir().join(format!("pararoll-moments-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // Coarser steps than the file's 0.01 s keep the test quick; the roots do not change.
    let quick = dir.join("quick.toml");
    std::fs::write(
        &quick,
        text.replace("dt_s = 0.01", "dt_s = 0.2")
            .replace("duration_s = 3000.0", "duration_s = 6000.0"),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["moments", "--closure", "3", "--config"])
        .arg(&quick)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("initial_moment"));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["steady"], "stable root", "{v}");
    let roll = v["second_moment"][0].as_f64().unwrap();
    assert!(roll > 0.02 && roll < 0.04, "E[X1²] = {roll}");
    let roots = v["roots"].as_array().unwrap();
    let upright = roots.iter().find(|r| r["from"] == "extra(0)").unwrap();
    assert_eq!(upright["stable"], false);
    assert!(upright["largest_growth_rate_per_s"].as_f64().unwrap() > 0.0);
    // p2's start, explicitly.
    let p2 = dir.join("p2.toml");
    let without: String = text
        .lines()
        .filter(|l| !l.starts_with("initial_moment"))
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(
        &p2,
        format!("{without}\n[start]\nkind = \"all_moments\"\nvalue = 0.001\n"),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["moments", "--closure", "3", "--config"])
        .arg(&p2)
        .output()
        .unwrap();
    // On this system p2's start is used as asked (no warning about `initial_moment`) and its
    // transient reaches the same stable rolling root as the consistent start.
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!String::from_utf8_lossy(&out.stderr).contains("initial_moment"));
    let w: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(w["steady"], "stable root", "{w}");
    let from_p2 = w["second_moment"][0].as_f64().unwrap();
    assert!((from_p2 / roll - 1.0).abs() < 1e-3, "{from_p2} vs {roll}");
    // At K = 4 the same start sends the moment equations astray within seconds: a typed
    // blow-up naming the first moment inequality it broke.
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["moments", "--closure", "4", "--config"])
        .arg(&p2)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("blew up at t =") && err.contains("first violated"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn threshold_map_from_an_assessment_file() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args([
            "moments",
            "threshold",
            "--closure",
            "2",
            "--t01-s",
            "6,10,16",
            "--froude",
            "0",
            "--config",
        ])
        .arg(root.join("examples/assess_scatter_polynomials.toml"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let hs: Vec<f64> = v["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["hs_threshold_m"].as_f64().unwrap_or(f64::INFINITY))
        .collect();
    assert_eq!(hs.len(), 3);
    assert!(
        hs[1] < hs[0] && hs[1] < hs[2],
        "lowest near the 2:1 resonance: {hs:?}"
    );
    let bad = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["moments", "threshold", "--froude", "0.9", "--config"])
        .arg(root.join("examples/assess_scatter_polynomials.toml"))
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("froude"));
}
