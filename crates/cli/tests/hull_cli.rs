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
    // Cb with Lpp = 262 m, not the 272 m span of the sections: the C11's 0.562 (the sliced
    // sections lose 0.2 % of the mesh's volume).
    assert!((v["cb"].as_f64().unwrap() - 0.562).abs() < 3e-3, "{v}");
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
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("--order") && stderr.contains("`order` = 0"),
        "{stderr}"
    );
    let out = run(&["hull", "gz", "--step-deg", "1e-308"]);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("--step-deg") && stderr.contains("`step_deg` = 1e-308"),
        "{stderr}"
    );
}

/// A closed box [x0, x0 + l] × [−b/2, b/2] × [z0, z0 + d] as an ASCII STL file in a fresh
/// temporary directory, wound outward.
fn box_stl(name: &str, x0: f64, l: f64, b: f64, z0: f64, d: f64) -> std::path::PathBuf {
    let c = |i: usize| -> [f64; 3] {
        [
            if i & 1 == 0 { x0 } else { x0 + l },
            if i & 2 == 0 { -0.5 * b } else { 0.5 * b },
            if i & 4 == 0 { z0 } else { z0 + d },
        ]
    };
    let faces = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let mut s = String::from("solid box\n");
    for f in faces {
        for t in [[f[0], f[1], f[2]], [f[0], f[2], f[3]]] {
            s.push_str("facet normal 0 0 0\nouter loop\n");
            for i in t {
                let p = c(i);
                s.push_str(&format!("vertex {} {} {}\n", p[0], p[1], p[2]));
            }
            s.push_str("endloop\nendfacet\n");
        }
    }
    s.push_str("endsolid box\n");
    let dir = std::env::temp_dir().join(format!("pararoll-hull-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.stl"));
    std::fs::write(&path, s).unwrap();
    path
}

fn pararoll(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(args)
        .output()
        .unwrap()
}

/// `hull particulars` of `mesh` at draught 4 m, GM 2 m, with `extra` flags: its ∇ (m³).
fn mesh_volume(mesh: &std::path::Path, extra: &[&str]) -> Result<f64, String> {
    let mut args = vec!["hull", "particulars", "--mesh", mesh.to_str().unwrap()];
    args.extend_from_slice(&["--draught", "4", "--gm", "2"]);
    args.extend_from_slice(extra);
    let out = pararoll(&args);
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    Ok(v["volume_m3"].as_f64().unwrap())
}

#[test]
fn the_mesh_flags_take_their_documented_forms() {
    // A 100 m × 20 m × 30 m box, keel 5 m up in the file: --mesh-origin-m 0,0,5 puts it on
    // the baseline; ∇ at 4 m draught is 8000 m³.
    let raised = box_stl("raised", 0.0, 100.0, 20.0, 5.0, 30.0);
    let v = mesh_volume(&raised, &["--lpp-m", "100", "--mesh-origin-m", "0,0,5"]).unwrap();
    assert!((v - 8000.0).abs() < 1e-6, "{v}");
    // Signed components after a comma-separated value, and the `=` form.
    let on_base = box_stl("base", 0.0, 100.0, 20.0, 0.0, 30.0);
    let v = mesh_volume(
        &on_base,
        &["--lpp-m", "100", "--mesh-origin-m=-5,0,0", "--ap-x-m", "5"],
    )
    .unwrap();
    assert!((v - 8000.0).abs() < 1e-6, "{v}");
    // --mesh-axes -x,y,z mirrors the box aft of x = 0.
    let v = mesh_volume(
        &on_base,
        &[
            "--lpp-m",
            "100",
            "--ap-x-m",
            "-100",
            "--mesh-axes",
            "-x,y,z",
        ],
    )
    .unwrap();
    assert!((v - 8000.0).abs() < 1e-6, "{v}");
    // A signed per-axis scale mirrors the same way; a single scalar scales all three axes.
    let v = mesh_volume(
        &on_base,
        &[
            "--lpp-m",
            "100",
            "--ap-x-m",
            "-100",
            "--mesh-scale",
            "-1,1,1",
        ],
    )
    .unwrap();
    assert!((v - 8000.0).abs() < 1e-6, "{v}");
    let small = box_stl("small", 0.0, 50.0, 10.0, 0.0, 15.0);
    let v = mesh_volume(&small, &["--lpp-m", "100", "--mesh-scale", "2"]).unwrap();
    assert!((v - 8000.0).abs() < 1e-6, "{v}");
    let v = mesh_volume(&small, &["--lpp-m", "100", "--mesh-scale", "2,2,2"]).unwrap();
    assert!((v - 8000.0).abs() < 1e-6, "{v}");
    // Wrong counts are refused with the flag and the allowed form.
    let e = mesh_volume(&on_base, &["--lpp-m", "100", "--mesh-origin-m", "0,0,0,99"]).unwrap_err();
    assert!(
        e.contains("--mesh-origin-m") && e.contains("exactly three"),
        "{e}"
    );
    let e = mesh_volume(&on_base, &["--lpp-m", "100", "--mesh-scale", "1,1"]).unwrap_err();
    assert!(
        e.contains("--mesh-scale") && e.contains("one factor or three"),
        "{e}"
    );
    let e = mesh_volume(&on_base, &["--lpp-m", "100", "--mesh-scale", "0"]).unwrap_err();
    assert!(e.contains("scale[0]"), "{e}");
    for p in [raised, on_base, small] {
        let _ = std::fs::remove_dir_all(p.parent().unwrap());
    }
}

