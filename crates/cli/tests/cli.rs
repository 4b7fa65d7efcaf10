//! The `pararoll` binary: output formats, agreement with the library, and error exits.

use std::process::{Command, Output};

use pararoll_spectra::{Ittc, SpectralMoments, Spectrum};

fn pararoll(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(args)
        .output()
        .expect("the pararoll binary runs")
}

#[test]
fn spectrum_prints_csv_that_matches_the_library() {
    let out = pararoll(&[
        "spectrum",
        "--kind",
        "ittc",
        "--hs",
        "5",
        "--t01",
        "9.99",
        "--omega",
        "0.2:1:0.1",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("omega_rad_s,s_m2s_rad"));
    let s = Ittc::new(5.0, 9.99).unwrap();
    let rows: Vec<(f64, f64)> = lines
        .map(|l| {
            let (a, b) = l.split_once(',').unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect();
    assert_eq!(rows.len(), 9);
    for (w, value) in rows {
        assert!(
            (value - s.density(w)).abs() <= 1e-12 * s.density(w).max(1e-300),
            "{w}"
        );
    }
}

#[test]
fn moments_are_json_with_null_for_divergent_ones() {
    let out = pararoll(&[
        "spectrum", "moments", "--kind", "ittc", "--hs", "5", "--t01", "9.99",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = SpectralMoments::of(&Ittc::new(5.0, 9.99).unwrap(), None).unwrap();
    assert!((v["m0_m2"].as_f64().unwrap() - m.m0()).abs() < 1e-12);
    assert!((v["t01_s"].as_f64().unwrap() - m.t01_s()).abs() < 1e-9);
    assert!(v["m4_m2_rad4_s4"].is_null());
    let with_cutoff = pararoll(&[
        "spectrum", "moments", "--kind", "pm", "--u10", "21", "--cutoff", "3",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&with_cutoff.stdout).unwrap();
    assert!(v["m4_m2_rad4_s4"].as_f64().unwrap() > 0.0);
}

#[test]
fn effective_wave_and_encounter_options_compose() {
    let out = pararoll(&[
        "spectrum",
        "--kind",
        "jonswap",
        "--hs",
        "5",
        "--tp",
        "10",
        "--effective-wave-length",
        "200",
        "--speed",
        "5",
        "--heading",
        "0",
        "--json",
        "--omega",
        "0.1:0.3:0.1",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 3);
}

#[test]
fn bad_input_exits_non_zero_naming_the_parameter() {
    let cases: [(&[&str], &str); 5] = [
        (
            &["spectrum", "--kind", "pm", "--hs", "-5", "--tp", "10"],
            "hs_m",
        ),
        (
            &[
                "spectrum", "--kind", "jonswap", "--hs", "5", "--tp", "10", "--gamma", "0.5",
            ],
            "gamma",
        ),
        (&["spectrum", "--kind", "pm", "--hs", "5"], "--hs and --tp"),
        (
            &[
                "spectrum", "--kind", "ittc", "--hs", "5", "--t01", "9", "--tp", "3",
            ],
            "--tp",
        ),
        (
            &[
                "spectrum", "--kind", "ittc", "--hs", "5", "--t01", "9", "--omega", "1:0:1",
            ],
            "STOP",
        ),
    ];
    for (args, needle) in cases {
        let out = pararoll(args);
        assert!(!out.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(out.stdout.is_empty());
    }
}
