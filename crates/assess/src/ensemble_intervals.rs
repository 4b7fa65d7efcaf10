//! The statistics of a [`RollEnsembleResult`] with their intervals, the paths the independent
//! units (never the correlated observations within a path): the ensemble means of each path's time averages
//! (p2 Tables 4–6), the raw moments of roll, and the pooled kurtosis by the jackknife. The
//! filter-driven and the superposition ensemble are summarised by these same functions.

use pararoll_numeric::{MeanInterval, jackknife_interval, mean_interval};

use crate::roll_ensemble_result::RollEnsembleResult;

/// Confidence of every interval of an ensemble's statistics.
pub const INTERVAL_CONFIDENCE: f64 = 0.95;

/// E\[X1²\] of each path (its time average of φ²), rad².
pub fn path_mean_squares(e: &RollEnsembleResult) -> Vec<f64> {
    e.paths
        .iter()
        .map(|p| p.moments[0].second_moment())
        .collect()
}

/// E\[X1²\] with its interval from independent paths, rad².
pub fn e_x1_sq_interval(e: &RollEnsembleResult) -> Option<MeanInterval> {
    mean_interval(&path_mean_squares(e), INTERVAL_CONFIDENCE)
}

/// E\[X1ᵏ\] (rad^k, k = 0…6) with its interval from independent paths: the mean over paths of
/// each path's Σ X1ᵏ over its observations divided by their number. `None` for k > 6, fewer
/// than 2 paths or a non-finite path.
pub fn roll_power_interval(e: &RollEnsembleResult, k: usize) -> Option<MeanInterval> {
    let per_path: Option<Vec<f64>> = e
        .paths
        .iter()
        .map(|p| Some(p.roll_powers.get(k)? / p.roll_powers[0]))
        .collect();
    mean_interval(&per_path?, INTERVAL_CONFIDENCE)
}

/// The rows of p2 Tables 4–6: the ensemble mean of each path's time average of X1 (rad), X1²
/// (rad²), X2 (rad/s), X2² (rad²/s²), X3 (m) and X3² (m²), in that order, each with its
/// interval from independent paths. `None` with fewer than 2 paths or a non-finite average.
pub fn time_average_intervals(e: &RollEnsembleResult) -> Option<[MeanInterval; 6]> {
    let column = |row: usize| -> Option<MeanInterval> {
        let units: Vec<f64> = e
            .paths
            .iter()
            .map(|p| {
                let m = &p.moments[row / 2];
                if row.is_multiple_of(2) {
                    m.mean()
                } else {
                    m.second_moment()
                }
            })
            .collect();
        mean_interval(&units, INTERVAL_CONFIDENCE)
    };
    let rows: Option<Vec<MeanInterval>> = (0..6).map(column).collect();
    rows?.try_into().ok()
}