#[test]
fn the_help_shows_one_placeholder_per_value_and_names_meshes() {
    let help = |args: &[&str]| String::from_utf8(pararoll(args).stdout).unwrap();
    let particulars = help(&["hull", "particulars", "--help"]);
    assert!(
        particulars.contains("--mesh-origin-m <X,Y,Z>") && !particulars.contains("<X,Y,Z> <X,Y,Z>"),
        "{particulars}"
    );
    assert!(
        particulars.contains("--mesh-scale <S|SX,SY,SZ>"),
        "{particulars}"
    );
    assert!(particulars.contains("--mesh-axes <AXES>"), "{particulars}");
    let hull = help(&["hull", "--help"]);
    assert!(hull.contains("mesh") && hull.contains("STL"), "{hull}");
    let top = help(&["--help"]);
    assert!(top.contains("STL"), "{top}");
}

#[test]
fn nonsense_geometry_and_steep_waves_are_refused_with_the_reason() {
    let on_base = box_stl("nonsense", 0.0, 100.0, 20.0, 0.0, 30.0);
    // --lpp-m 1e-3 gave Cb 234 480.
    let e = mesh_volume(&on_base, &["--lpp-m", "1e-3"]).unwrap_err();
    assert!(e.contains("lpp_m") && e.contains("hull's length"), "{e}");
    // A scale 1000 times too large (59407 for 59.407).
    let e = mesh_volume(&on_base, &["--lpp-m", "100", "--mesh-scale", "1000"]).unwrap_err();
    assert!(e.contains("lpp_m"), "{e}");
    // Swapped axes: 20 m long and 100 m broad.
    let e = mesh_volume(
        &on_base,
        &["--lpp-m", "20", "--ap-x-m", "-10", "--mesh-axes", "y,x,z"],
    )
    .unwrap_err();
    assert!(e.contains("beam_m"), "{e}");
    // The keel 10 m below the baseline.
    let e = mesh_volume(&on_base, &["--lpp-m", "100", "--mesh-origin-m", "0,0,10"]).unwrap_err();
    assert!(e.contains("keel"), "{e}");
    // A steepness of 4000 (H = 4000 λ).
    let out = pararoll(&[
        "hull",
        "gm-wave",
        "--mesh",
        on_base.to_str().unwrap(),
        "--lpp-m",
        "100",
        "--draught",
        "4",
        "--gm",
        "2",
        "--height",
        "400000",
        "--order",
        "4",
    ]);
    assert!(!out.status.success());
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("steepness") && e.contains("1/7"), "{e}");
    let _ = std::fs::remove_dir_all(on_base.parent().unwrap());
}

