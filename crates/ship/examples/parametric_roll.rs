//! Cumulant-neglect closure of order 2, 3 and 4 on p2 eq 20 with restoring fitted to real
//! container-ship lines (examples/moments_roll_c11_class.toml): every root, its stability,
//! and the steady roll variance.
//!
//! `cargo run --release -p pararoll-ship --features closure,serde --example parametric_roll`

use std::time::Instant;

use pararoll_closure::{ClosedMomentSystem, SteadyStateOptions};
use pararoll_ship::{RollFilterParams, RollFilterStart};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let c = RollFilterParams {
        beta1: 3.64e-3,
        beta3: 4.25,
        omega0: 0.25032610785576037,
        gm_m: 1.965,
        gamma: [
            0.92223160868961,
            2.717172646314807,
            -4.768372186061043,
            2.325787960972929,
            -0.3902885592215802,
        ],
        rho: vec![
            0.5067800529675122,
            0.03696167555810305,
            -0.009462440343715996,
            -0.003102332263786892,
        ],
        alpha: vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140],
        k: 0.0459,
    }
    .check()?;
    let p = c.filter_stationary_covariance()?;
    for k in [2usize, 3, 4] {
        let t0 = Instant::now();
        let sys = ClosedMomentSystem::new(c.sde(), k)?;
        let start = |v: f64| {
            c.start(
                &sys,
                &RollFilterStart::Consistent {
                    roll_variance_rad2: v,
                    filter_covariance: p.clone(),
                    even_perturbation: 0.0,
                },
            )
        };
        let dt_s: f64 = std::env::var("DT")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(0.05);
        let options = SteadyStateOptions {
            dt_s,
            extra_starts: vec![start(0.0)?],
            ..SteadyStateOptions::default()
        };
        let roll = sys.moment_position(&[(0, 2)]).ok_or("no E[X1^2]")?;
        match sys.steady_state(&start(5f64.to_radians().powi(2))?, &options) {
            Ok(s) => {
                println!(
                    "K = {k} ({} equations): E[X1²] = {:.4e} rad² from {:?}; transient to {} s, stationary {} (peak-to-peak {:.1e}); {:.0} ms",
                    sys.len(),
                    s.moments[roll],
                    s.source,
                    s.transient_end_s,
                    s.stationary,
                    s.window_peak_to_peak,
                    1e3 * t0.elapsed().as_secs_f64()
                );
                for r in &s.roots {
                    println!(
                        "    root from {:?}: E[X1²] = {:.4e}, growth rate {:+.3e} 1/s, stable {}",
                        r.start, r.moments[roll], r.largest_growth_rate_per_s, r.stable
                    );
                }
                for n in &s.notes {
                    println!("    note: {n}");
                }
            }
            Err(e) => println!("K = {k}: {e}"),
        }
    }
    for k in [2usize, 3, 4] {
        let t0 = Instant::now();
        let s = c.upright_threshold_scale(k, 0.05, 20.0)?;
        println!(
            "K = {k}: the upright state turns mean-square unstable at {:?} × this sea's wave height ({:.0} ms)",
            s,
            1e3 * t0.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
