//! Multi-indices (monomial exponents) and the multivariate moment–cumulant recursion.

use std::collections::HashMap;

use crate::polynomial::{Exponents, order};

/// Every multi-index of `n` variables with total order exactly `k`, in a fixed order.
pub fn of_order(n: usize, k: usize) -> Vec<Exponents> {
    let mut out = Vec::new();
    let mut current = vec![0u8; n];
    fn rec(pos: usize, left: usize, cur: &mut Vec<u8>, out: &mut Vec<Exponents>) {
        if pos + 1 == cur.len() {
            cur[pos] = left as u8;
            out.push(cur.clone());
            return;
        }
        for v in (0..=left).rev() {
            cur[pos] = v as u8;
            rec(pos + 1, left - v, cur, out);
        }
    }
    if n > 0 {
        rec(0, k, &mut current, &mut out);
    }
    out
}

/// Every multi-index with 1 ≤ order ≤ `max_order`, graded by order.
pub fn up_to_order(n: usize, max_order: usize) -> Vec<Exponents> {
    (1..=max_order).flat_map(|k| of_order(n, k)).collect()
}

/// Every d with 0 ≤ d ≤ c component-wise.
pub(crate) fn sub_indices(c: &[u8]) -> Vec<Exponents> {
    let mut out = vec![Vec::with_capacity(c.len())];
    for &ci in c {
        let mut next = Vec::with_capacity(out.len() * (usize::from(ci) + 1));
        for prefix in &out {
            for v in 0..=ci {
                let mut p = prefix.clone();
                p.push(v);
                next.push(p);
            }
        }
        out = next;
    }
    out
}

/// Π_j binom(c_j, d_j).
pub(crate) fn multi_binomial(c: &[u8], d: &[u8]) -> f64 {
    c.iter()
        .zip(d)
        .map(|(&n, &k)| {
            if k > n {
                return 0.0;
            }
            let k = k.min(n - k);
            let mut r = 1.0;
            for i in 0..k {
                r = r * f64::from(n - i) / f64::from(i + 1);
            }
            r
        })
        .product()
}

/// Moments E[X^c] of every c in `indices` (graded) from cumulants, by the recursion
/// m(c' + e_i) = Σ_{d ≤ c'} B(c', d) κ(d + e_i) m(c' − d) with i the first non-zero index of
/// c; cumulants missing from `cumulants` are zero (the neglect of cumulant closure).
pub fn moments_from_cumulants(
    indices: &[Exponents],
    cumulants: &HashMap<Exponents, f64>,
) -> HashMap<Exponents, f64> {
    let mut m: HashMap<Exponents, f64> = HashMap::new();
    let mut sorted: Vec<Exponents> = indices.to_vec();
    sorted.sort_by_key(|c| order(c));
    fn moment(
        c: &Exponents,
        kappa: &HashMap<Exponents, f64>,
        memo: &mut HashMap<Exponents, f64>,
    ) -> f64 {
        if order(c) == 0 {
            return 1.0;
        }
        if let Some(v) = memo.get(c) {
            return *v;
        }
        let i = c.iter().position(|&k| k > 0).expect("non-zero order");
        let mut cp = c.clone();
        cp[i] -= 1;
        let mut total = 0.0;
        for d in sub_indices(&cp) {
            let mut de = d.clone();
            de[i] += 1;
            let k = kappa.get(&de).copied().unwrap_or(0.0);
            if k == 0.0 {
                continue;
            }
            let rest: Exponents = cp.iter().zip(&d).map(|(a, b)| a - b).collect();
            total += multi_binomial(&cp, &d) * k * moment(&rest, kappa, memo);
        }
        memo.insert(c.clone(), total);
        total
    }
    for c in &sorted {
        let v = moment(c, cumulants, &mut m);
        m.insert(c.clone(), v);
    }
    m
}

/// Cumulants κ(c) of every c in `indices` (graded, and closed under taking sub-indices) from
/// the moments, by inverting the same recursion.
pub fn cumulants_from_moments(
    indices: &[Exponents],
    moments: &HashMap<Exponents, f64>,
) -> HashMap<Exponents, f64> {
    let mut sorted: Vec<Exponents> = indices.to_vec();
    sorted.sort_by_key(|c| order(c));
    let mut kappa: HashMap<Exponents, f64> = HashMap::new();
    let moment = |c: &Exponents| {
        if order(c) == 0 {
            1.0
        } else {
            moments.get(c).copied().unwrap_or(0.0)
        }
    };
    for c in &sorted {
        let i = c.iter().position(|&k| k > 0).expect("non-zero order");
        let mut cp = c.clone();
        cp[i] -= 1;
        let mut value = moment(c);
        for d in sub_indices(&cp) {
            if d == cp {
                continue;
            }
            let mut de = d.clone();
            de[i] += 1;
            let rest: Exponents = cp.iter().zip(&d).map(|(a, b)| a - b).collect();
            value -=
                multi_binomial(&cp, &d) * kappa.get(&de).copied().unwrap_or(0.0) * moment(&rest);
        }
        kappa.insert(c.clone(), value);
    }
    kappa
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_of_the_p2_system() {
        let counts: Vec<usize> = (1..=4).map(|k| of_order(8, k).len()).collect();
        assert_eq!(counts, vec![8, 36, 120, 330]);
        assert_eq!(up_to_order(8, 3).len(), 164);
        assert_eq!(up_to_order(8, 4).len(), 494);
    }

    #[test]
    fn binomials() {
        assert_eq!(multi_binomial(&[4, 3], &[2, 1]), 6.0 * 3.0);
        assert_eq!(multi_binomial(&[5], &[5]), 1.0);
        assert_eq!(multi_binomial(&[5], &[0]), 1.0);
    }
}
