//! `pararoll hull` end to end on the shipped C11-class offsets (sliced from the DTC mesh), the
//! mesh itself, and slicing.

use std::process::Command;

fn offsets() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/c11_class_offsets.csv")
}

#[test]
fn particulars_gz_and_gm_wave() {
    let p = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args([
            "hull",
            "particulars",
            "--draught",
            "11.5",
            "--lpp-m",
            "262",
            "--gm",
            "1.965",
            "--offsets",
        ])
        .arg(offsets())
        .output()
        .unwrap();
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    let v: serde_json::Value = serde_json::from_slice(&p.stdout).unwrap();
    // Cb with Lpp = 262 m, not the 272 m span of the sections: the DTC's 0.661.
    assert!((v["cb"].as_f64().unwrap() - 0.661).abs() < 5e-3, "{v}");
    assert!((v["gm_m"].as_f64().unwrap() - 1.965).abs() < 1e-3);
    let gz = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args([
            "hull",
            "gz",
            "--draught",
            "11.5",
            "--lpp-m",
            "262",
            "--gm",
            "1.965",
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
            "--lpp-m",
            "262",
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

#[test]
fn mesh_route_slicing_and_gm_on_a_crest() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mesh = root.join("data/dtc/DTC-scaled.stl.gz");
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
    };
    let m = mesh.to_str().unwrap();
    // The DTC at full scale: published ∇ 173 467 m³ and Cb 0.661 with Lpp 355 m.
    let p = run(&[
        "hull",
        "particulars",
        "--mesh",
        m,
        "--mesh-scale",
        "59.407",
        "--lpp-m",
        "355",
        "--draught",
        "14.5",
        "--gm",
        "2",
    ]);
    assert_eq!(p["geometry"], "mesh");
    assert!(
        (p["volume_m3"].as_f64().unwrap() / 173_467.0 - 1.0).abs() < 5e-3,
        "{p}"
    );
    assert!((p["cb"].as_f64().unwrap() - 0.661).abs() < 5e-3, "{p}");
    // GM falls with a crest amidships (crest at x = Lpp/2 is point 20 of 41 over one λ).
    let w = run(&[
        "hull",
        "gm-wave",
        "--mesh",
        m,
        "--mesh-scale",
        "59.407",
        "--lpp-m",
        "355",
        "--draught",
        "14.5",
        "--gm",
        "2",
        "--height",
        "4",
        "--order",
        "4",
    ]);
    let calm = w["gm_calm_m"].as_f64().unwrap();
    let on_crest = w["gm_m"][20].as_f64().unwrap();
    assert!(on_crest < calm - 0.5, "{calm} -> {on_crest}");
    // Slicing writes offsets that read back, with the provenance comment before the header.
    let dir = std::env::temp_dir().join(format!("pararoll-slice-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("dtc.csv");
    let s = run(&[
        "hull",
        "slice",
        "--mesh",
        m,
        "--mesh-scale",
        "59.407",
        "--stations",
        "41",
        "--points",
        "30",
        "--write",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(s["stations"], 41);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("# sliced by"), "{}", &text[..80]);
    let q = run(&[
        "hull",
        "particulars",
        "--offsets",
        csv.to_str().unwrap(),
        "--lpp-m",
        "355",
        "--draught",
        "14.5",
        "--gm",
        "2",
    ]);
    assert!(
        (q["volume_m3"].as_f64().unwrap() / 173_467.0 - 1.0).abs() < 0.01,
        "{q}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn sizes_and_orders_out_of_range_are_refused_with_the_flag() {
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_pararoll"))
            .args(args)
            .arg("--offsets")
            .arg(offsets())
            .args(["--lpp-m", "262", "--draught", "11.5", "--gm", "1.965"])
            .output()
            .unwrap()
    };
    let out = run(&["hull", "gm-wave", "--height", "4", "--order", "0"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--order 0"));
    let out = run(&["hull", "gz", "--step-deg", "1e-308"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--step-deg 1e-308"));
}
