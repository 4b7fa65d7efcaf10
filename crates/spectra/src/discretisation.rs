//! Frequency discretisations of a spectrum for wave synthesis (p1 eqs 1.23–1.25, p2 eq 12).

use rand::{Rng, RngExt};

use crate::{CumulativeEnergy, Spectrum, SpectrumError};

/// How the frequencies of a [`Discretisation`] were chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum DiscretisationMethod {
    /// N equal bins over a band, ω_k at the bin midpoints, Δω_k the bin width.
    Uniform,
    /// N bins of equal energy σ²/N (p2 ref. 38): ω_k at the energy median of bin k.
    EqualEnergy,
    /// N frequencies drawn independently from p(ω) = S(ω)/σ² (p1 eq 1.25).
    RandomFrequencies,
}

/// Frequencies ω_k (rad/s) with widths Δω_k (rad/s) such that Σ S(ω_k) Δω_k ≈ σ².
///
/// For [`DiscretisationMethod::EqualEnergy`] and [`DiscretisationMethod::RandomFrequencies`]
/// every component carries exactly σ²/N: Δω_k = σ²/(N S(ω_k)) is the width that gives
/// S(ω_k) Δω_k the bin's energy, so the sum equals σ² to the quadrature tolerance (1e-10).
/// For [`DiscretisationMethod::Uniform`] the sum is the midpoint rule over the band, whose
/// relative error [`Discretisation::relative_variance_error`] reports (the default band holds
/// all but 1e-4 of the energy).
#[derive(Debug, Clone, PartialEq)]
pub struct Discretisation {
    method: DiscretisationMethod,
    omega_rad_s: Vec<f64>,
    delta_omega_rad_s: Vec<f64>,
    bin_variance_m2: Vec<f64>,
    spectrum_variance_m2: f64,
}

/// Share of the energy left out of the default band of a uniform discretisation.
pub const UNIFORM_DEFAULT_TRUNCATION: f64 = 1e-4;

fn component_count(n: usize) -> Result<usize, SpectrumError> {
    Ok(pararoll_numeric::count_within(
        "components",
        n,
        1..=1_000_000,
        "1 to 1e6 (more cosines than a record has frequencies add cost, not accuracy)",
    )?)
}

