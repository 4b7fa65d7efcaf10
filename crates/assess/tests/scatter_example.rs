//! `examples/assess_scatter_10x10.toml`, the end-to-end speed case of docs/performance.md, is
//! what it says: 100 ITTC sea states whose probabilities sum to 1, 100 realisations × 1 h at
//! p2's dt (3.6e10 path-steps, inside the work budget) and a K = 3 closure.

use pararoll_assess::{Assessment, SeaStateKind};

#[test]
fn the_ten_by_ten_scatter_example_is_the_documented_case() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let text = std::fs::read_to_string(root.join("examples/assess_scatter_10x10.toml")).unwrap();
    let a = Assessment::from_toml_str(&text).unwrap();
    let states = a.sea_states();
    assert_eq!(states.len(), 100);
    assert!(
        states
            .iter()
            .all(|s| s.kind() == SeaStateKind::Ittc && s.probability() > 0.0)
    );
    let total: f64 = states.iter().map(|s| s.probability()).sum();
    assert!((total - 1.0).abs() < 1e-6, "probabilities sum to {total}");
    assert_eq!(a.analysis().closure(), 3);
    let dt = pararoll_assess::P2_DT_S;
    let path_steps =
        states.len() as f64 * a.analysis().realisations() as f64 * a.analysis().duration_s() / dt;
    assert!(
        (path_steps / 3.6e10 - 1.0).abs() < 1e-12,
        "{path_steps} path-steps"
    );
}

/// A 60 × 60 scatter (3600 sea states, each a filter fit and a closure before its Monte Carlo)
/// is refused before any work, with the count and the limit.
#[test]
fn a_scatter_beyond_the_sea_state_limit_is_refused() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let text = std::fs::read_to_string(root.join("examples/assess_scatter_10x10.toml")).unwrap();
    let head = &text[..text.find("[scatter]").expect("the example has a [scatter]")];
    let hs: Vec<String> = (0..60)
        .map(|i| format!("{:.2}", 0.5 + 0.1 * i as f64))
        .collect();
    let t: Vec<String> = (0..60)
        .map(|j| format!("{:.2}", 6.0 + 0.1 * j as f64))
        .collect();
    let row = format!("[{}]", vec!["1.0"; 60].join(", "));
    let rows = vec![row; 60].join(",\n");
    let scatter = format!(
        "[scatter]\nkind = \"ittc\"\nhs_m = [{}]\nperiod_s = [{}]\nprobability = [\n{rows}\n]\n",
        hs.join(", "),
        t.join(", ")
    );
    let tail = &text[text
        .find("[analysis]")
        .expect("the example has an [analysis]")..];
    let e = Assessment::from_toml_str(&format!("{head}{scatter}{tail}"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("sea states") && e.contains("3.600e3") && e.contains("1.000e3"),
        "{e}"
    );
}
