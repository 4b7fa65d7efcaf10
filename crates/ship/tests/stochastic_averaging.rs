//! Stochastic averaging of the roll amplitude (docs/theory.md, "Stochastic averaging (crate
//! pararoll-ship)"): the filter's spectral convention, the linear case against its closed
//! forms, the cubic-damping constant and amplitude law, monotonicity in the excitation, p2's
//! case, and a Monte Carlo of the full roll + filter Itô system.

use std::f64::consts::{PI, TAU};
use std::ops::ControlFlow;
use std::sync::OnceLock;

use nalgebra::Complex;
use pararoll_filter::{LinearFilter, StationarySampler};
use pararoll_integrate::{SdeScheme, SdeStepper, rk4_integrate};
use pararoll_ship::{
    AveragedRoll, DrivenRoll, ExcitationThresholds, GmVariation, Restoring, RollFilterSde,
    RollModel, ShapingFilter, ShipError, StochasticAveraging,
};
use proptest::prelude::*;
use rand::SeedableRng;

/// A filter held as plain coefficients.
#[derive(Debug, Clone)]
struct Coefficients {
    alpha: Vec<f64>,
    k: f64,
}

impl ShapingFilter for Coefficients {
    fn alpha(&self) -> &[f64] {
        &self.alpha
    }

    fn gain(&self) -> f64 {
        self.k
    }
}

/// p2 Table 1 (H1/3 = 5 m).
fn p2_filter() -> Coefficients {
    Coefficients {
        alpha: vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140],
        k: 0.0459,
    }
}

const P2_OMEGA0: f64 = TAU / 25.1;
const P2_GM_M: f64 = 1.965;

fn p2_model() -> RollModel {
    RollModel::new(
        3.64e-3,
        4.25,
        P2_OMEGA0,
        P2_GM_M,
        Restoring::OddPolynomial([1.0, 0.961, -1.625, 0.367, 0.0202]),
        GmVariation::Polynomial(vec![0.610, 0.031, -0.0030, -0.00013]),
    )
    .unwrap()
}

/// Linear GZ (GZ/GM = φ) and linear ΔGM = ρ1 y.
fn linear_model(beta1: f64, beta3: f64, omega0: f64, gm_m: f64, rho1: f64) -> RollModel {
    RollModel::new(
        beta1,
        beta3,
        omega0,
        gm_m,
        Restoring::OddPolynomial([1.0, 0.0, 0.0, 0.0, 0.0]),
        GmVariation::Polynomial(vec![rho1]),
    )
    .unwrap()
}

/// The filter crate's own one-sided density, |H(iω)|²/π.
fn filter_density(f: &LinearFilter, omega: f64) -> f64 {
    f.transfer(Complex::new(0.0, omega)).norm_sqr() / PI
}

fn rolling(r: AveragedRoll) -> (f64, f64, f64, Vec<(f64, f64)>) {
    match r {
        AveragedRoll::Rolling {
            mean_square_rad2,
            fourth_moment_rad4,
            kurtosis,
            amplitude_pdf,
            ..
        } => (
            mean_square_rad2,
            fourth_moment_rad4,
            kurtosis,
            amplitude_pdf,
        ),
        other => panic!("expected a rolling state, got {other:?}"),
    }
}

