//! p2 eq 20 as the polynomial Itô SDE that the moment closure takes: the one definition of the
//! roll + filter drift ([`RollFilterSde::drift_in`](crate::RollFilterSde::drift_in)'s
//! `roll_filter_drift`) evaluated in polynomials of the state.

use std::cell::Cell;

use nalgebra::DMatrix;
use pararoll_closure::{Polynomial, PolynomialSde};
use pararoll_numeric::{finite, non_negative};

use crate::roll::{noise_intensity, noise_row, roll_filter_drift};
use crate::{RollAlgebra, RollModel, ShapingFilter, ShipError};

/// Polynomials in the `n_vars` states of a system ([`pararoll_closure::Polynomial`]): the
/// algebra in which the roll equations become the closure's Itô drift. A tabulated curve has
/// no polynomial form; [`RollAlgebra::map`] then records it (see [`PolynomialAlgebra::used_a_table`])
/// and gives 0.
#[derive(Debug)]
pub struct PolynomialAlgebra {
    n_vars: usize,
    table: Cell<bool>,
}

impl PolynomialAlgebra {
    /// Polynomials in `n_vars` variables.
    pub fn new(n_vars: usize) -> Self {
        Self {
            n_vars,
            table: Cell::new(false),
        }
    }

    /// The variable x_`index` (0-based).
    pub fn variable(&self, index: usize) -> Polynomial {
        Polynomial::variable(self.n_vars, index)
    }

    /// Whether a tabulated curve was asked for (its value is then not the model's).
    pub fn used_a_table(&self) -> bool {
        self.table.get()
    }
}

impl RollAlgebra for PolynomialAlgebra {
    type Value = Polynomial;

    fn constant(&self, c: f64) -> Polynomial {
        Polynomial::constant(self.n_vars, c)
    }

    fn add(&self, a: &Polynomial, b: &Polynomial) -> Polynomial {
        a.add(b)
    }

    fn sub(&self, a: &Polynomial, b: &Polynomial) -> Polynomial {
        a.add(&b.scale(-1.0))
    }

    fn mul(&self, a: &Polynomial, b: &Polynomial) -> Polynomial {
        a.mul(b)
    }

    fn neg(&self, a: &Polynomial) -> Polynomial {
        a.scale(-1.0)
    }

    fn map(&self, _v: &Polynomial, _f: impl Fn(f64) -> f64) -> Polynomial {
        self.table.set(true);
        Polynomial::zero(self.n_vars)
    }
}

impl RollModel {
    /// p2 eq 20 as a polynomial Itô SDE for the moment closure: X1 = φ, X2 = φ̇, X3… the
    /// state of `filter` (y = X3), the drift from the same definition as the path SDE
    /// [`RollFilterSde`](crate::RollFilterSde), the noise k√π in filter state n/2. A filter
    /// gain k = 0 (no sea) is allowed here.
    ///
    /// # Errors
    /// [`ShipError::Inconsistent`] for a tabulated restoring or GM variation (no polynomial
    /// form) or a filter order that is not even and ≥ 2; [`ShipError::OutOfRange`] for a
    /// non-finite α or a gain that is negative or not finite; [`ShipError::Closure`] from
    /// [`PolynomialSde::new`].
    pub fn polynomial_sde<F: ShapingFilter + ?Sized>(
        &self,
        filter: &F,
    ) -> Result<PolynomialSde, ShipError> {
        let order = crate::shaping_filter::check_filter_order(filter.order())?;
        for &a in filter.alpha() {
            finite("filter alpha", a)?;
        }
        let gain = non_negative("filter gain k", filter.gain())?;
        let n = 2 + order;
        let alg = PolynomialAlgebra::new(n);
        let x: Vec<Polynomial> = (0..n).map(|i| alg.variable(i)).collect();
        let mut drift = x.clone();
        roll_filter_drift(self, filter.alpha(), &alg, &x, &mut drift);
        if alg.used_a_table() {
            return Err(ShipError::Inconsistent(
                "a tabulated restoring or GM variation has no polynomial Itô form; fit polynomials (p2 eqs 18-19) for the closure",
            ));
        }
        let mut b = DMatrix::<f64>::zeros(n, 1);
        b[(noise_row(order), 0)] = noise_intensity(gain);
        Ok(PolynomialSde::new(drift, b)?)
    }
}
