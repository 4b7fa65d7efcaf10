//! Cumulant-neglect closure of order K as a compiled plan, and its right-hand side.

use std::collections::HashMap;

use crate::multi_index::{multi_binomial, sub_indices, up_to_order};
use crate::polynomial::{Exponents, order};
use crate::{ClosureError, PolynomialSde};

/// One product term coef · κ[kappa] · value[source] of a recursion.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Product {
    coef: f64,
    kappa: usize,
    source: usize,
}

/// The moment equations d/dt E[X^c] = E[L x^c] for every c with 1 ≤ |c| ≤ K, closed by
/// setting every cumulant of order above K to zero (K = 2 is p2's Gaussian closure, K = 3 its
/// App. 4). Moments of order above K that the right-hand sides need are computed, at every
/// evaluation, from the cumulants of order ≤ K by the moment recursion restricted to
/// cumulants of order ≤ K — a compiled plan of products, never an expansion into symbols.
///
/// Value layout: `values[0] = 1`, `values[1..=S]` the S state moments (graded order, see
/// [`ClosedMomentSystem::indices`]), then the higher moments.
#[derive(Debug, Clone)]
pub struct ClosedMomentSystem {
    order: usize,
    indices: Vec<Exponents>,
    /// κ[s] = value[1 + s] − Σ products, for s in state order.
    cumulant_plan: Vec<Vec<Product>>,
    /// value[1 + S + h] = Σ products, in order.
    high_plan: Vec<Vec<Product>>,
    high_indices: Vec<Exponents>,
    /// RHS of equation s: Σ coef · value[source].
    equations: Vec<Vec<(f64, usize)>>,
}

/// Most moment equations a closed system may have: order 4 of p2's 8-state roll + filter
/// system (494) fits, order 5 (1286) does not.
pub const MAX_EQUATIONS: usize = 1000;

/// Number of moments of order 1..=k of n variables, C(n + k, k) − 1, without listing them
/// (saturating, so huge systems are counted, not overflowed).
pub fn equation_count(n: usize, k: usize) -> u128 {
    let mut c: u128 = 1;
    for i in 1..=k as u128 {
        c = c.saturating_mul(n as u128 + i) / i;
    }
    c.saturating_sub(1)
}

/// Refuses a closure order whose equations would exceed [`MAX_EQUATIONS`].
///
/// # Errors
/// [`ClosureError::TooManyEquations`] with the count and the highest order that fits.
pub fn check_equation_count(n: usize, k: usize) -> Result<(), ClosureError> {
    let equations = equation_count(n, k);
    if equations > MAX_EQUATIONS as u128 {
        let max_order = (1..k)
            .rev()
            .find(|&o| equation_count(n, o) <= MAX_EQUATIONS as u128)
            .unwrap_or(0);
        return Err(ClosureError::TooManyEquations {
            order: k,
            states: n,
            equations,
            limit: MAX_EQUATIONS,
            max_order,
        });
    }
    Ok(())
}

/// Where the values of a plan come from while it is compiled: the state moments' positions
/// and the higher moments met so far, numbered in the order they are first asked for.
struct Sources {
    k: usize,
    state: HashMap<Exponents, usize>,
    s_len: usize,
    high: HashMap<Exponents, usize>,
    high_indices: Vec<Exponents>,
}

impl Sources {
    /// No higher moments yet; the state moments `indices` of closure order `k`.
    fn new(indices: &[Exponents], k: usize) -> Self {
        let state: HashMap<Exponents, usize> = indices
            .iter()
            .enumerate()
            .map(|(i, c)| (c.clone(), i))
            .collect();
        Self {
            k,
            state,
            s_len: indices.len(),
            high: HashMap::new(),
            high_indices: Vec::new(),
        }
    }

    /// The value slot of moment `c`: 0 for the constant, 1 + s for a state moment, 1 + S + h
    /// for a higher moment (registered on first use).
    fn source_of(&mut self, c: &Exponents) -> usize {
        let o = order(c);
        if o == 0 {
            0
        } else if o <= self.k {
            1 + self.state[c]
        } else if let Some(h) = self.high.get(c) {
            1 + self.s_len + h
        } else {
            self.high.insert(c.clone(), self.high_indices.len());
            self.high_indices.push(c.clone());
            1 + self.s_len + self.high_indices.len() - 1
        }
    }

