//! The `xtask` binary as `cargo xtask` runs it: its refusals come before any work, with exit
//! code 1 and the reason. (Building this test also builds the binary in the test profile,
//! which `.ci/run` then runs for the quick reproduction and the full-mode grids.)

use std::process::Command;

fn xtask(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn an_unknown_item_is_refused_with_the_list_of_ids() {
    let out = xtask(&["reproduce-figures", "--quick", "--only", "p9-nothing"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("matches no figure") && stderr.contains("p2-table4"),
        "{stderr}"
    );
}

#[test]
fn an_output_inside_the_repository_sources_is_refused() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = xtask(&[
        "reproduce-figures",
        "--quick",
        "--only",
        "p1-fig1.2",
        "--out",
        root.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("contains the input"), "{stderr}");
    assert!(root.join("data").is_dir() && root.join("crates").is_dir());
}
