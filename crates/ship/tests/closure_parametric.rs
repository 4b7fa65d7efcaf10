//! Closure on systems with parametric excitation: the Gaussian-closure symmetry that hides
//! it, an exact oracle (the oscillator with multiplicative white noise), and the roll +
//! filter system of p2 eq 20 with restoring fitted to real container-ship lines.

use nalgebra::DMatrix;
use pararoll_closure::{ClosedMomentSystem, Polynomial, PolynomialSde, SteadyStateOptions};
use pararoll_ship::{RollFilterCoefficients, RollFilterStart};

/// The filter covariance of the closure's start (the Lyapunov solution, one source) is the
/// steady state of the filter's own second-moment equations in the closure of the whole
/// roll + filter system: linear rows, so closed exactly at order 2, and another route to it.
#[test]
fn filter_covariance_is_the_closures_filter_steady_state() {
    let c = dtc_c11dims();
    let lyapunov = c.filter_stationary_covariance().unwrap();
    let sys = ClosedMomentSystem::new(c.sde(), 2).unwrap();
    let start = c
        .start(
            &sys,
            &RollFilterStart::Consistent {
                roll_variance_rad2: 0.0,
                filter_covariance: lyapunov.clone(),
                even_perturbation: 0.0,
            },
        )
        .unwrap();
    let perturbed: Vec<f64> = start.iter().map(|v| v * 1.3).collect();
    let (steady, _) = sys.steady_newton(&perturbed).unwrap();
    for i in 0..6 {
        for j in 0..6 {
            let got = steady[position(&sys, &[(2 + i, 1), (2 + j, 1)])];
            let want = lyapunov[(i, j)];
            assert!(
                (got - want).abs() < 1e-9 * lyapunov.abs().max(),
                "P[{i}][{j}]: moments {got}, Lyapunov {want}"
            );
        }
    }
}

/// p2 eq 20 with the restoring fitted to real container lines, read from the shipped
/// examples/moments_roll_c11_class.toml (the C11-class hull: the DTC's lines transformed to the C11's Cb and dimensions;
/// provenance in docs/moments.md).
fn dtc_c11dims() -> RollFilterCoefficients {
    #[derive(serde::Deserialize)]
    struct File {
        roll_filter: RollFilterCoefficients,
    }
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/moments_roll_c11_class.toml"
    );
    let text = std::fs::read_to_string(path).unwrap();
    toml::from_str::<File>(&text).unwrap().roll_filter
}

/// The stationary covariance of the filter alone by the filter crate's Lyapunov solver: an
/// oracle independent of the closure's own moment equations.
fn filter_covariance(c: &RollFilterCoefficients) -> DMatrix<f64> {
    pararoll_filter::LinearFilter::new(c.alpha.clone(), c.k)
        .unwrap()
        .stationary_covariance()
        .unwrap()
}

fn position(sys: &ClosedMomentSystem, pairs: &[(usize, u8)]) -> usize {
    let mut e = vec![0u8; 8];
    for &(i, p) in pairs {
        e[i] += p;
    }
    sys.position(&e).unwrap()
}

/// With K = 2 and zero means, Gaussian closure sets E[y φ²] and E[y φ φ̇] to zero (Isserlis),
/// so ρ1, the term that pumps roll at twice its frequency, leaves every second-moment equation.
/// The subspace where roll is uncorrelated with the filter is invariant, and on it roll decays
/// — although this system rolls parametrically in Monte Carlo.
#[test]
fn gaussian_closure_keeps_roll_uncorrelated_and_lets_it_decay() {
    let c = dtc_c11dims();
    let sys = ClosedMomentSystem::new(c.sde(), 2).unwrap();
    let p = filter_covariance(&c);
    let cross: Vec<usize> = (0..2)
        .flat_map(|r| (2..8).map(move |f| (r, f)))
        .map(|(r, f)| position(&sys, &[(r, 1), (f, 1)]))
        .collect();
    let means: Vec<usize> = (0..8).map(|i| position(&sys, &[(i, 1)])).collect();
    // Invariance: at points of the subspace (any roll covariance block, the filter's, zero
    // cross-covariance and means) the derivatives of the cross moments and means vanish.
    let mut ws = sys.workspace();
    let mut rhs = vec![0.0; sys.len()];
    for (v11, v12, v22) in [(0.02, 0.0, 1e-3), (0.1, 0.01, 0.005), (1e-4, -2e-5, 1e-5)] {
        let mut cov = DMatrix::zeros(8, 8);
        cov[(0, 0)] = v11;
        cov[(0, 1)] = v12;
        cov[(1, 0)] = v12;
        cov[(1, 1)] = v22;
        cov.view_mut((2, 2), (6, 6)).copy_from(&p);
        let m = sys.gaussian_moments(&[0.0; 8], &cov).unwrap();
        sys.rhs(&m, &mut rhs, &mut ws);
        for &i in cross.iter().chain(&means) {
            assert!(
                rhs[i].abs() < 1e-16,
                "{}: {}",
                sys.indices()[i]
                    .iter()
                    .map(|e| e.to_string())
                    .collect::<String>(),
                rhs[i]
            );
        }
    }
    // And on it the roll decays from (5°)² to a small fraction in 2000 s.
    let start = c
        .start(
            &sys,
            &RollFilterStart::Consistent {
                roll_variance_rad2: 5f64.to_radians().powi(2),
                filter_covariance: p,
                even_perturbation: 0.0,
            },
        )
        .unwrap();
    let tr = sys.transient(&start, 0.05, 2000.0, 1000).unwrap();
    let end = tr.states.last().unwrap();
    let roll = position(&sys, &[(0, 2)]);
    assert!(
        end[roll] < 0.01 * start[roll],
        "E[X1²] {} -> {}",
        start[roll],
        end[roll]
    );
    for &i in &cross {
        assert_eq!(end[i], 0.0);
    }
}