    /// Terms of m(c) = Σ_d B(c′, d) κ(d + e_i) m(c′ − d) with c′ = c − e_i, i the first
    /// non-zero exponent of c, over the d ≤ c′ that `keep(d, c′)` accepts.
    fn recursion_terms(
        &mut self,
        c: &Exponents,
        keep: &dyn Fn(&Exponents, &Exponents) -> bool,
    ) -> Vec<Product> {
        let i = c.iter().position(|&v| v > 0).expect("order >= 1");
        let mut cp = c.clone();
        cp[i] -= 1;
        let mut terms = Vec::new();
        for d in sub_indices(&cp) {
            if !keep(&d, &cp) {
                continue;
            }
            let mut de = d.clone();
            de[i] += 1;
            let rest: Exponents = cp.iter().zip(&d).map(|(a, b)| a - b).collect();
            terms.push(Product {
                coef: multi_binomial(&cp, &d),
                kappa: self.state[&de],
                source: self.source_of(&rest),
            });
        }
        terms
    }
}

/// A plan of higher moments, their indices and the equations.
type CompiledPlan = (Vec<Vec<Product>>, Vec<Exponents>, Vec<Vec<(f64, usize)>>);

/// Every higher moment depends only on moments of lower order: reorders the higher moments
/// by total order (first appearance within an order) and remaps every source to match.
fn by_total_order(
    high_plan: Vec<Vec<Product>>,
    high_indices: Vec<Exponents>,
    equations: Vec<Vec<(f64, usize)>>,
    s_len: usize,
) -> CompiledPlan {
    let mut by_order: Vec<usize> = (0..high_indices.len()).collect();
    by_order.sort_by_key(|&h| (order(&high_indices[h]), h));
    let mut new_of_old = vec![0; high_indices.len()];
    for (new, &old) in by_order.iter().enumerate() {
        new_of_old[old] = new;
    }
    let remap = |src: usize| {
        if src > s_len {
            1 + s_len + new_of_old[src - 1 - s_len]
        } else {
            src
        }
    };
    let high_plan: Vec<Vec<Product>> = by_order
        .iter()
        .map(|&old| {
            high_plan[old]
                .iter()
                .map(|p| Product {
                    source: remap(p.source),
                    ..*p
                })
                .collect()
        })
        .collect();
    let high_indices: Vec<Exponents> = by_order
        .iter()
        .map(|&old| high_indices[old].clone())
        .collect();
    let equations = equations
        .into_iter()
        .map(|eq| eq.into_iter().map(|(c, src)| (c, remap(src))).collect())
        .collect();
    (high_plan, high_indices, equations)
}

impl ClosedMomentSystem {
    /// Generates and compiles the closed equations of `sde` at closure order `k`.
    ///
    /// # Errors
    /// [`ClosureError::OutOfRange`] for k = 0 or k > 8; [`ClosureError::TooManyEquations`]
    /// when the system would have more than [`MAX_EQUATIONS`] equations (checked before any
    /// are generated).
    pub fn new(sde: &PolynomialSde, k: usize) -> Result<Self, ClosureError> {
        pararoll_numeric::count_within("closure order", k, 1..=8, "1..=8")?;
        let n = sde.dimension();
        check_equation_count(n, k)?;
        let indices = up_to_order(n, k);
        let mut sources = Sources::new(&indices, k);
        let mut equations = Vec::with_capacity(sources.s_len);
        for c in &indices {
            let lc = sde.generator(c);
            let eq: Vec<(f64, usize)> = lc
                .terms()
                .map(|(e, coef)| (coef, sources.source_of(e)))
                .collect();
            equations.push(eq);
        }
        // Cumulant plan.
        let mut cumulant_plan = Vec::with_capacity(sources.s_len);
        for c in &indices {
            let terms = sources.recursion_terms(c, &|d, cp| d != cp);
            cumulant_plan.push(terms);
        }
        // Higher moments: the recursion m(c' + e_i) = Σ_{d ≤ c', |d| < K} B κ(d + e_i) m(c' − d),
        // which may ask for more higher moments; process until closed.
        let mut high_plan: Vec<Vec<Product>> = Vec::new();
        let mut next = 0;
        while next < sources.high_indices.len() {
            let c = sources.high_indices[next].clone();
            let terms = sources.recursion_terms(&c, &|d, _| order(d) < k);
            high_plan.push(terms);
            next += 1;
        }
        let (high_plan, high_indices, equations) =
            by_total_order(high_plan, sources.high_indices, equations, sources.s_len);
        Ok(Self {
            order: k,
            indices,
            cumulant_plan,
            high_plan,
            high_indices,
            equations,
        })
    }

    /// Closure order K.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The state moments' multi-indices, in the order of the state vector.
    pub fn indices(&self) -> &[Exponents] {
        &self.indices
    }

    /// Number of equations (state moments).
    pub fn len(&self) -> usize {
        self.indices.len()
    }