impl Discretisation {
    /// `n` uniform bins over `band_rad_s` = (lower, upper), or by default over the band between
    /// the energy quantiles 5e-5 and 1 − 5e-5.
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] for n = 0, [`SpectrumError::InvalidBand`] for a band that
    /// is not finite with 0 ≤ lower < upper, [`SpectrumError::ZeroVariance`], quadrature errors.
    pub fn uniform<S: Spectrum + ?Sized>(
        spectrum: &S,
        n: usize,
        band_rad_s: Option<(f64, f64)>,
    ) -> Result<Self, SpectrumError> {
        let n = component_count(n)?;
        let energy = CumulativeEnergy::new(spectrum)?;
        let (lo, hi) = match band_rad_s {
            Some((lo, hi)) => {
                if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && hi > lo) {
                    return Err(SpectrumError::InvalidBand {
                        lower_rad_s: lo,
                        upper_rad_s: hi,
                        reason: "need finite edges with 0 <= lower < upper",
                    });
                }
                (lo, hi)
            }
            None => (
                energy.quantile(0.5 * UNIFORM_DEFAULT_TRUNCATION)?,
                energy.quantile(1.0 - 0.5 * UNIFORM_DEFAULT_TRUNCATION)?,
            ),
        };
        let d = (hi - lo) / n as f64;
        let omega: Vec<f64> = (0..n).map(|k| lo + (k as f64 + 0.5) * d).collect();
        let bins: Vec<f64> = omega.iter().map(|&w| spectrum.density(w) * d).collect();
        Ok(Self::finish(
            DiscretisationMethod::Uniform,
            omega,
            vec![d; n],
            bins,
            energy.variance_m2(),
        ))
    }

    /// `n` bins of equal energy σ²/N; ω_k is the frequency below which (k − ½)/N of the
    /// energy lies.
    ///
    /// # Errors
    /// [`SpectrumError::OutOfRange`] for n = 0, [`SpectrumError::ZeroVariance`], quadrature
    /// errors.
    pub fn equal_energy<S: Spectrum + ?Sized>(
        spectrum: &S,
        n: usize,
    ) -> Result<Self, SpectrumError> {
        let n = component_count(n)?;
        let energy = CumulativeEnergy::new(spectrum)?;
        let omega = (0..n)
            .map(|k| energy.quantile((k as f64 + 0.5) / n as f64))
            .collect::<Result<Vec<_>, _>>()?;
        Self::equal_share(DiscretisationMethod::EqualEnergy, spectrum, omega, &energy)
    }

    /// `n` frequencies drawn from p(ω) = S(ω)/σ² (p1 eq 1.25) by inverse transform of
    /// uniform variates from `rng`, sorted ascending; each carries σ²/N.
    ///
    /// # Errors
    /// As [`Discretisation::equal_energy`].
    pub fn random_frequencies<S: Spectrum + ?Sized, R: Rng + ?Sized>(
        spectrum: &S,
        n: usize,
        rng: &mut R,
    ) -> Result<Self, SpectrumError> {
        let n = component_count(n)?;
        let energy = CumulativeEnergy::new(spectrum)?;
        let mut omega = Vec::with_capacity(n);
        while omega.len() < n {
            let u: f64 = rng.random();
            if u > 0.0 {
                omega.push(energy.quantile(u)?);
            }
        }
        omega.sort_by(f64::total_cmp);
        Self::equal_share(
            DiscretisationMethod::RandomFrequencies,
            spectrum,
            omega,
            &energy,
        )
    }

    fn equal_share<S: Spectrum + ?Sized>(
        method: DiscretisationMethod,
        spectrum: &S,
        omega: Vec<f64>,
        energy: &CumulativeEnergy<'_, S>,
    ) -> Result<Self, SpectrumError> {
        let share = energy.variance_m2() / omega.len() as f64;
        let mut delta = Vec::with_capacity(omega.len());
        for &w in &omega {
            let s = spectrum.density(w);
            if !(s > 0.0 && s.is_finite()) {
                return Err(SpectrumError::NonFiniteIntegrand { omega_rad_s: w });
            }
            delta.push(share / s);
        }
        let n = omega.len();
        Ok(Self::finish(
            method,
            omega,
            delta,
            vec![share; n],
            energy.variance_m2(),
        ))
    }

    fn finish(
        method: DiscretisationMethod,
        omega_rad_s: Vec<f64>,
        delta_omega_rad_s: Vec<f64>,
        bin_variance_m2: Vec<f64>,
        spectrum_variance_m2: f64,
    ) -> Self {
        Self {
            method,
            omega_rad_s,
            delta_omega_rad_s,
            bin_variance_m2,
            spectrum_variance_m2,
        }
    }

    /// The method that made this discretisation.
    pub fn method(&self) -> DiscretisationMethod {
        self.method
    }
    /// Number of components N.
    pub fn len(&self) -> usize {
        self.omega_rad_s.len()
    }
    /// Always false: a discretisation has at least one component.
    pub fn is_empty(&self) -> bool {
        self.omega_rad_s.is_empty()
    }
    /// Component frequencies ω_k, rad/s, ascending.
    pub fn omega_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }
    /// Component widths Δω_k, rad/s.
    pub fn delta_omega_rad_s(&self) -> &[f64] {
        &self.delta_omega_rad_s
    }
    /// Component variances S(ω_k) Δω_k, m²; the amplitude of a fixed-amplitude component is
    /// √(2 S Δω) (p2 eq 12).
    pub fn bin_variance_m2(&self) -> &[f64] {
        &self.bin_variance_m2
    }
    /// Σ S(ω_k) Δω_k, m².
    pub fn variance_m2(&self) -> f64 {
        self.bin_variance_m2.iter().sum()
    }
    /// The spectrum's own variance σ² = m0, m².
    pub fn spectrum_variance_m2(&self) -> f64 {
        self.spectrum_variance_m2
    }
    /// (Σ S Δω − σ²)/σ².
    pub fn relative_variance_error(&self) -> f64 {
        self.variance_m2() / self.spectrum_variance_m2 - 1.0
    }
}
