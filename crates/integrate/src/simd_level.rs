//! The SIMD instruction level a lockstep ensemble runs at: the widest the CPU has, or one
//! named level (for benchmarks and for checking that the level does not change the result).

use crate::IntegrateError;

/// A SIMD dispatch level for [`pulp::Arch::dispatch`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum SimdLevel {
    /// The widest level this CPU supports, detected at run time.
    #[default]
    Best,
    /// No vector instructions beyond the target's baseline (one f64 per lane group).
    Scalar,
    /// x86-64-v3: AVX2 and FMA, 4 f64 per vector.
    Avx2,
    /// x86-64-v4: AVX-512 F/BW/CD/DQ/VL, 8 f64 per vector.
    Avx512,
}

impl SimdLevel {
    /// Every level: `best`, then the named levels from narrowest to widest.
    pub const ALL: [SimdLevel; 4] = [
        SimdLevel::Best,
        SimdLevel::Scalar,
        SimdLevel::Avx2,
        SimdLevel::Avx512,
    ];

    /// The level's name: `best`, `scalar`, `avx2` or `avx512`.
    pub fn name(self) -> &'static str {
        match self {
            SimdLevel::Best => "best",
            SimdLevel::Scalar => "scalar",
            SimdLevel::Avx2 => "avx2",
            SimdLevel::Avx512 => "avx512",
        }
    }

    /// The level called `name` (see [`SimdLevel::name`]).
    ///
    /// # Errors
    /// [`IntegrateError::UnknownSimdLevel`] for any other name.
    pub fn parse(name: &str) -> Result<Self, IntegrateError> {
        Self::ALL
            .into_iter()
            .find(|l| l.name() == name)
            .ok_or_else(|| IntegrateError::UnknownSimdLevel {
                name: name.to_owned(),
            })
    }

    /// The dispatcher for this level.
    ///
    /// # Errors
    /// [`IntegrateError::SimdUnavailable`] when this CPU (or target) lacks the level.
    pub fn arch(self) -> Result<pulp::Arch, IntegrateError> {
        let missing = Err(IntegrateError::SimdUnavailable { level: self.name() });
        match self {
            SimdLevel::Best => Ok(pulp::Arch::new()),
            SimdLevel::Scalar => Ok(pulp::Arch::Scalar),
            #[cfg(target_arch = "x86_64")]
            SimdLevel::Avx2 => pulp::x86::V3::try_new().map_or(missing, |v| Ok(pulp::Arch::V3(v))),
            #[cfg(target_arch = "x86_64")]
            SimdLevel::Avx512 => {
                pulp::x86::V4::try_new().map_or(missing, |v| Ok(pulp::Arch::V4(v)))
            }
            #[cfg(not(target_arch = "x86_64"))]
            SimdLevel::Avx2 | SimdLevel::Avx512 => missing,
        }
    }

    /// The named level [`SimdLevel::Best`] resolves to on this CPU.
    pub fn detected() -> Self {
        [SimdLevel::Avx512, SimdLevel::Avx2]
            .into_iter()
            .find(|l| l.arch().is_ok())
            .unwrap_or(SimdLevel::Scalar)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_refused() {
        for l in SimdLevel::ALL {
            assert_eq!(SimdLevel::parse(l.name()), Ok(l));
        }
        let e = SimdLevel::parse("sse9").unwrap_err();
        assert!(
            e.to_string().contains("sse9") && e.to_string().contains("avx512"),
            "{e}"
        );
        assert!(SimdLevel::Scalar.arch().is_ok() && SimdLevel::Best.arch().is_ok());
        assert!(SimdLevel::detected().arch().is_ok());
    }
}
