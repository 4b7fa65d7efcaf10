//! Peak memory of a streaming ensemble: 100 realisations × 1 h of the 8-state roll + filter
//! SDE at dt = 0.001 s (3.6·10⁸ path-steps), keeping only running moments, a histogram and
//! extremes per realisation. Run: `/usr/bin/time -v cargo run --release -p pararoll-benches
//! --bin ensemble_memory` and read "Maximum resident set size".

use pararoll_filter::LinearFilter;
use pararoll_integrate::{
    Ensemble, Extremes, RunningMoments, SdeScheme, SdeStepper, StreamingHistogram,
};
use pararoll_ship::{GmVariation, Restoring, RollFilterSde, RollModel};

fn main() {
    let filter = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459)
        .expect("p2 Table 1 filter");
    let model = RollModel::new(
        3.64e-3,
        4.25,
        std::f64::consts::TAU / 25.1,
        1.965,
        Restoring::OddPolynomial([1.0, -0.3, 0.0, 0.0, 0.0]),
        GmVariation::Polynomial(vec![0.35, 0.05]),
    )
    .expect("model");
    let sde: RollFilterSde<'_, 8> = RollFilterSde::new(&model, &filter).expect("sde");
    let stepper = SdeStepper::new(SdeScheme::EulerMaruyama, 0.001).expect("step");
    let steps = 3_600_000;
    let start = std::time::Instant::now();
    let per = Ensemble {
        realisations: 100,
        seed: 1,
    }
    .run(
        |_, rng| {
            let mut x = [5f64.to_radians(), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
            let mut moments = RunningMoments::new();
            let mut histogram = StreamingHistogram::new(-0.7, 0.7, 140).expect("bins");
            let mut extremes = Extremes::new(vec![10f64.to_radians(), 20f64.to_radians()]);
            for i in 0..steps {
                x = stepper.step(&sde, i as f64 * 0.001, &x, rng);
                if i % 100 == 0 {
                    moments.push(x[0]);
                    histogram.push(x[0]);
                    extremes.push(i as f64 * 0.001, x[0]);
                }
            }
            (moments, histogram, extremes)
        },
        None,
    );
    let total = per
        .iter()
        .fold(RunningMoments::new(), |acc, (m, _, _)| acc.merge(m));
    println!(
        "100 realisations x 3.6e6 steps in {:.1} s: E[X1^2] = {:.4e} rad^2, largest roll {:.2} deg",
        start.elapsed().as_secs_f64(),
        total.second_moment(),
        per.iter()
            .map(|(_, _, e)| e.max_abs())
            .fold(0.0, f64::max)
            .to_degrees()
    );
}
