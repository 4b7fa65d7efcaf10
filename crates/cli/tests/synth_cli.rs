//! `pararoll synth`, `psd` and `stats` end to end.

use std::process::{Command, Output};

fn pararoll(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pararoll"))
        .args(args)
        .output()
        .expect("the pararoll binary runs")
}

fn temp_file(name: &str, contents: &[u8]) -> std::path::PathBuf {
    let path = std::env::temp_dir().join(format!("pararoll-{}-{name}", std::process::id()));
    std::fs::write(&path, contents).unwrap();
    path
}

#[test]
fn synth_then_stats_and_psd() {
    let args = [
        "synth",
        "--kind",
        "pm",
        "--hs",
        "4",
        "--tp",
        "9",
        "--method",
        "fft",
        "--components",
        "200",
        "--duration",
        "7200",
        "--dt",
        "0.5",
        "--seed",
        "7",
    ];
    let out = pararoll(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.starts_with(b"t_s,eta_m\n"));
    // Same seed, same record.
    assert_eq!(pararoll(&args).stdout, out.stdout);
    let file = temp_file("record.csv", &out.stdout);
    let stats = pararoll(&["stats", file.to_str().unwrap()]);
    assert!(
        stats.status.success(),
        "{}",
        String::from_utf8_lossy(&stats.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&stats.stdout).unwrap();
    assert_eq!(v["count"].as_u64(), Some(14_400));
    // Hs = 4 m: variance 1 m²; a 2-hour record of 200 components is within 10 %.
    assert!((v["variance"].as_f64().unwrap() - 1.0).abs() < 0.1, "{v}");
    let psd = pararoll(&["psd", file.to_str().unwrap(), "--segment", "512"]);
    assert!(
        psd.status.success(),
        "{}",
        String::from_utf8_lossy(&psd.stderr)
    );
    let text = String::from_utf8(psd.stdout).unwrap();
    assert!(text.starts_with("omega_rad_s,s_m2s_rad\n"));
    assert!(text.lines().count() > 100);
    let _ = std::fs::remove_file(file);
}

#[test]
fn analysis_rejects_bad_files() {
    let uneven = temp_file("uneven.csv", b"t_s,eta_m\n0,1\n1,2\n3,1\n");
    let out = pararoll(&["stats", uneven.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("uniformly spaced"));
    let garbage = temp_file("garbage.csv", b"t_s,eta_m\n0,1\n1,x\n");
    let out = pararoll(&["psd", garbage.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 3: eta_m `x` is not a number"));
    let out = pararoll(&[
        "synth", "--kind", "pm", "--hs", "4", "--tp", "9", "--dt", "0",
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("dt_s"));
    let _ = std::fs::remove_file(uneven);
    let _ = std::fs::remove_file(garbage);
}
