//! `pararoll assess` on the shipped C11-class example (real lines, mesh route), and bad fields.

use std::process::Command;

#[test]
fn assess_runs_the_chain() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = std::env::temp_dir().join(format!("pararoll-assess-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["assess", "--config"])
        .arg(root.join("examples/assess_c11_class.toml"))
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
    // The sea-state headings name the period, speed and heading; E[φ²] has its r.m.s. in deg.
    for heading in [
        "### Sea state 0: ittc, Hs 5 m, T01 9.99 s, speed 0 m/s (Fn 0.000), heading 180° (head seas)",
        "### Sea state 1: ittc, Hs 8 m, T01 11 s, speed 0 m/s",
    ] {
        assert!(report.contains(heading), "{heading}: {report}");
    }
    assert!(report.contains("rad² (r.m.s. roll "), "{report}");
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
    let example = std::fs::read_to_string(root.join("examples/assess_c11_class.toml")).unwrap();
    for (from, to, path) in [
        ("hs = 8.0", "hs = -8.0", "sea_states[1].hs"),
        ("closure = 3", "closure = 0", "analysis.closure"),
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

/// Runs `pararoll assess --config <dir>/<name>` with `text` and returns the JSON result or
/// the error message.
fn assess(dir: &std::path::Path, name: &str, text: &str) -> Result<serde_json::Value, String> {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["assess", "--config"])
        .arg(&path)
        .output()
        .unwrap();
    if out.status.success() {
        Ok(serde_json::from_slice(&out.stdout).unwrap())
    } else {
        Err(String::from_utf8_lossy(&out.stderr).into_owned())
    }
}

fn list(v: &serde_json::Value) -> String {
    let items: Vec<String> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|c| format!("{:?}", c.as_f64().unwrap()))
        .collect();
    format!("[{}]", items.join(", "))
}

#[test]
fn polynomial_route_reproduces_the_offsets_route_and_scatter_expands() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = std::env::temp_dir().join(format!("pararoll-assess-routes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(
        root.join("examples/c11_class_offsets.csv"),
        dir.join("c11_class_offsets.csv"),
    )
    .unwrap();
    let damping = "roll_period_s = 25.1\nbeta1 = 3.64e-3\nbeta3 = 4.25\n";
    let rest = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n\n[analysis]\nrealisations = 2\nduration_s = 120.0\nseed = 3\n";
    let by_offsets = assess(
        &dir,
        "offsets.toml",
        &format!(
            "[ship]\noffsets = \"c11_class_offsets.csv\"\nlpp_m = 262.0\ndraught_m = 11.5\nkg_m = 18.12\n{damping}\n{rest}"
        ),
    )
    .unwrap();
    let ship = &by_offsets["ship"];
    assert_eq!(ship["restoring_from"], "sections");
    assert!(
        (ship["gm_m"].as_f64().unwrap() - 1.965).abs() < 0.01,
        "{ship}"
    );
    // The same ship as polynomials: the same roll model, so the same seeded results.
    let by_polynomials = assess(
        &dir,
        "polynomials.toml",
        &format!(
            "[ship]\nlpp_m = {:?}\ngm_m = {:?}\ngamma = {}\nrho = {}\n{damping}\n{rest}",
            ship["lpp_m"].as_f64().unwrap(),
            ship["gm_m"].as_f64().unwrap(),
            list(&ship["gamma"]),
            list(&ship["rho"]),
        ),
    )
    .unwrap();
    assert_eq!(by_polynomials["ship"]["restoring_from"], "polynomials");
    assert_eq!(
        by_polynomials["sea_states"][0]["monte_carlo"],
        by_offsets["sea_states"][0]["monte_carlo"]
    );
    assert_eq!(
        by_polynomials["sea_states"][0]["closure"],
        by_offsets["sea_states"][0]["closure"]
    );
    // A scatter diagram: zero cells are skipped, probabilities carried over.
    let scatter = "[scatter]\nkind = \"ittc\"\nhs_m = [3.0, 5.0]\nperiod_s = [8.0, 10.0]\nprobability = [[0.5, 0.0], [0.2, 0.3]]\n[analysis]\nprotocol = \"p2\"\nrealisations = 1\nduration_s = 60.0\nthresholds_deg = [10.0]\n";
    let polynomials = format!(
        "[ship]\nlpp_m = 262.0\ngm_m = 1.965\ngamma = {}\nrho = {}\n{damping}\n",
        list(&ship["gamma"]),
        list(&ship["rho"])
    );
    let v = assess(&dir, "scatter.toml", &format!("{polynomials}{scatter}")).unwrap();
    let states = v["sea_states"].as_array().unwrap();
    let cells: Vec<(f64, f64, f64)> = states
        .iter()
        .map(|s| {
            (
                s["hs"].as_f64().unwrap(),
                s["t01"].as_f64().unwrap(),
                s["probability"].as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(cells, [(3.0, 8.0, 0.5), (5.0, 8.0, 0.2), (5.0, 10.0, 0.3)]);
    // Conflicting and missing sources are named.
    let bad_rows = scatter.replace("[[0.5, 0.0], [0.2, 0.3]]", "[[0.5, 0.0]]");
    let err = assess(&dir, "bad_rows.toml", &format!("{polynomials}{bad_rows}")).unwrap_err();
    assert!(err.contains("scatter.probability"), "{err}");
    let both = format!(
        "[ship]\noffsets = \"c11_class_offsets.csv\"\nlpp_m = 262.0\ndraught_m = 11.5\ngm_m = 1.965\ngamma = [1.0, 0.0, 0.0, 0.0, 0.0]\n{damping}\n{scatter}"
    );
    let err = assess(&dir, "both.toml", &both).unwrap_err();
    assert!(err.contains("ship.gamma"), "{err}");
    let short = polynomials.replace("gamma = [", "gamma = [0.5, ");
    let err = assess(&dir, "short.toml", &format!("{short}{scatter}")).unwrap_err();
    assert!(err.contains("ship.gamma has 6 coefficients"), "{err}");
    let no_gm = polynomials.replace("gm_m = 1.965\n", "");
    let err = assess(&dir, "no_gm.toml", &format!("{no_gm}{scatter}")).unwrap_err();
    assert!(err.contains("ship.gm_m"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}

/// A run that fails after it started (every scatter cell's absurd period makes its filter fit
/// fail, after the fits were tried) leaves the earlier `--out` untouched, and leaves no
/// staging directory behind; a run where only one sea state fails succeeds, with that sea state
/// a diagnosed blank outside the operational rate.
#[test]
fn a_failed_run_leaves_earlier_output_untouched() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = std::env::temp_dir().join(format!("pararoll-assess-atomic-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let polynomials =
        std::fs::read_to_string(root.join("examples/assess_scatter_polynomials.toml"))
            .unwrap()
            .replace(
                "realisations = ",
                "# p2's protocol: these tests are about files, not statistics.\nprotocol = \"p2\"\nrealisations = 1 #",
            )
            .replace("duration_s = ", "duration_s = 60.0 #");
    let good = dir.join("good.toml");
    std::fs::write(&good, &polynomials).unwrap();
    let out_dir = dir.join("out");
    let run = |config: &std::path::Path| {
        Command::new(env!("CARGO_BIN_EXE_pararoll"))
            .args(["assess", "--config"])
            .arg(config)
            .arg("--out")
            .arg(&out_dir)
            .output()
            .unwrap()
    };
    let first = run(&good);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let snapshot = || -> Vec<(std::ffi::OsString, Vec<u8>)> {
        let mut files: Vec<_> = std::fs::read_dir(&out_dir)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                (e.file_name(), std::fs::read(e.path()).unwrap())
            })
            .collect();
        files.sort();
        files
    };
    let before = snapshot();
    let late = dir.join("late.toml");
    let broken = polynomials.replace("period_s = [8.0, 10.0, 12.0]", "period_s = [1e6, 2e6, 3e6]");
    assert_ne!(broken, polynomials);
    std::fs::write(&late, broken).unwrap();
    let failed = run(&late);
    let stderr = String::from_utf8_lossy(&failed.stderr);
    assert!(!failed.status.success(), "every sea state should fail");
    assert!(
        stderr.contains("sea_states[0]") && stderr.contains("filter fit"),
        "{stderr}"
    );
    assert!(before.len() >= 3, "result, report and figures");
    assert!(snapshot() == before, "the earlier output changed");
    // One absurd cell: a blank with its stage and reason, the rest assessed.
    let one = dir.join("one.toml");
    std::fs::write(
        &one,
        polynomials.replace(
            "period_s = [8.0, 10.0, 12.0]",
            "period_s = [8.0, 10.0, 1e6]",
        ),
    )
    .unwrap();
    // Everything is written, and the exit status says the result is incomplete.
    let partly = run(&one);
    let stderr = String::from_utf8_lossy(&partly.stderr);
    assert_eq!(partly.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("sea_states[4]") && stderr.contains("lower bounds"),
        "{stderr}"
    );
    let v: serde_json::Value = serde_json::from_slice(&partly.stdout).unwrap();
    let failed = v["failed_sea_states"].as_array().unwrap();
    assert_eq!(failed.len(), 1, "{failed:?}");
    assert_eq!(failed[0]["sea_state"], 4);
    assert_eq!(failed[0]["stage"], "filter fit");
    assert!(!failed[0]["reason"].as_str().unwrap().is_empty());
    assert_eq!(v["sea_states"].as_array().unwrap().len(), 4);
    // The failed cell's share of the scatter, and a rate marked as a lower bound.
    let missing = v["operational"][0]["failed_fraction"].as_f64().unwrap();
    assert!(missing > 0.0 && missing < 1.0, "{missing}");
    assert_eq!(v["operational"][0]["lower_bound"], true);
    let report = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(report.contains("failed"), "{report}");
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".partial-"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    let _ = std::fs::remove_dir_all(dir);
}

/// `--out` never deletes what the run did not create: the directory that holds the config or
/// the mesh, the config file itself, and a directory of the user's own files are refused
/// before any work, and every one of those files survives.
#[test]
fn out_never_deletes_the_users_files() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = std::env::temp_dir().join(format!("pararoll-assess-out-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let config = dir.join("ship.toml");
    let text = std::fs::read_to_string(root.join("examples/assess_scatter_polynomials.toml"))
        .unwrap()
        .replace(
                "realisations = ",
                "# p2's protocol: these tests are about files, not statistics.\nprotocol = \"p2\"\nrealisations = 1 #",
            )
        .replace("duration_s = ", "duration_s = 60.0 #");
    std::fs::write(&config, &text).unwrap();
    let theirs = dir.join("theirs");
    std::fs::create_dir_all(&theirs).unwrap();
    std::fs::write(theirs.join("notes.txt"), "mine").unwrap();
    let run = |out_dir: &std::path::Path| {
        Command::new(env!("CARGO_BIN_EXE_pararoll"))
            .args(["assess", "--config"])
            .arg(&config)
            .arg("--out")
            .arg(out_dir)
            .output()
            .unwrap()
    };
    for (target, why) in [
        (dir.clone(), "contains the input"),
        (config.clone(), "is the input"),
        (theirs.clone(), "no pararoll run wrote"),
    ] {
        let out = run(&target);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{}: accepted", target.display());
        assert!(stderr.contains(why), "{}: {stderr}", target.display());
    }
    assert_eq!(std::fs::read_to_string(&config).unwrap(), text);
    assert_eq!(
        std::fs::read_to_string(theirs.join("notes.txt")).unwrap(),
        "mine"
    );
    // A new directory is written, and the same run may replace its own output.
    let ours = dir.join("ours");
    for _ in 0..2 {
        let out = run(&ours);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    assert!(ours.join("result.json").is_file());
    let _ = std::fs::remove_dir_all(dir);
}
