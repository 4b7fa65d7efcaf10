//! `pararoll simulate --shard I/N` in separate processes, merged, equals the single run byte
//! for byte.

use std::process::Command;

#[test]
fn merged_shards_equal_the_single_run() {
    let dir = std::env::temp_dir().join(format!("pararoll-shards-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let config = dir.join("ensemble.toml");
    std::fs::write(
        &config,
        "duration_s = 120.0\ndt_s = 0.001\nseed = 9\nrealisations = 7\noutput = \"summary\"\n\
         [model]\nkind = \"roll\"\nbeta1 = 3.64e-3\nbeta3 = 4.25\nomega0 = 0.2503\ngm_m = 1.965\n\
         gamma = [1.0, -0.3, 0.0, 0.0, 0.0]\nrho = [0.35, 0.05]\ninitial = [0.08727, 0.0]\n\
         [model.excitation]\nkind = \"filter\"\nalpha = [0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140]\nk = 0.0459\n",
    )
    .unwrap();
    let bin = env!("CARGO_BIN_EXE_pararoll");
    let single = Command::new(bin)
        .args(["simulate", "--config"])
        .arg(&config)
        .output()
        .unwrap();
    assert!(
        single.status.success(),
        "{}",
        String::from_utf8_lossy(&single.stderr)
    );
    // Three shard processes at once.
    let children: Vec<_> = (0..3)
        .map(|i| {
            Command::new(bin)
                .args(["simulate", "--shard", &format!("{i}/3"), "--config"])
                .arg(&config)
                .stdout(std::process::Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    let mut parts = Vec::new();
    for (i, c) in children.into_iter().enumerate() {
        let out = c.wait_with_output().unwrap();
        assert!(out.status.success());
        let p = dir.join(format!("part{i}.json"));
        std::fs::write(&p, out.stdout).unwrap();
        parts.push(p);
    }
    parts.reverse();
    let merged = Command::new(bin)
        .arg("merge")
        .args(&parts)
        .output()
        .unwrap();
    assert!(
        merged.status.success(),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    assert_eq!(merged.stdout, single.stdout);
    // A missing shard is an error.
    let incomplete = Command::new(bin)
        .arg("merge")
        .args(&parts[..2])
        .output()
        .unwrap();
    assert!(!incomplete.status.success());
    let _ = std::fs::remove_dir_all(dir);
}