/// `hull slice --write` never destroys an input or a special file, and never takes the
/// user's own `*.partial` file as its temporary.
#[test]
fn slice_writes_never_replace_inputs_or_special_files() {
    let mesh = box_stl("slice-out", 0.0, 100.0, 20.0, 0.0, 10.0);
    let m = mesh.to_str().unwrap();
    let original = std::fs::read(&mesh).unwrap();
    let slice = |write: &str| pararoll(&["hull", "slice", "--mesh", m, "--write", write]);
    let r = slice(m);
    assert!(!r.status.success(), "the mesh itself accepted as --write");
    assert!(String::from_utf8_lossy(&r.stderr).contains("is the input"));
    assert_eq!(std::fs::read(&mesh).unwrap(), original);
    #[cfg(unix)]
    {
        let r = slice("/dev/full");
        let stderr = String::from_utf8_lossy(&r.stderr);
        assert!(
            !r.status.success() && stderr.contains("not a regular file"),
            "{stderr}"
        );
        use std::os::unix::fs::FileTypeExt as _;
        assert!(
            std::fs::symlink_metadata("/dev/full")
                .unwrap()
                .file_type()
                .is_char_device()
        );
    }
    let dir = mesh.parent().unwrap();
    let keep = dir.join("keep.partial");
    std::fs::write(&keep, "mine").unwrap();
    let out = dir.join("keep.csv");
    let r = slice(out.to_str().unwrap());
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert_eq!(std::fs::read_to_string(&keep).unwrap(), "mine");
    assert!(std::fs::read_to_string(&out).unwrap().contains("sliced by"));
    let _ = std::fs::remove_dir_all(dir);
}

