//! What the roll + filter system needs from a wave-excitation filter, without depending on the
//! crate that fits one.

/// A linear shaping filter y^(n) + α_1 y^(n−1) + … + α_n y = k√π (d/dt)^m Ẇ, n = 2m, driven by
/// a standard Wiener process W (p2 eq 7), whose output y (m) is the excitation of the roll
/// model in [`RollFilterSde`](crate::RollFilterSde) (p2 eq 20).
///
/// The roll crate only needs the coefficients, so it does not depend on the filter-fitting
/// crate. With the `filter` feature, `pararoll_filter::LinearFilter` implements this trait;
/// any other type holding α and k can implement it too.
///
/// ```
/// use pararoll_ship::ShapingFilter;
/// /// p2 Table 1's 6th-order filter, held as plain numbers.
/// struct Table1;
/// impl ShapingFilter for Table1 {
///     fn alpha(&self) -> &[f64] {
///         &[0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140]
///     }
///     fn gain(&self) -> f64 {
///         0.0459
///     }
/// }
/// assert_eq!(Table1.order(), 6);
/// ```
pub trait ShapingFilter {
    /// Denominator coefficients α_1 … α_n (α_i in s^−i).
    fn alpha(&self) -> &[f64];

    /// The gain k of p2 eq 7 (m·s^{m−n+1/2} for y in m: m·s^−2.5 for p2's n = 6); the noise
    /// intensity entering the state space is k√π.
    fn gain(&self) -> f64;

    /// The filter order n (the number of coefficients).
    fn order(&self) -> usize {
        self.alpha().len()
    }
}

#[cfg(feature = "filter")]
impl ShapingFilter for pararoll_filter::LinearFilter {
    fn alpha(&self) -> &[f64] {
        pararoll_filter::LinearFilter::alpha(self)
    }

    fn gain(&self) -> f64 {
        self.k()
    }

    fn order(&self) -> usize {
        pararoll_filter::LinearFilter::order(self)
    }
}

/// The longest filter the roll + filter system takes: with more states even a closure of
/// order 2 passes the moment system's 1000 equations, and the polynomial SDE's size grows with
/// the square of the state count before that limit is met.
pub const MAX_FILTER_ORDER: usize = 40;

/// The one check of a filter's order (the number of its α coefficients) for p2 eq 20: even,
/// from 2 to [`MAX_FILTER_ORDER`].
///
/// # Errors
/// [`crate::ShipError::OutOfRange`] naming the filter order as `alpha`'s length.
pub(crate) fn check_filter_order(order: usize) -> Result<usize, crate::ShipError> {
    if order == 0 || order % 2 == 1 || order > MAX_FILTER_ORDER {
        return Err(crate::ShipError::OutOfRange {
            name: "filter order (alpha's length)",
            value: order as f64,
            allowed: "an even number of coefficients from 2 to 40",
        });
    }
    Ok(order)
}

#[cfg(test)]
mod tests {
    use super::ShapingFilter;
    use crate::{GmVariation, Restoring, RollFilterSde, RollModel, ShipError};

    struct Coefficients(Vec<f64>, f64);

    impl ShapingFilter for Coefficients {
        fn alpha(&self) -> &[f64] {
            &self.0
        }

        fn gain(&self) -> f64 {
            self.1
        }
    }

    fn model() -> RollModel {
        RollModel::new(
            3.64e-3,
            4.25,
            0.25,
            1.965,
            Restoring::OddPolynomial([1.0, -0.2, 0.0, 0.0, 0.0]),
            GmVariation::Polynomial(vec![0.3]),
        )
        .unwrap()
    }

    #[test]
    fn the_state_size_must_match_the_filter_order() {
        let m = model();
        let f = Coefficients(vec![0.8, 0.9, 0.4, 0.2], 0.05);
        assert!(matches!(
            RollFilterSde::<'_, 8>::new(&m, &f),
            Err(ShipError::Inconsistent(_))
        ));
        assert!(RollFilterSde::<'_, 6>::new(&m, &f).is_ok());
    }

    #[test]
    fn a_bad_gain_or_coefficient_is_named() {
        let m = model();
        for (f, name) in [
            (Coefficients(vec![0.8, f64::NAN], 0.05), "filter alpha"),
            (Coefficients(vec![0.8, 0.4], 0.0), "filter gain k"),
            (Coefficients(vec![0.8, 0.4], f64::INFINITY), "filter gain k"),
        ] {
            match RollFilterSde::<'_, 4>::new(&m, &f) {
                Err(ShipError::OutOfRange { name: n, .. }) => assert_eq!(n, name),
                other => panic!("expected OutOfRange for {name}, got {other:?}"),
            }
        }
    }

    #[cfg(feature = "filter")]
    #[test]
    fn a_fitted_linear_filter_gives_its_own_coefficients() {
        let f = pararoll_filter::LinearFilter::new(
            vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140],
            0.0459,
        )
        .unwrap();
        assert_eq!(ShapingFilter::alpha(&f), f.alpha());
        assert_eq!(ShapingFilter::gain(&f), f.k());
        assert_eq!(ShapingFilter::order(&f), 6);
    }
}