/// The kurtosis E\[X1⁴\]/E\[X1²\]² of the pooled observations with its jackknife interval over
/// paths.
pub fn kurtosis_interval(e: &RollEnsembleResult) -> Option<MeanInterval> {
    let p = &e.paths;
    let (s2, s4, n): (f64, f64, f64) = p.iter().fold((0.0, 0.0, 0.0), |a, q| {
        (
            a.0 + q.roll_powers[2],
            a.1 + q.roll_powers[4],
            a.2 + q.roll_powers[0],
        )
    });
    jackknife_interval(p.len(), INTERVAL_CONFIDENCE, |left| {
        let (mut a, mut b, mut c) = (s2, s4, n);
        if let Some(i) = left {
            a -= p[i].roll_powers[2];
            b -= p[i].roll_powers[4];
            c -= p[i].roll_powers[0];
        }
        (b / c) / (a / c).powi(2)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RollHistogram;
    use crate::roll_ensemble_result::RollPath;
    use pararoll_integrate::RunningMoments;
    use proptest::prelude::*;

    /// A path observed at `roll` (rad), its rate and elevation the roll's halves and doubles.
    fn path(roll: &[f64]) -> RollPath {
        let moments = |scale: f64| {
            let mut m = RunningMoments::new();
            roll.iter().for_each(|x| m.push(scale * x));
            m
        };
        let powers = std::array::from_fn(|k| roll.iter().map(|x| x.powi(k as i32)).sum());
        RollPath {
            moments: [moments(1.0), moments(0.5), moments(2.0)],
            roll_powers: powers,
            entries: Vec::new(),
            clusters: Vec::new(),
            cluster_peaks_rad: Vec::new(),
            roll_sq_halves: [0.0; 2],
            first_entry_s: Vec::new(),
            max_abs_roll_rad: roll.iter().fold(0.0, |a, x| a.max(x.abs())),
            trace: Vec::new(),
        }
    }

    fn ensemble(paths: &[Vec<f64>]) -> RollEnsembleResult {
        RollEnsembleResult {
            paths: paths.iter().map(|r| path(r)).collect(),
            histogram: RollHistogram::default(),
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-10 * a.abs().max(b.abs()).max(1e-300)
    }

    proptest! {
        /// Paths of unequal length: the table's rows are the naive means of each path's
        /// averages, E[X1²] from the power sums is E[X1²] from the moments, and the kurtosis
        /// is that of all observations pooled, E[X1⁴]/E[X1²]² over every sample.
        #[test]
        fn the_intervals_agree_with_the_naive_means(
            paths in prop::collection::vec(prop::collection::vec(-1.0f64..1.0, 3..20), 2..7),
        ) {
            let e = ensemble(&paths);
            let n = paths.len() as f64;
            let rows = time_average_intervals(&e).unwrap();
            for (row, scale) in [(0, 1.0), (2, 0.5), (4, 2.0)] {
                let mean = paths.iter().map(|r| scale * r.iter().sum::<f64>() / r.len() as f64).sum::<f64>() / n;
                let sq = paths.iter().map(|r| r.iter().map(|x| (scale * x).powi(2)).sum::<f64>() / r.len() as f64).sum::<f64>() / n;
                prop_assert!((rows[row].estimate - mean).abs() < 1e-12, "{row}: {} against {mean}", rows[row].estimate);
                prop_assert!(close(rows[row + 1].estimate, sq), "{row}: {} against {sq}", rows[row + 1].estimate);
                prop_assert_eq!(rows[row].units, paths.len());
            }
            let e2 = roll_power_interval(&e, 2).unwrap();
            let from_moments = e_x1_sq_interval(&e).unwrap();
            prop_assert!(close(e2.estimate, from_moments.estimate));
            prop_assert!(close(e2.half_width, from_moments.half_width));
            let all: Vec<f64> = paths.concat();
            let pooled = |k: i32| all.iter().map(|x| x.powi(k)).sum::<f64>() / all.len() as f64;
            let k = kurtosis_interval(&e).unwrap();
            prop_assert!(close(k.estimate, pooled(4) / pooled(2).powi(2)), "{} against {}", k.estimate, pooled(4) / pooled(2).powi(2));
            prop_assert!(k.half_width >= 0.0);
        }
    }

    #[test]
    fn identical_paths_leave_no_spread() {
        let e = ensemble(&[
            vec![0.1, -0.3, 0.2],
            vec![0.1, -0.3, 0.2],
            vec![0.1, -0.3, 0.2],
        ]);
        assert!(kurtosis_interval(&e).unwrap().half_width.abs() < 1e-12);
        assert!(roll_power_interval(&e, 4).unwrap().half_width.abs() < 1e-15);
    }

    #[test]
    fn one_path_or_a_power_beyond_six_gives_no_interval() {
        let one = ensemble(&[vec![0.1, 0.2]]);
        assert!(time_average_intervals(&one).is_none());
        assert!(roll_power_interval(&one, 2).is_none());
        let two = ensemble(&[vec![0.1, 0.2], vec![0.3, 0.1]]);
        assert!(roll_power_interval(&two, 7).is_none());
        assert!(roll_power_interval(&two, 6).is_some());
    }
}
