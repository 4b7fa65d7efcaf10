//! An Ornstein–Uhlenbeck ensemble, dX = −θX dt + σ dW, by Euler–Maruyama on all cores: the
//! sample variance against σ²/(2θ), bit-identical for any thread count.
//!
//! `cargo run --release -p pararoll-integrate --example ensemble_ou`

use pararoll_integrate::{Ensemble, RunningMoments, SdeScheme, SdeStepper, SdeSystem};

struct Ou {
    theta: f64,
    sigma: f64,
}

impl SdeSystem<1, 1> for Ou {
    fn drift(&self, _t: f64, x: &[f64; 1]) -> [f64; 1] {
        [-self.theta * x[0]]
    }
    fn diffusion_times(&self, _t: f64, _x: &[f64; 1], dw: &[f64; 1]) -> [f64; 1] {
        [self.sigma * dw[0]]
    }
    fn additive(&self) -> bool {
        true
    }
}

fn main() -> Result<(), pararoll_integrate::IntegrateError> {
    let ou = Ou {
        theta: 0.5,
        sigma: 0.8,
    };
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, 0.01)?;
    let runs = Ensemble {
        realisations: 64,
        seed: 1,
    }
    .run(
        |_, rng| {
            let (mut x, mut m) = ([0.0], RunningMoments::new());
            for i in 0..40_000 {
                x = stepper.step(&ou, i as f64 * 0.01, &x, rng);
                if i >= 1000 {
                    m.push(x[0]);
                }
            }
            m
        },
        None,
    );
    let all = runs.iter().fold(RunningMoments::new(), |a, m| a.merge(m));
    println!("variance {:.4}, exact {:.4}", all.variance(), 0.64 / 1.0);
    Ok(())
}
