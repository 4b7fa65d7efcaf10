//! `pararoll simulate` with the shipped examples and with bad files.

use std::process::Command;

fn root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `pararoll simulate --config <config>`, run to the end.
fn simulate(config: &std::path::Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(["simulate", "--config"])
        .arg(config)
        .output()
        .unwrap()
}

/// The stdout of a run that must succeed (its stderr in the failure message, after `what`).
fn stdout_of_success(out: std::process::Output, what: &str) -> String {
    assert!(
        out.status.success(),
        "{what}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn shipped_examples_run() {
    let pendulum = simulate(&root().join("examples/simulate_pendulum.toml"));
    let text = stdout_of_success(pendulum, "pendulum");
    assert!(text.starts_with("realisation,t_s,phi_rad,phi_dot_rad_s\n"));
    // 600 s / 0.05 s = 12 000 steps, every 10th kept, plus the start.
    assert_eq!(text.lines().count(), 1 + 1201);
    let roll = simulate(&root().join("examples/simulate_roll_filter.toml"));
    let v: serde_json::Value = serde_json::from_str(&stdout_of_success(roll, "roll")).unwrap();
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
        (
            "gm.toml",
            "duration_s = 10\ndt_s = 0.1\n[model]\nkind = \"roll\"\nbeta1 = 0\nbeta3 = 0\nomega0 = 0.25\ngm_m = 0\ngamma = [1, 0, 0, 0, 0]\nrho = [0.3]\ninitial = [0.1, 0]\n[model.excitation]\nkind = \"regular\"\namplitude_m = 1\nomega = 0.5\n",
            "gm_m",
        ),
        (
            "unstable.toml",
            "duration_s = 10\ndt_s = 0.1\n[model]\nkind = \"roll\"\nbeta1 = 0\nbeta3 = 0\nomega0 = 0.25\ngm_m = 2\ngamma = [1, 0, 0, 0, 0]\nrho = [0.3]\ninitial = [0.1, 0]\n[model.excitation]\nkind = \"filter\"\nalpha = [-1, 1]\nk = 1\n",
            "unstable",
        ),
    ];
    for (name, body, needle) in cases {
        let path = dir.join(format!("pararoll-{}-{name}", std::process::id()));
        std::fs::write(&path, body).unwrap();
        let out = simulate(&path);
        assert!(!out.status.success(), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{name}: {err}");
        let _ = std::fs::remove_file(path);
    }
}

/// The roll + filter summary (the library's lockstep ensemble) and the CSV rows (each path
/// stepped alone) are the same paths: the largest roll and the first exceedance agree to the
/// bit, realisation by realisation.
#[test]
fn the_summary_is_the_csv_paths() {
    let text = std::fs::read_to_string(root().join("examples/simulate_roll_filter.toml")).unwrap();
    let short = text
        .replace("duration_s = 600.0", "duration_s = 60.0")
        .replace("threshold_deg = 20.0", "threshold_deg = 6.0");
    let dir = std::env::temp_dir().join(format!("pararoll-sim-agree-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |output: &str| {
        let path = dir.join(format!("{output}.toml"));
        std::fs::write(
            &path,
            short.replace("output = \"summary\"", &format!("output = \"{output}\"")),
        )
        .unwrap();
        stdout_of_success(simulate(&path), output)
    };
    let summary: serde_json::Value = serde_json::from_str(&run("summary")).unwrap();
    let csv = run("csv");
    let crossed = summary["realisations"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["first_exceedance_s"].as_f64().is_some_and(|t| t > 1.0))
        .count();
    assert!(
        crossed > 0,
        "no realisation crosses 6° after the start: the check is empty"
    );
    for (i, r) in summary["realisations"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
    {
        // The rows after the start, every 20 steps: the summary observes the same states.
        let rows: Vec<(f64, f64)> = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect::<Vec<_>>())
            .filter(|f| f[0] == i.to_string() && f[1] != "0")
            .map(|f| (f[1].parse().unwrap(), f[2].parse().unwrap()))
            .collect();
        assert_eq!(rows.len(), 3_000, "realisation {i}");
        let max = rows.iter().map(|r| r.1.abs()).fold(0.0f64, f64::max);
        assert_eq!(
            r["max_roll_deg"].as_f64().unwrap(),
            max.to_degrees(),
            "realisation {i}"
        );
        let first = rows
            .iter()
            .find(|r| r.1.abs() > 6f64.to_radians())
            .map(|r| r.0);
        assert_eq!(r["first_exceedance_s"].as_f64(), first, "realisation {i}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// Each `[model]` kind reads through its library model's serde form (the spring-pendulums and
/// the tabulated roll model have no shipped example), and its rows have the model's states.
#[test]
fn every_model_kind_runs_from_its_table() {
    let head = "duration_s = 2\ndt_s = 0.01\nrecord_every = 100\n[model]\n";
    let cases = [
        (
            "spring-pendulum",
            "kind = \"spring-pendulum\"\nmass_kg = 10\npendulum_mass_kg = 1\nlength_m = 0.5\nstiffness_n_m = 400\nheave_damping = 0.1\nroll_damping = 0.01\namplitude_m = 0.01\nomega = 6\ninitial = [0, 0, 0.1, 0]\n",
            4,
        ),
        (
            "spring-double-pendulum",
            "kind = \"spring-double-pendulum\"\nmass_kg = 10\nstiffness_n_m = 400\nheave_damping = 0\npendulum_mass_kg = [1, 1]\nlength_m = [0.5, 0.4]\npendulum_damping = [0.01, 0.01]\ninitial = [0.01, 0, 0.1, 0, 0.1, 0]\n",
            6,
        ),
        (
            "table-roll",
            "kind = \"roll\"\nbeta1 = 0.01\nbeta3 = 0\nomega0 = 0.25\ngm_m = 2\nrestoring_table = { phi_rad = [0, 0.5, 1], gz_over_gm = [0, 0.45, 0.6] }\ngm_table = { y_m = [-2, 2], delta_gm_m = [0.5, -0.5] }\ninitial = [0.1, 0]\n[model.excitation]\nkind = \"regular\"\namplitude_m = 1\nomega = 0.5\n",
            2,
        ),
    ];
    let dir = std::env::temp_dir();
    for (name, model, states) in cases {
        let path = dir.join(format!("pararoll-{}-kind-{name}.toml", std::process::id()));
        std::fs::write(&path, format!("{head}{model}")).unwrap();
        let out = simulate(&path);
        let _ = std::fs::remove_file(&path);
        let text = stdout_of_success(out, name);
        let header = text.lines().next().unwrap();
        assert_eq!(header.split(',').count(), 2 + states, "{name}: {header}");
        // 200 steps, every 100th kept, plus the start.
        assert_eq!(text.lines().count(), 1 + 3, "{name}");
    }
}

/// A list of the wrong length is refused, not truncated (issue #24): the roll model's
/// `initial` and its `gamma`.
#[test]
fn lists_of_the_wrong_length_are_refused() {
    let head = "duration_s = 2\ndt_s = 0.01\nrecord_every = 100\n[model]\n";
    let roll = "kind = \"roll\"\nbeta1 = 0.01\nbeta3 = 0\nomega0 = 0.25\ngm_m = 2\nrho = [0.3]\n[model.excitation]\nkind = \"regular\"\namplitude_m = 1\nomega = 0.5\n";
    let dir = std::env::temp_dir();
    for (name, keys, word) in [
        (
            "initial",
            "gamma = [1, 0, 0, 0, 0]\ninitial = [0.1, 0, 99]\n",
            "initial",
        ),
        (
            "gamma",
            "gamma = [1, 0, 0, 0, 0, 99]\ninitial = [0.1, 0]\n",
            "gamma",
        ),
    ] {
        let path = dir.join(format!(
            "pararoll-{}-length-{name}.toml",
            std::process::id()
        ));
        std::fs::write(&path, format!("{head}{keys}{roll}")).unwrap();
        let out = simulate(&path);
        let _ = std::fs::remove_file(&path);
        assert!(!out.status.success(), "{name}");
        let e = String::from_utf8_lossy(&out.stderr);
        assert!(
            e.contains(word) && e.contains("allowed exactly"),
            "{name}: {e}"
        );
    }
}
