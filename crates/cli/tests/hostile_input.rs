//! Hostile but realistic input, one case per class of failure found by hand (issue #17):
//! sizes that pass validation (panics, aborts), work inside documented ranges with no end or
//! progress, nonsense with exit 0, and unclear errors. Every case must finish within 20 s,
//! exit as stated, and say in its message what the user wrote.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The outcome of one run: exit code (None if killed), stdout, stderr.
struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Runs `pararoll args…`, killing it past 20 s (which fails the test: no case may run on).
/// Both pipes are drained while it runs, so a large output cannot stall it.
fn pararoll(args: &[&str]) -> Run {
    use std::io::Read as _;
    let mut child = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let drain = |mut pipe: Box<dyn std::io::Read + Send>| {
        std::thread::spawn(move || {
            let mut text = String::new();
            let _ = pipe.read_to_string(&mut text);
            text
        })
    };
    let stdout = drain(Box::new(child.stdout.take().unwrap()));
    let stderr = drain(Box::new(child.stderr.take().unwrap()));
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > Duration::from_secs(20) {
            child.kill().unwrap();
            panic!(
                "`pararoll {}` ran past 20 s without finishing or refusing",
                args.join(" ")
            );
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    Run {
        code: status.code(),
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
    }
}

/// Exit 1 (an error, not a panic's 101 or an abort's signal) with every `words` in stderr.
fn refuses(args: &[&str], words: &[&str]) {
    let r = pararoll(args);
    assert_eq!(
        r.code,
        Some(1),
        "`{}`: exit {:?}\n{}",
        args.join(" "),
        r.code,
        r.stderr
    );
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    for w in words {
        assert!(
            r.stderr.contains(w),
            "`{}`: no `{w}` in\n{}",
            args.join(" "),
            r.stderr
        );
    }
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn example(name: &str) -> String {
    root().join("examples").join(name).display().to_string()
}

fn temp(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("pararoll-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::File::create(&path)
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    path.display().to_string()
}

/// A file from an example with `from` replaced by `to` (each must occur).
fn edited(example_name: &str, edits: &[(&str, &str)], name: &str) -> String {
    let mut text = std::fs::read_to_string(example(example_name)).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{from} not in {example_name}");
        text = text.replacen(from, to, 1);
    }
    temp(name, &text)
}

fn p2_filter_json() -> String {
    let r = pararoll(&[
        "filter",
        "fit",
        "--kind",
        "ittc",
        "--hs",
        "5",
        "--t01",
        "10",
        "--effective-wave-length",
        "262",
    ]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    temp("filter.json", &r.stdout)
}

#[test]
fn derived_sizes_are_refused_before_any_allocation() {
    let f = p2_filter_json();
    refuses(
        &[
            "filter",
            "simulate",
            "--coefficients",
            &f,
            "--duration",
            "1e308",
        ],
        &["--duration", "samples"],
    );
    refuses(
        &[
            "filter",
            "simulate",
            "--coefficients",
            &f,
            "--duration",
            "1e9",
        ],
        &["--duration", "at most"],
    );
    refuses(
        &[
            "filter",
            "simulate",
            "--coefficients",
            &f,
            "--duration",
            "1e6",
            "--scheme",
            "euler-maruyama",
            "--em-step",
            "1e-9",
        ],
        &["--em-step", "steps"],
    );
    let many = edited(
        "simulate_roll_filter.toml",
        &[("realisations = 4", "realisations = 1000000000")],
        "many.toml",
    );
    refuses(
        &["simulate", "--config", &many],
        &["realisations", "path-steps"],
    );
    refuses(
        &[
            "synth",
            "--kind",
            "pm",
            "--hs",
            "4",
            "--tp",
            "10",
            "--components",
            "100000000",
        ],
        &["components", "1e6"],
    );
    refuses(
        &[
            "hull",
            "gz",
            "--offsets",
            &example("c11_class_offsets.csv"),
            "--lpp-m",
            "262",
            "--draught",
            "11.5",
            "--gm",
            "1.965",
            "--step-deg",
            "1e-308",
        ],
        &["--step-deg"],
    );
    let dtc = root()
        .join("data/dtc/DTC-scaled.stl.gz")
        .display()
        .to_string();
    let slice = temp("slice.csv", "");
    refuses(
        &[
            "hull",
            "slice",
            "--mesh",
            &dtc,
            "--stations",
            "1000000000",
            "--write",
            &slice,
        ],
        &["stations", "10000"],
    );
    refuses(
        &[
            "hull",
            "gm-wave",
            "--offsets",
            &example("c11_class_offsets.csv"),
            "--lpp-m",
            "262",
            "--draught",
            "11.5",
            "--gm",
            "1.965",
            "--height",
            "4",
            "--order",
            "0",
        ],
        &["--order", "`order` = 0"],
    );
}

#[test]
fn closure_orders_whose_equations_explode_are_refused_with_the_count() {
    refuses(
        &[
            "moments",
            "--config",
            &example("moments_roll_filter.toml"),
            "--closure",
            "6",
        ],
        &["3002 moment equations", "order 4"],
    );
    let k8 = edited(
        "assess_scatter_polynomials.toml",
        &[("closure = 3", "closure = 8")],
        "k8.toml",
    );
    refuses(
        &["assess", "--config", &k8],
        &["analysis.closure = 8", "moment equations"],
    );
    let long = edited(
        "assess_scatter_polynomials.toml",
        &[("duration_s = 600.0", "duration_s = 1e308")],
        "long.toml",
    );
    refuses(&["assess", "--config", &long], &["path-steps"]);
}

#[test]
fn nonsense_is_an_error_not_exit_zero() {
    // A blown-up simulation never becomes a zero risk.
    let stiff = edited(
        "assess_scatter_polynomials.toml",
        &[
            ("beta3 = 4.25", "beta3 = 1e308"),
            // p2's protocol: a short run is enough to blow up.
            ("realisations = 4", "protocol = \"p2\"\nrealisations = 1"),
            ("duration_s = 600.0", "duration_s = 60.0"),
        ],
        "stiff.toml",
    );
    refuses(
        &["assess", "--config", &stiff],
        &["sea_states[0]", "roll left the physical range"],
    );
    let slow = edited(
        "assess_scatter_polynomials.toml",
        &[("roll_period_s = 25.1", "roll_period_s = 1e308")],
        "slow.toml",
    );
    refuses(
        &["assess", "--config", &slow],
        &["ship.roll_period_s = 1e308", "[1, 600] s"],
    );
    refuses(
        &[
            "spectrum", "--kind", "jonswap", "--hs", "4", "--tp", "10", "--gamma", "40",
        ],
        &["gamma", "exact"],
    );
    let gm = edited(
        "moments_roll_filter.toml",
        &[("gm_m = 1.965", "gm_m = -1.0")],
        "gm.toml",
    );
    refuses(
        &["moments", "--config", &gm, "--closure", "2"],
        &["gm_m", "upright"],
    );
    let w0 = edited(
        "moments_roll_filter.toml",
        &[("omega0 = 0.25033", "omega0 = 0.0")],
        "w0.toml",
    );
    refuses(&["moments", "--config", &w0, "--closure", "2"], &["omega0"]);
    let nan = edited(
        "simulate_roll_filter.toml",
        &[("initial = [0.08727, 0.0]", "initial = [nan, 0.0]")],
        "nan.toml",
    );
    refuses(&["simulate", "--config", &nan], &["model.initial[0] = NaN"]);
    // A deterministic run that blows up says so and exits non-zero after its rows.
    let blow = temp(
        "blow.toml",
        "duration_s = 2000.0\ndt_s = 0.01\nrecord_every = 100\noutput = \"csv\"\n[model]\nkind = \"mathieu\"\nb = 0.0\nc = 1.0\nd = 8.0\nomega = 2.0\ninitial = [0.1, 0.0]\n",
    );
    let r = pararoll(&["simulate", "--config", &blow]);
    assert_eq!(r.code, Some(1), "{}", r.stderr);
    assert!(r.stderr.contains("left the finite range"), "{}", r.stderr);
    assert!(
        r.stdout.starts_with("realisation,t_s,"),
        "the rows before the blow-up are kept"
    );
}

#[test]
fn readers_are_strict() {
    let headless = temp("headless.csv", "0,1\n0.5,2\n1.0,1\n");
    refuses(&["stats", &headless], &["looks like data", "t_s,eta_m"]);
    let codes = temp("codes.csv", "duration_h,event\n1.0,1\n2.0,2\n");
    refuses(
        &["risk", "waiting-times", &codes, "--max-duration-h", "10"],
        &["event = 2", "allowed 1", "or 0"],
    );
    let swapped = temp("swapped.csv", "event,duration_h\n1,2.0\n");
    refuses(
        &["risk", "waiting-times", &swapped, "--max-duration-h", "10"],
        &["`event`: expected `duration_h`"],
    );
    let half = temp("half.csv", "duration_h,event\n1.0,0.5\n");
    refuses(
        &["risk", "waiting-times", &half, "--max-duration-h", "10"],
        &["event = 0.5"],
    );
    let extra = temp("extra.csv", "duration_h,event\n1.0,1,7\n");
    refuses(
        &["risk", "waiting-times", &extra, "--max-duration-h", "10"],
        &["line 2: 3 field(s)"],
    );
    let same = temp(
        "same.csv",
        &format!("roll_max_deg\n{}", "12.5\n".repeat(50)),
    );
    refuses(
        &["risk", "extremes", &same, "--method", "gev"],
        &["no spread"],
    );
}

#[test]
fn a_tampered_shard_is_refused() {
    let config = edited(
        "simulate_roll_filter.toml",
        &[("duration_s = 600.0", "duration_s = 5.0")],
        "shard.toml",
    );
    let r = pararoll(&["simulate", "--config", &config, "--shard", "0/1"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let good = temp("good-shard.json", &r.stdout);
    let merged = pararoll(&["merge", &good]);
    assert_eq!(merged.code, Some(0), "{}", merged.stderr);
    let negative = r
        .stdout
        .replacen("\"roll_variance_rad2\": ", "\"roll_variance_rad2\": -", 1);
    refuses(
        &["merge", &temp("negative.json", &negative)],
        &["realisations[0]", "roll_variance_rad2"],
    );
    let string = r.stdout.replacen(
        "\"max_roll_deg\": ",
        "\"max_roll_deg\": \"x\", \"was\": ",
        1,
    );
    refuses(
        &["merge", &temp("string.json", &string)],
        &["realisations[0] is not a realisation record"],
    );
}

#[test]
fn errors_name_the_cause_and_the_flag() {
    // The documented pipeline at T01 = 10 s (exact discretisation of a near-singular Q).
    let f = p2_filter_json();
    let r = pararoll(&[
        "filter",
        "simulate",
        "--coefficients",
        &f,
        "--duration",
        "60",
    ]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let beam = [
        "filter",
        "fit",
        "--kind",
        "ittc",
        "--hs",
        "5",
        "--t01",
        "9.99",
        "--effective-wave-length",
        "262",
        "--heading",
        "90",
    ];
    refuses(&beam, &["beam seas", "effective wave vanishes"]);
    // Messages say each cause once.
    let r = pararoll(&beam);
    assert_eq!(
        r.stderr.matches("effective wave vanishes").count(),
        1,
        "{}",
        r.stderr
    );
    // Following seas at speed: the encounter spectrum folds towards ωe = 0. The fit keeps its
    // stability margin (it once failed with a pole on the axis, and the run was refused), so
    // the assessment runs, and a sea state whose fit presses on the margin is flagged.
    let following = edited(
        "assess_scatter_polynomials.toml",
        &[
            ("heading_deg = 180.0", "heading_deg = 0.0"),
            ("speed_m_s = 0.0", "speed_m_s = 5.0"),
            // p2's protocol: the fit's flag is the point here, not the statistics.
            ("realisations = ", "protocol = \"p2\"\nrealisations = 2 #"),
            ("duration_s = ", "duration_s = 600.0 #"),
        ],
        "following.toml",
    );
    let r = pararoll(&["assess", "--config", &following]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let flagged: Vec<bool> = v["sea_states"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["filter"]["at_stability_margin"].as_bool().unwrap())
        .collect();
    assert_eq!(flagged.len(), 5);
    assert_eq!(
        r.stderr.matches("stability margin").count(),
        flagged.iter().filter(|f| **f).count(),
        "one warning per flagged sea state: {}",
        r.stderr
    );
    refuses(&["mathieu", "chart", "--damping", "-1"], &["--damping -1"]);
    refuses(
        &["mathieu", "chart", "--x", "0:10:2000", "--y", "0:5:2000"],
        &["4000000 points", "250000"],
    );
    let r = pararoll(&["mathieu", "chart", "--x", "-1:10:12", "--y", "0:5:3"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert_eq!(r.stdout.lines().count(), 1 + 12 * 3);
}

#[test]
fn a_closed_pipe_is_quiet() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args([
            "spectrum", "--kind", "jonswap", "--hs", "4", "--tp", "10", "--json",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 1];
    use std::io::Read as _;
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
