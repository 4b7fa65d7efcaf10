//! Derivative-free minimisation (feature `nelder-mead`): argmin's Nelder–Mead set up from a
//! start point and one simplex step per coordinate, for the shape fits of the filter (p2
//! eq 10) and the PDF families and likelihoods of the risk layer (p2 eqs 25–28, p1 eq 1.31).

use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;
use nalgebra::DVector;

use crate::NumericError;

/// Settings of [`nelder_mead`].
#[derive(Debug, Clone, PartialEq)]
pub struct NelderMeadOptions {
    /// The initial simplex is the start and the start moved by `steps[i]` in coordinate i
    /// (one step per coordinate, in its units).
    pub steps: Vec<f64>,
    /// Stop when the standard deviation of the simplex's values falls below this.
    pub sd_tolerance: f64,
    /// At most this many iterations.
    pub max_iterations: u64,
}

/// The best point of [`nelder_mead`].
#[derive(Debug, Clone, PartialEq)]
pub struct NelderMeadResult {
    /// The parameters with the lowest value found (the start if none was better).
    pub theta: Vec<f64>,
    /// Iterations done.
    pub iterations: u64,
}

struct Objective<'a> {
    f: &'a dyn Fn(&[f64]) -> f64,
}

impl CostFunction for Objective<'_> {
    type Param = DVector<f64>;
    type Output = f64;
    fn cost(&self, p: &Self::Param) -> Result<f64, ArgminError> {
        let v = (self.f)(p.as_slice());
        Ok(if v.is_finite() { v } else { f64::INFINITY })
    }
}

/// Minimises `f` from `start` by Nelder–Mead; a non-finite value of `f` counts as +∞.
///
/// # Errors
/// [`NumericError::Dimensions`] unless there is one step per coordinate of a non-empty start;
/// [`NumericError::Optimiser`] when argmin refuses the settings.
pub fn nelder_mead(
    f: &dyn Fn(&[f64]) -> f64,
    start: &[f64],
    options: &NelderMeadOptions,
) -> Result<NelderMeadResult, NumericError> {
    if start.is_empty() || options.steps.len() != start.len() {
        return Err(NumericError::Dimensions {
            what: "one Nelder-Mead step per coordinate of a non-empty start",
        });
    }
    let s = DVector::from_column_slice(start);
    let mut simplex = vec![s.clone()];
    for (i, h) in options.steps.iter().enumerate() {
        let mut p = s.clone();
        p[i] += h;
        simplex.push(p);
    }
    let failed = |e: ArgminError| NumericError::Optimiser {
        message: e.to_string(),
    };
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(options.sd_tolerance)
        .map_err(failed)?;
    let result = Executor::new(Objective { f }, solver)
        .configure(|st| st.max_iters(options.max_iterations))
        .run()
        .map_err(failed)?;
    let state = result.state();
    Ok(NelderMeadResult {
        theta: state
            .get_best_param()
            .map_or_else(|| start.to_vec(), |p| p.as_slice().to_vec()),
        iterations: state.get_iter(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The minimum of a shifted, scaled quadratic bowl, from starts up to 2 away.
        #[test]
        fn finds_the_bottom_of_a_bowl(
            c in proptest::array::uniform2(-2.0f64..2.0),
            d in proptest::array::uniform2(-2.0f64..2.0),
            w in 0.5f64..5.0,
        ) {
            let f = |x: &[f64]| (x[0] - c[0]).powi(2) + w * (x[1] - c[1]).powi(2);
            let options = NelderMeadOptions {
                steps: vec![0.25, 0.25],
                sd_tolerance: 1e-14,
                max_iterations: 2000,
            };
            let r = nelder_mead(&f, &[c[0] + d[0], c[1] + d[1]], &options).unwrap();
            prop_assert!((r.theta[0] - c[0]).abs() < 1e-4 && (r.theta[1] - c[1]).abs() < 1e-4,
                "{:?} vs {:?}", r.theta, c);
        }
    }

    #[test]
    fn a_simplex_of_the_wrong_size_is_refused() {
        let options = NelderMeadOptions {
            steps: vec![0.1],
            sd_tolerance: 1e-10,
            max_iterations: 10,
        };
        let r = nelder_mead(&|x| x[0] * x[0], &[1.0, 2.0], &options);
        assert!(matches!(r, Err(NumericError::Dimensions { .. })));
    }
}