/// `hull transform` with `args` (after the verb): its exit, stdout JSON (if any) and stderr.
fn transform(args: &[&str]) -> (bool, serde_json::Value, String) {
    let mut all = vec!["hull", "transform"];
    all.extend_from_slice(args);
    let out = pararoll(&all);
    let json = serde_json::from_slice(&out.stdout).unwrap_or(serde_json::Value::Null);
    (
        out.status.success(),
        json,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `hull particulars` of `args` (a hull and its Lpp and draught) at GM 2 m.
fn particulars_of(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["hull", "particulars", "--gm", "2"];
    all.extend_from_slice(args);
    let out = pararoll(&all);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir =
        std::env::temp_dir().join(format!("pararoll-transform-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn transform_of_offsets_reaches_the_target_cb_and_reads_back() {
    let dir = scratch_dir("offsets");
    let csv = dir.join("c11_cb060.csv");
    let o = offsets();
    let source = [
        "--offsets",
        o.to_str().unwrap(),
        "--lpp-m",
        "262",
        "--draught",
        "11.5",
    ];
    let (ok, v, e) = transform(
        &[
            &source[..],
            &["--cb", "0.6", "--write", csv.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(ok, "{e}");
    let (before, after) = (&v["before"], &v["after"]);
    let f = |x: &serde_json::Value| x.as_f64().unwrap();
    // The shipped offsets' own Cb (0.659 at Lpp 262 m when this was written) is not 0.6.
    assert!((f(&before["cb"]) - 0.6).abs() > 0.02, "{v}");
    assert!((f(&after["cb"]) - 0.6).abs() < 1e-6, "{v}");
    // LCB/Lpp kept; the volume falls with Cb (same Lpp, B, T).
    assert!((f(&after["lcb_from_ap_m"]) - f(&before["lcb_from_ap_m"])).abs() < 1e-6);
    let volumes = f(&after["volume_m3"]) / f(&before["volume_m3"]);
    assert!((volumes - 0.6 / f(&before["cb"])).abs() < 1e-6, "{v}");
    // Finer bodies have b < 0, fuller b > 0.
    let finer = f(&before["cb"]) > 0.6;
    for body in ["aft", "fore"] {
        assert_eq!(f(&v["shift"][body]["b"]) < 0.0, finer, "{v}");
    }
    assert_eq!(v["written"], csv.to_str().unwrap());
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.starts_with("# transformed by `pararoll hull transform` (Lackenby 1950) from")
            && text.contains("target Cb 0.6"),
        "{}",
        &text[..200]
    );
    // Read back: the full-precision CSV keeps Cb to well within 1e-3 (measured 0.6 to 1e-12).
    let p = particulars_of(&[
        "--offsets",
        csv.to_str().unwrap(),
        "--lpp-m",
        "262",
        "--draught",
        "11.5",
    ]);
    assert!((f(&p["cb"]) - 0.6).abs() < 1e-6, "{p}");
    assert!(
        (f(&p["volume_m3"]) / f(&after["volume_m3"]) - 1.0).abs() < 1e-9,
        "{p}"
    );
    // With an LCB in the output frame and an affine stretch to 300 m x 45 m x 13 m.
    let big = dir.join("big.csv");
    let (ok, v, e) = transform(
        &[
            &source[..],
            &[
                "--cb",
                "0.6",
                "--lcb-from-ap-m",
                "140",
                "--to-lpp-m",
                "300",
                "--to-beam-m",
                "45",
            ],
            &["--to-draught-m", "13", "--write", big.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(ok, "{e}");
    let p = particulars_of(&[
        "--offsets",
        big.to_str().unwrap(),
        "--lpp-m",
        "300",
        "--draught",
        "13",
    ]);
    for (key, want) in [("cb", 0.6), ("lcb_from_ap_m", 140.0), ("beam_m", 45.0)] {
        assert!((f(&p[key]) - want).abs() < 1e-6 * want, "{key}: {p}");
        assert!(
            (f(&v["after"][key]) - want).abs() < 1e-6 * want,
            "{key}: {v}"
        );
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn transform_refuses_unreachable_targets_naming_the_parameter() {
    let o = offsets();
    let dir = scratch_dir("refused");
    let out = dir.join("never.csv");
    let source = [
        "--offsets",
        o.to_str().unwrap(),
        "--lpp-m",
        "262",
        "--draught",
        "11.5",
    ];
    let (ok, _, e) = transform(
        &[
            &source[..],
            &["--cb", "0.2", "--write", out.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(!ok);
    // With the reachable range of this hull (measured [0.4803, 0.8380]).
    assert!(e.contains("`cb` = 0.2") && e.contains("allowed [0."), "{e}");
    let (ok, _, e) = transform(
        &[
            &source[..],
            &[
                "--cb",
                "0.6",
                "--lcb-from-ap-m",
                "10",
                "--write",
                out.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    assert!(
        !ok && e.contains("lcb_from_ap_m") && e.contains("allowed ["),
        "{e}"
    );
    let (ok, _, e) = transform(
        &[
            &source[..],
            &[
                "--cb",
                "0.6",
                "--to-beam-m",
                "-3",
                "--write",
                out.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    assert!(!ok && e.contains("--to-beam-m -3"), "{e}");
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn transform_of_the_dtc_mesh_writes_a_readable_stl() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mesh = root.join("data/dtc/DTC-scaled.stl.gz");
    let dir = scratch_dir("mesh");
    let stl = dir.join("dtc_cb0562.stl");
    let dtc = ["--mesh", mesh.to_str().unwrap(), "--mesh-scale", "59.407"];
    let at = ["--lpp-m", "355", "--draught", "14.5"];
    let (ok, v, e) = transform(
        &[
            &dtc[..],
            &at,
            &["--cb", "0.562", "--write", stl.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(ok, "{e}");
    let f = |x: &serde_json::Value| x.as_f64().unwrap();
    assert_eq!(v["geometry"], "mesh");
    assert!((f(&v["after"]["cb"]) - 0.562).abs() < 1e-6, "{v}");
    let bytes = std::fs::read(&stl).unwrap();
    assert!(!bytes.starts_with(b"solid"), "binary STL");
    // Read back in hull axes (default mesh options): the f32 coordinates of binary STL keep
    // Cb to about 1e-8 (measured 0.562000006) and the volume to about 1e-8.
    let p = particulars_of(&[&["--mesh", stl.to_str().unwrap()][..], &at].concat());
    assert_eq!(p["geometry"], "mesh");
    assert!((f(&p["cb"]) - 0.562).abs() < 1e-6, "{p}");
    assert!(
        (f(&p["volume_m3"]) / f(&v["after"]["volume_m3"]) - 1.0).abs() < 1e-6,
        "{p}"
    );
    let before = particulars_of(&[&dtc[..], &at].concat());
    assert!(
        (f(&p["lcb_from_ap_m"]) - f(&before["lcb_from_ap_m"])).abs() < 1e-3,
        "{p}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn transform_never_writes_over_its_input() {
    let dir = scratch_dir("input");
    let copy = dir.join("c11.csv");
    std::fs::copy(offsets(), &copy).unwrap();
    let original = std::fs::read(&copy).unwrap();
    let c = copy.to_str().unwrap();
    let (ok, _, e) = transform(&[
        "--offsets",
        c,
        "--lpp-m",
        "262",
        "--draught",
        "11.5",
        "--cb",
        "0.6",
        "--write",
        c,
    ]);
    assert!(!ok && e.contains("is the input"), "{e}");
    assert_eq!(std::fs::read(&copy).unwrap(), original);
    let _ = std::fs::remove_dir_all(dir);
}