/// ln Γ(x) for x > 0 (Lanczos, g = 7, 9 terms; ~1e-15 relative).
fn ln_gamma(x: f64) -> f64 {
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return (PI / (PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let t = x + 7.5;
    let s: f64 = C[0] + (1..9).map(|i| C[i] / (x + i as f64)).sum::<f64>();
    0.5 * TAU.ln() + (x + 0.5) * t.ln() - t + s.ln()
}

/// The module uses the filter crate's convention: S_y one-sided, S_y = |H(iω)|²/π, and
/// ∫₀^∞ S_y dω equals the Lyapunov variance of the output.
#[test]
fn the_excitation_spectrum_is_the_filter_crates_one_sided_density() {
    let f = p2_filter();
    let lf = LinearFilter::new(f.alpha.clone(), f.k).unwrap();
    let sa = StochasticAveraging::new(&p2_model(), &f).unwrap();
    for w in [0.05, 0.2, 0.45, 0.5, 0.7, 2.0] {
        let rel = sa.excitation_spectrum_m2_s(w) / filter_density(&lf, w) - 1.0;
        assert!(rel.abs() < 1e-12, "ω = {w}: {rel}");
    }
    let integral = pararoll_numeric::integrate(
        |w| sa.excitation_spectrum_m2_s(w),
        0.0,
        f64::INFINITY,
        1e-11,
    )
    .unwrap()
    .value;
    let lyapunov = lf.output_variance_m2().unwrap();
    println!(
        "∫S = {integral:.10}, filter variance {lyapunov:.10}, module {:.10}",
        sa.excitation_variance_m2()
    );
    assert!((integral / lyapunov - 1.0).abs() < 1e-8);
    assert!((sa.excitation_variance_m2() / lyapunov - 1.0).abs() < 1e-10);
}

/// x″ + 2ζωx′ + ω²(1 + ε)x = 0 with ε = (ρ1/GM) y: the mean-square threshold is
/// π ω² Φ_ε(2ω) = 2ζω (crates/closure/tests/coloured_parametric.rs, Φ two-sided = S/2), the
/// almost-sure one is at twice that intensity, so √2 in the gain.
#[test]
fn linear_thresholds_match_the_closed_forms() {
    let (zeta, omega, gm, rho1) = (0.02, 1.0, 1.5, 0.6);
    let f = Coefficients {
        alpha: vec![0.5, 4.0],
        k: 0.2,
    };
    let model = linear_model(2.0 * zeta * omega, 0.0, omega, gm, rho1);
    let sa = StochasticAveraging::new(&model, &f).unwrap();
    let lf = LinearFilter::new(f.alpha.clone(), f.k).unwrap();
    // Φ_ε(2ω) at unit scale; it goes as s².
    let phi = 0.5 * (rho1 / gm).powi(2) * filter_density(&lf, 2.0 * omega);
    let closed_ms = (2.0 * zeta * omega / (PI * omega * omega * phi)).sqrt();
    let kappa0 = sa.intensity_per_s(0.0).unwrap();
    assert!((kappa0 / (PI * omega * omega * phi) - 1.0).abs() < 1e-12);
    let t = sa.thresholds().unwrap();
    println!("closed form {closed_ms:.10}, {t:?}");
    assert!((t.mean_square_scale / closed_ms - 1.0).abs() < 1e-9);
    assert!((t.almost_sure_scale / (2f64.sqrt() * closed_ms) - 1.0).abs() < 1e-9);
    let at = |s: f64| sa.with_excitation_scale(s).unwrap();
    let k_ms = at(t.mean_square_scale).intensity_per_s(0.0).unwrap();
    let k_as = at(t.almost_sure_scale).intensity_per_s(0.0).unwrap();
    assert!((k_ms / (2.0 * zeta * omega) - 1.0).abs() < 1e-9);
    assert!((k_as / (2.0 * k_ms) - 1.0).abs() < 1e-9);
    // Drift and diffusion of the linear case: (−ζω + 3κ/8) A and κA²/4.
    let a = 0.3;
    let m = sa.drift_rad_per_s(a).unwrap();
    assert!((m / ((-zeta * omega + 0.375 * kappa0) * a) - 1.0).abs() < 1e-9);
    let s2 = sa.diffusion_squared_rad2_per_s(a).unwrap();
    assert!((s2 / (0.25 * kappa0 * a * a) - 1.0).abs() < 1e-12);
    // Between the two thresholds the mean square grows but the roll is upright.
    let between = at(0.5 * (t.mean_square_scale + t.almost_sure_scale));
    assert!(between.mean_square_growth_rate_per_s() > 0.0);
    assert!(matches!(
        between.stationary().unwrap(),
        AveragedRoll::Upright { .. }
    ));
}

/// The averaged cubic damping is −(3/8) β3 ω² A³: ⟨sin⁴⟩ = 3/8. Checked against the decay of
/// φ̈ + β3 φ̇³ + ω0² φ = 0 by RK4, whose envelope is A0/√(1 + (3/4) β3 ω0² A0² t).
#[test]
fn the_cubic_damping_constant_is_three_eighths() {
    let (beta3, omega0, a0) = (4.25, 0.25, 0.2);
    let model = linear_model(0.0, beta3, omega0, 1.965, 0.61);
    let sa = StochasticAveraging::new(&model, &p2_filter()).unwrap();
    let kappa = sa.intensity_per_s(a0).unwrap();
    let m = sa.drift_rad_per_s(a0).unwrap();
    let cubic = m - 0.375 * kappa * a0;
    assert!((cubic / (-0.375 * beta3 * omega0 * omega0 * a0.powi(3)) - 1.0).abs() < 1e-9);
    let roll = DrivenRoll {
        model: &model,
        excitation: |_t: f64| 0.0,
    };
    let (t_end, dt) = (500.0, 0.02);
    let (_, x) = rk4_integrate(&roll, 0.0, [a0, 0.0], dt, (t_end / dt) as usize, |_, _| {
        ControlFlow::Continue(())
    })
    .unwrap();
    let amplitude = (x[0] * x[0] + (x[1] / omega0).powi(2)).sqrt();
    let averaged = a0 / (1.0 + 0.75 * beta3 * omega0 * omega0 * a0 * a0 * t_end).sqrt();
    println!("A(500 s): RK4 {amplitude:.5}, averaged {averaged:.5}");
    // The averaging error is of the order of β3 ω0 A0² ≈ 0.04.
    assert!((amplitude / averaged - 1.0).abs() < 0.02);
}

/// Without linear damping (β1 = 0, ν = 2) the amplitude law A^(ν−1) e^(−cA²) is Rayleigh:
/// p = 2cA e^(−cA²), c = 3β3ω²/(2κ), E[φ²] = 1/(2c), kurtosis 3. No threshold exists.
#[test]
fn without_linear_damping_the_amplitude_is_rayleigh() {
    let (beta3, omega0) = (4.25, 0.25);
    let sa = StochasticAveraging::new(&linear_model(0.0, beta3, omega0, 1.965, 0.61), &p2_filter())
        .unwrap()
        .with_amplitude_cap_rad(PI)
        .unwrap();
    let kappa = sa.intensity_per_s(0.0).unwrap();
    let c = 1.5 * beta3 * omega0 * omega0 / kappa;
    let (m2, _, kurtosis, pdf) = rolling(sa.stationary().unwrap());
    let peak = (2.0 * c).sqrt() * (-0.5f64).exp();
    let worst = pdf
        .iter()
        .map(|&(a, p)| (p - 2.0 * c * a * (-c * a * a).exp()).abs() / peak)
        .fold(0.0, f64::max);
    println!(
        "c = {c:.4}: E[φ²] {m2:.6} vs {:.6}, kurtosis {kurtosis:.6}, worst pdf error {worst:.2e}",
        0.5 / c
    );
    assert!((m2 * 2.0 * c - 1.0).abs() < 1e-5);
    assert!((kurtosis - 3.0).abs() < 1e-4);
    assert!(worst < 1e-5);
    assert!(matches!(sa.thresholds(), Err(ShipError::Inconsistent(_))));
}

/// Linear GZ with linear and cubic damping: p(A) = A^(ν−1) e^(−cA²) / (Γ(ν/2)/(2c^(ν/2))) with
/// ν = 2 − 4β1/κ and c = 3β3ω²/(2κ); E[A²] = ν/(2c), E[A⁴] = ν(ν + 2)/(4c²).
#[test]
fn cubic_damping_gives_the_power_gaussian_amplitude_law() {
    let (beta1, beta3, omega0) = (3.64e-3, 4.25, 0.25);
    let base = StochasticAveraging::new(
        &linear_model(beta1, beta3, omega0, 1.965, 0.61),
        &p2_filter(),
    )
    .unwrap()
    .with_amplitude_cap_rad(PI)
    .unwrap();
    for nu_target in [0.3, 1.0, 1.6] {
        // κ = 4β1/(2 − ν) ∝ s².
        let kappa_unit = base.intensity_per_s(0.0).unwrap();
        let s = (4.0 * beta1 / (2.0 - nu_target) / kappa_unit).sqrt();
        let sa = base.with_excitation_scale(s).unwrap();
        let kappa = sa.intensity_per_s(0.0).unwrap();
        let nu = 2.0 - 4.0 * beta1 / kappa;
        let c = 1.5 * beta3 * omega0 * omega0 / kappa;
        let ln_z = ln_gamma(0.5 * nu) - (2.0f64).ln() - 0.5 * nu * c.ln();
        let (m2, m4, kurtosis, pdf) = rolling(sa.stationary().unwrap());
        let worst = pdf
            .iter()
            .filter(|&&(a, _)| a > 1e-3)
            .map(|&(a, p)| {
                let exact = ((nu - 1.0) * a.ln() - c * a * a - ln_z).exp();
                (p - exact).abs() / exact.max(1e-3)
            })
            .fold(0.0, f64::max);
        let (e2, e4) = (nu / (2.0 * c), nu * (nu + 2.0) / (4.0 * c * c));
        println!(
            "ν = {nu:.3}, c = {c:.3}: E[φ²] {m2:.6} vs {:.6}, E[φ⁴] {m4:.4e} vs {:.4e}, kurtosis {kurtosis:.4} vs {:.4}, worst pdf error {worst:.2e}",
            0.5 * e2,
            0.375 * e4,
            1.5 * (1.0 + 2.0 / nu)
        );
        assert!((m2 / (0.5 * e2) - 1.0).abs() < 1e-5);
        assert!((m4 / (0.375 * e4) - 1.0).abs() < 1e-5);
        assert!(worst < 1e-4);
    }
}

/// The higher ρ_n by Gaussian statistical linearisation: the mean stiffness shift
/// E[ΔGM]/GM = (ρ2 σ² + 3ρ4 σ⁴)/GM and the modulation gain E[yΔGM]/(σ² GM) = (ρ1 + 3ρ3 σ²)/GM.
#[test]
fn the_higher_gm_terms_shift_the_stiffness_and_the_gain() {
    let sa = StochasticAveraging::new(&p2_model(), &p2_filter()).unwrap();
    let v = sa.excitation_variance_m2();
    let shift = (0.031 * v + 3.0 * -0.00013 * v * v) / P2_GM_M;
    let gain = (0.610 + 3.0 * -0.0030 * v) / P2_GM_M;
    println!(
        "σ_y² = {v:.5} m², δ = {:.5}, a/GM = {:.5} 1/m",
        sa.mean_stiffness_shift(),
        sa.modulation_gain_per_m()
    );
    assert!((sa.mean_stiffness_shift() / shift - 1.0).abs() < 1e-9);
    assert!((sa.modulation_gain_per_m() / gain - 1.0).abs() < 1e-9);
    let w0 = sa.frequency_rad_s(0.0).unwrap();
    assert!((w0 / (P2_OMEGA0 * (1.0 + shift).sqrt()) - 1.0).abs() < 1e-12);
}

fn p2_thresholds() -> ExcitationThresholds {
    static T: OnceLock<ExcitationThresholds> = OnceLock::new();
    *T.get_or_init(|| {
        StochasticAveraging::new(&p2_model(), &p2_filter())
            .unwrap()
            .thresholds()
            .unwrap()
    })
}

/// The C11-class polynomial ship in p2's sea at H1/3 = 5 m (Table 1's gain): measured E[φ²] = 0.0396 rad² (3rd-order closure
/// about 0.029, Monte Carlo 0.032 below), mean-square threshold at 0.284 and almost-sure at
/// 0.401 of the gain (ratio 1.416: the mean shift and ρ3 move it off √2).
#[test]
fn p2_rolls_above_both_thresholds_at_five_metres() {
    let sa = StochasticAveraging::new(&p2_model(), &p2_filter()).unwrap();
    let t = p2_thresholds();
    let (m2, m4, kurtosis, pdf) = rolling(sa.stationary().unwrap());
    println!(
        "p2: E[φ²] = {m2:.5} rad², E[φ⁴] = {m4:.4e} rad⁴, kurtosis {kurtosis:.3}, λ = {:.5} 1/s, cap {:.4} rad, p(cap) = {:.2e}; {t:?}",
        sa.lyapunov_exponent_per_s(),
        sa.amplitude_cap_rad(),
        pdf.last().unwrap().1
    );
    assert!((m2 / 0.0396 - 1.0).abs() < 0.01, "{m2}");
    assert!((kurtosis / 3.12 - 1.0).abs() < 0.01, "{kurtosis}");
    assert!((t.mean_square_scale / 0.2835 - 1.0).abs() < 0.01, "{t:?}");
    assert!((t.almost_sure_scale / 0.4014 - 1.0).abs() < 0.01, "{t:?}");
    assert!((t.almost_sure_scale / t.mean_square_scale / 2f64.sqrt() - 1.0).abs() < 0.02);
    // The cap is the vanishing angle and holds almost no probability.
    let vanishing = p2_model().vanishing_angle_rad().unwrap();
    assert!((sa.amplitude_cap_rad() - vanishing).abs() < 1e-9);
    assert!(pdf.last().unwrap().1 < 1e-5);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Above the almost-sure threshold E[φ²] grows with the excitation scale; below it the
    /// stationary roll is upright with a non-positive exponent.
    #[test]
    fn mean_square_grows_with_the_excitation_and_is_upright_below_threshold(
        above in 1.02f64..3.0, step in 1.02f64..1.5, below in 0.05f64..0.995,
    ) {
        let t = p2_thresholds();
        let sa = StochasticAveraging::new(&p2_model(), &p2_filter()).unwrap();
        let ms = |s: f64| rolling(sa.with_excitation_scale(s).unwrap().stationary().unwrap()).0;
        let (lo, hi) = (ms(above * t.almost_sure_scale), ms(above * step * t.almost_sure_scale));
        prop_assert!(hi > lo, "E[φ²] {lo} at {above}, {hi} at {}", above * step);
        match sa.with_excitation_scale(below * t.almost_sure_scale).unwrap().stationary().unwrap() {
            AveragedRoll::Upright { lyapunov_exponent_per_s } => prop_assert!(lyapunov_exponent_per_s <= 0.0),
            other => prop_assert!(false, "expected upright at {below} × the threshold, got {other:?}"),
        }
    }
}

/// E[φ²] and E[φ⁴] per path of RollFilterSde<8> for p2's model at `scale` × Table 1's gain:
/// additive Heun (dt = 0.05 s; its energy error ω⁴dt³/8 ≈ 6e-8 1/s is far below β1), the
/// filter started stationary, roll from 0.2 rad, averages over [burn_in, burn_in + record].
fn monte_carlo_moments(paths: u64, burn_in_s: f64, record_s: f64, seed: u64) -> Vec<(f64, f64)> {
    let dt = 0.05;
    let model = p2_model();
    let f = p2_filter();
    let sampler =
        StationarySampler::new(&LinearFilter::new(f.alpha.clone(), f.k).unwrap()).unwrap();
    let sde = RollFilterSde::<8>::new(&model, &f).unwrap();
    let stepper = SdeStepper::new(SdeScheme::AdditiveHeun, dt).unwrap();
    let (burn, record) = ((burn_in_s / dt) as usize, (record_s / dt) as usize);
    (0..paths)
        .map(|p| {
            let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed * 1000 + p);
            let y = sampler.sample(&mut rng);
            let mut x = RollFilterSde::<8>::state(0.2, 0.0, y.as_slice());
            let (mut s2, mut s4) = (0.0, 0.0);
            for i in 0..burn + record {
                x = stepper.step(&sde, i as f64 * dt, &x, &mut rng);
                if i >= burn {
                    let p2 = x[0] * x[0];
                    s2 += p2;
                    s4 += p2 * p2;
                }
            }
            (s2 / record as f64, s4 / record as f64)
        })
        .collect()
}

/// Averaging against 8 paths × 30 000 s (after 2000 s) of the full system (≈ 0.3 s in the test
/// profile). Measured: Monte Carlo E[φ²] = 0.0316 rad² (path spread ±0.0014, so ±2 % on the
/// mean; 0.0327 at dt = 0.02 s), averaging 0.0396: +25 %. The same excess appears with a linear
/// GZ (+30 %), so it is the first-order truncation in the excitation — κ/ω ≈ 0.18 and the GM
/// modulation σ_ε ≈ 0.28 are not small here — not the amplitude-dependent frequency. The
/// tolerance, 35 %, is that order of the neglected terms.
#[test]
fn averaging_agrees_with_a_monte_carlo_of_the_roll_filter_sde_to_first_order() {
    let sa = StochasticAveraging::new(&p2_model(), &p2_filter()).unwrap();
    let (m2, _, kurtosis, _) = rolling(sa.stationary().unwrap());
    let runs = monte_carlo_moments(8, 2000.0, 30_000.0, 1);
    let n = runs.len() as f64;
    let mc2 = runs.iter().map(|r| r.0).sum::<f64>() / n;
    let mc4 = runs.iter().map(|r| r.1).sum::<f64>() / n;
    let spread = (runs.iter().map(|r| (r.0 - mc2).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    println!(
        "E[φ²]: Monte Carlo {mc2:.5} (path sd {spread:.5}), averaging {m2:.5}, ratio {:.3}; kurtosis MC {:.3}, averaging {kurtosis:.3}",
        m2 / mc2,
        mc4 / (mc2 * mc2)
    );
    assert!((m2 / mc2 - 1.0).abs() < 0.35);
    assert!((kurtosis / (mc4 / (mc2 * mc2)) - 1.0).abs() < 0.2);
}

#[test]
fn invalid_inputs_are_refused_by_name() {
    let model = p2_model();
    let name = |r: Result<StochasticAveraging, ShipError>| match r {
        Err(ShipError::OutOfRange { name, .. }) => name,
        other => panic!("expected OutOfRange, got {other:?}"),
    };
    let with =
        |alpha: Vec<f64>, k: f64| StochasticAveraging::new(&model, &Coefficients { alpha, k });
    assert_eq!(name(with(vec![0.5, 4.0, 1.0], 0.1)), "filter order");
    assert_eq!(name(with(vec![], 0.1)), "filter order");
    assert_eq!(name(with(vec![0.5, f64::NAN], 0.1)), "filter alpha");
    assert_eq!(name(with(vec![-0.5, 4.0], 0.1)), "filter alpha");
    assert_eq!(name(with(vec![0.5, 4.0], 0.0)), "filter gain k");
    assert_eq!(name(with(vec![0.5, 4.0], f64::INFINITY)), "filter gain k");
    let sa = StochasticAveraging::new(&model, &p2_filter()).unwrap();
    assert_eq!(name(sa.with_excitation_scale(-1.0)), "excitation scale");
    assert_eq!(name(sa.with_excitation_scale(f64::NAN)), "excitation scale");
    assert_eq!(name(sa.with_amplitude_cap_rad(4.0)), "amplitude cap (rad)");
    assert_eq!(name(sa.with_amplitude_cap_rad(0.0)), "amplitude cap (rad)");
    for a in [-0.1, 2.0, f64::NAN] {
        assert!(matches!(
            sa.drift_rad_per_s(a),
            Err(ShipError::OutOfRange {
                name: "amplitude (rad)",
                ..
            })
        ));
    }
    // A mean GM loss larger than GM: the ship is not stable upright on average.
    let soft = RollModel::new(
        3.64e-3,
        4.25,
        P2_OMEGA0,
        P2_GM_M,
        Restoring::OddPolynomial([1.0, 0.0, 0.0, 0.0, 0.0]),
        GmVariation::Polynomial(vec![0.61, -3.0]),
    )
    .unwrap();
    assert_eq!(
        name(StochasticAveraging::new(&soft, &p2_filter())),
        "upright stiffness"
    );
}
