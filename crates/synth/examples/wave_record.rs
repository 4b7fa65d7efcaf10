//! A three-hour JONSWAP record at 2 Hz, measured back: sample moments and the Welch PSD's
//! variance against the spectrum's (p1 eqs 1.22–1.25).
//!
//! `cargo run --release -p pararoll-synth --example wave_record`

use pararoll_spectra::{Discretisation, Jonswap, JonswapNormalisation, Spectrum};
use pararoll_synth::{AmplitudeRule, SampleMoments, Superposition};
use rand::SeedableRng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let sea = Jonswap::from_hs_tp(6.0, 11.0, 3.3, JonswapNormalisation::Exact)?;
    let bins = Discretisation::equal_energy(&sea, 1000)?;
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(7);
    let wave = Superposition::new(&bins, AmplitudeRule::Rayleigh, &mut rng);
    let eta = wave.sample_record(3.0 * 3600.0, 0.5)?;
    let m = SampleMoments::of(&eta)?;
    println!(
        "samples {}, variance {:.3} m² (spectrum {:.3} m²), skewness {:.3}, kurtosis {:.3}",
        eta.len(),
        m.variance,
        bins.spectrum_variance_m2(),
        m.skewness,
        m.kurtosis
    );
    println!(
        "S(ω) at the peak {:.3} m²·s/rad",
        sea.density(2.0 * std::f64::consts::PI / 11.0)
    );
    Ok(())
}