/// x″ + 2ζωx′ + ω²(1 + σξ)x = 0 with white ξ (Itô): B = [0; −σω²x]. Its second moments
/// (E x², E x x′, E x′²) obey d/dt m = A m exactly, with A = [[0, 2, 0], [−ω², −2ζω, 1],
/// [σ²ω⁴, −2ω², −4ζω]] (docs/theory.md), and it is mean-square stable iff σ² < 4ζ/ω.
#[test]
fn multiplicative_white_noise_oscillator_matches_its_closed_form() {
    let (zeta, omega) = (0.05, 0.8);
    let sde = |sigma: f64| {
        let x = |i: usize| Polynomial::variable(2, i);
        let drift = vec![
            x(1),
            x(1).scale(-2.0 * zeta * omega)
                .add(&x(0).scale(-omega * omega)),
        ];
        let b = vec![
            vec![Polynomial::zero(2)],
            vec![x(0).scale(-sigma * omega * omega)],
        ];
        PolynomialSde::with_polynomial_diffusion(drift, b).unwrap()
    };
    let sigma = 0.3;
    let sys = ClosedMomentSystem::new(&sde(sigma), 2).unwrap();
    let at = |e: [u8; 2]| sys.position(&e).unwrap();
    let (m20, m11, m02) = (at([2, 0]), at([1, 1]), at([0, 2]));
    let a = [
        [0.0, 2.0, 0.0],
        [-omega * omega, -2.0 * zeta * omega, 1.0],
        [
            sigma * sigma * omega.powi(4),
            -2.0 * omega * omega,
            -4.0 * zeta * omega,
        ],
    ];
    let mut ws = sys.workspace();
    let mut rhs = vec![0.0; sys.len()];
    for m in [[1.0, 0.0, 0.0], [0.3, -0.2, 0.7], [2.0, 1.0, 5.0]] {
        let mut state = vec![0.0; sys.len()];
        state[m20] = m[0];
        state[m11] = m[1];
        state[m02] = m[2];
        sys.rhs(&state, &mut rhs, &mut ws);
        for (row, idx) in [m20, m11, m02].into_iter().enumerate() {
            let want: f64 = (0..3).map(|j| a[row][j] * m[j]).sum();
            assert!(
                (rhs[idx] - want).abs() < 1e-12,
                "row {row}: {} vs {want}",
                rhs[idx]
            );
        }
    }
    // The mean-square stability boundary from the closure's own growth rate, by bisection.
    let growth = |s: f64| {
        let sys = ClosedMomentSystem::new(&sde(s), 2).unwrap();
        sys.largest_growth_rate_per_s(&vec![0.0; sys.len()])
            .unwrap()
    };
    let (mut lo, mut hi) = (0.0, 2.0);
    assert!(growth(lo) < 0.0 && growth(hi) > 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if growth(mid) < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let exact = (4.0 * zeta / omega).sqrt();
    assert!((lo - exact).abs() < 1e-8, "σ_crit {lo} vs {exact}");
}

/// From a consistent start, K = 3 and K = 4 reach a stable rolling root on the shared system
/// (E[X1²] ≈ 0.029 and 0.030 rad², docs/moments.md); the upright root is a root
/// too, and unstable.
#[test]
fn third_and_fourth_order_find_a_stable_rolling_root() {
    let c = dtc_c11dims();
    for k in [3, 4] {
        let options = SteadyStateOptions::default();
        let (sys, s) = c
            .consistent_steady_state(k, 5f64.to_radians().powi(2), &options)
            .unwrap();
        let roll = position(&sys, &[(0, 2)]);
        assert!(s.stationary, "K = {k}");
        assert!(
            matches!(s.source, pararoll_closure::SteadySource::Root(_)),
            "K = {k}: {:?}",
            s.notes
        );
        assert!(
            s.moments[roll] > 0.024 && s.moments[roll] < 0.036,
            "K = {k}: E[X1²] = {}",
            s.moments[roll]
        );
        assert!(s.moments.iter().all(|v| v.is_finite()));
        let upright = s
            .roots
            .iter()
            .find(|r| r.start == pararoll_closure::RootStart::Extra(options.extra_starts.len()))
            .expect("the upright root");
        assert!(upright.moments[roll].abs() < 1e-12);
        assert!(
            !upright.stable && upright.largest_growth_rate_per_s > 0.0,
            "K = {k}"
        );
    }
}