    /// Never true: a system has at least one equation.
    pub fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }

    /// Number of moments of order above K the right-hand sides compute.
    pub fn higher_moments(&self) -> usize {
        self.high_indices.len()
    }

    /// The position of E[X^c] in the state vector, if 1 ≤ |c| ≤ K.
    pub fn position(&self, c: &[u8]) -> Option<usize> {
        self.indices.iter().position(|e| e.as_slice() == c)
    }

    /// The number of state variables of the SDE (the length of every multi-index).
    pub fn state_dimension(&self) -> usize {
        self.indices.first().map_or(0, |e| e.len())
    }

    /// The position of E\[Π X_i^{p_i}\] for `factors` = (i, p_i) (0-based i), so a caller
    /// never spells a multi-index of a given state size: `&[(0, 2)]` is E\[X1²\]. `None` when
    /// an index is beyond the state or the order is outside 1..=K.
    pub fn moment_position(&self, factors: &[(usize, u8)]) -> Option<usize> {
        let mut e = vec![0u8; self.state_dimension()];
        for &(i, p) in factors {
            *e.get_mut(i)? += p;
        }
        self.position(&e)
    }

    /// The state vector of a Gaussian distribution with the given means and covariance
    /// (cumulants above order 2 zero): a consistent starting point for the transient or for
    /// Newton.
    ///
    /// # Errors
    /// [`ClosureError::Inconsistent`] when the sizes differ from the number of states.
    pub fn gaussian_moments(
        &self,
        means: &[f64],
        covariance: &nalgebra::DMatrix<f64>,
    ) -> Result<Vec<f64>, ClosureError> {
        let n = self.indices.first().map_or(0, Vec::len);
        if means.len() != n || covariance.nrows() != n || covariance.ncols() != n {
            return Err(ClosureError::Inconsistent(format!(
                "{n} states need {n} means and an {n}×{n} covariance"
            )));
        }
        let mut kappa: HashMap<Exponents, f64> = HashMap::new();
        for i in 0..n {
            let mut e = vec![0u8; n];
            e[i] = 1;
            kappa.insert(e, means[i]);
            for j in i..n {
                let mut e = vec![0u8; n];
                e[i] += 1;
                e[j] += 1;
                kappa.insert(e, covariance[(i, j)]);
            }
        }
        let m = crate::moments_from_cumulants(&self.indices, &kappa);
        Ok(self.indices.iter().map(|c| m[c]).collect())
    }

    /// A scratch buffer sized for [`ClosedMomentSystem::rhs`].
    pub fn workspace(&self) -> Workspace {
        Workspace {
            values: vec![0.0; 1 + self.indices.len() + self.high_indices.len()],
            kappa: vec![0.0; self.indices.len()],
        }
    }

    /// dm/dt for the state moments `m`, writing into `out` (no allocation).
    pub fn rhs(&self, m: &[f64], out: &mut [f64], ws: &mut Workspace) {
        let s = self.indices.len();
        ws.values[0] = 1.0;
        ws.values[1..=s].copy_from_slice(m);
        for (j, plan) in self.cumulant_plan.iter().enumerate() {
            let mut v = ws.values[1 + j];
            for p in plan {
                v -= p.coef * ws.kappa[p.kappa] * ws.values[p.source];
            }
            ws.kappa[j] = v;
        }
        for (h, plan) in self.high_plan.iter().enumerate() {
            let mut v = 0.0;
            for p in plan {
                v += p.coef * ws.kappa[p.kappa] * ws.values[p.source];
            }
            ws.values[1 + s + h] = v;
        }
        for (o, eq) in out.iter_mut().zip(&self.equations) {
            *o = eq.iter().map(|&(c, src)| c * ws.values[src]).sum();
        }
    }
}

/// Scratch space of [`ClosedMomentSystem::rhs`].
#[derive(Debug, Clone)]
pub struct Workspace {
    values: Vec<f64>,
    kappa: Vec<f64>,
}

#[cfg(test)]
mod equation_count_tests {
    use super::*;

    #[test]
    fn counts_match_the_listed_moments_and_the_cap_names_the_order() {
        for (n, k) in [(1, 4), (2, 6), (8, 2), (8, 3), (8, 4)] {
            assert_eq!(equation_count(n, k), up_to_order(n, k).len() as u128);
        }
        assert_eq!(equation_count(8, 4), 494);
        assert!(check_equation_count(8, 4).is_ok());
        let e = check_equation_count(8, 5).unwrap_err();
        assert!(e.to_string().contains("1286 moment equations"), "{e}");
        assert!(e.to_string().contains("(order 4 here)"), "{e}");
        assert!(equation_count(1000, 8) > 1_000_000);
    }
}
