//! An assessment from TOML text (docs/assess.md): p2's sea state, the polynomial restoring of
//! a C11-class ship, closure order 3 and a short Monte Carlo; prints the rates and risks.
//!
//! `cargo run --release -p pararoll-assess --example assess_toml`

use pararoll_assess::Assessment;

const SPEC: &str = r#"
[ship]
lpp_m = 262.0
gm_m = 1.965
gamma = [0.922, 2.717, -4.768, 2.326, -0.390]
rho = [0.507, 0.037, -0.0095, -0.0031]
roll_period_s = 25.1
beta1 = 3.64e-3
beta3 = 4.25

[[sea_states]]
kind = "ittc"
hs = 5.0
t01 = 9.99

[analysis]
realisations = 4
duration_s = 600.0
thresholds_deg = [10.0, 20.0]
"#;

fn main() -> Result<(), pararoll_assess::AssessError> {
    let spec = Assessment::from_toml_str(SPEC)?;
    let result = spec.run(&pararoll_assess::ResolvedInputs::none(), None)?;
    let s = &result.sea_states[0];
    println!(
        "E[φ²]: Monte Carlo {:.4} rad², closure K=3 {:?} ({})",
        s.monte_carlo.e_x1_sq_rad2, s.closure.e_x1_sq_rad2, s.closure.state
    );
    for t in &s.thresholds {
        println!(
            "{}°: {} entries, rate {:.2}/h [{:.2}, {:.2}], risk over {} h {:.3}",
            t.threshold_deg,
            t.mc_entries,
            t.rate_per_h,
            t.rate_95[0],
            t.rate_95[1],
            result.exposure_h,
            t.risk_over_exposure
        );
    }
    Ok(())
}
