//! p2's 6th-order filter for the effective wave of a 262 m ship in head seas (p2 Table 1,
//! eqs 7–11): coefficients, poles with natural frequency and damping, and the variance check.
//!
//! `cargo run --release -p pararoll-filter --example fit_p2_filter`

use pararoll_filter::{FitOptions, fit_filter};
use pararoll_spectra::{GrimEffectiveWave, Ittc, SpectralMoments};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let target = GrimEffectiveWave::new(Ittc::new(5.0, 9.99)?, 262.0, std::f64::consts::PI)?;
    let fit = fit_filter(&target, FitOptions::new(6))?;
    println!("alpha = {:?}", fit.filter.alpha());
    println!(
        "k = {:.5}, relative L2 error {:.3}",
        fit.filter.k(),
        fit.relative_l2_error
    );
    for p in fit.filter.poles() {
        println!(
            "pole {:+.4} {:+.4}i  |s| = {:.4} rad/s",
            p.re,
            p.im,
            p.natural_frequency_rad_s()
        );
    }
    let m0 = SpectralMoments::moment(&target, 0, None)?;
    println!(
        "variance: filter {:.4} m², spectrum {m0:.4} m²",
        fit.filter.output_variance_m2()?
    );
    Ok(())
}
