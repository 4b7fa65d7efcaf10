//! A sea spectrum named by its family and parameters: what a configuration file or a command
//! line chooses, turned into the spectrum by the family's constructor in one place.

use std::sync::Arc;

use crate::{
    Ittc, JONSWAP_MEAN_GAMMA, Jonswap, JonswapNormalisation, PiersonMoskowitz, Spectrum,
    SpectrumError,
};

/// One of the sea spectra of this crate with its parameters. With the `serde` feature it
/// (de)serialises as a table tagged by `kind` (`"pierson-moskowitz"`, `"jonswap"`, …) with
/// the fields below; [`SeaSpectrum::build`] validates them.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Deserialize, serde::Serialize),
    serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)
)]
pub enum SeaSpectrum {
    /// Pierson–Moskowitz from significant height (m) and peak period (s):
    /// [`PiersonMoskowitz::from_hs_tp`].
    PiersonMoskowitz {
        /// Significant wave height Hs, m.
        hs_m: f64,
        /// Peak period Tp, s.
        tp_s: f64,
    },
    /// Pierson–Moskowitz from the wind speed at 10 m (p1 eq 1.21):
    /// [`PiersonMoskowitz::from_wind`].
    PiersonMoskowitzWind {
        /// Wind speed U10, m/s.
        u10_m_s: f64,
    },
    /// JONSWAP from Hs (m), Tp (s) and the peak enhancement γ: [`Jonswap::from_hs_tp`].
    Jonswap {
        /// Significant wave height Hs, m.
        hs_m: f64,
        /// Peak period Tp, s.
        tp_s: f64,
        /// Peak enhancement γ ≥ 1 (default 3.3, the mean JONSWAP spectrum).
        #[cfg_attr(feature = "serde", serde(default = "mean_gamma"))]
        gamma: f64,
        /// How the level is set (default: the standard factor 1 − 0.287 ln γ).
        #[cfg_attr(feature = "serde", serde(default))]
        normalisation: JonswapNormalisation,
    },
    /// JONSWAP of a fetch-limited sea (p1 eq 1.22): [`Jonswap::from_fetch`].
    JonswapFetch {
        /// Wind speed U10, m/s.
        u10_m_s: f64,
        /// Fetch, m.
        fetch_m: f64,
    },
    /// The ITTC spectrum of p2 eq 1 from H1/3 (m) and the mean period T01 (s): [`Ittc::new`].
    Ittc {
        /// Significant wave height H1/3, m.
        h13_m: f64,
        /// Mean period T01, s.
        t01_s: f64,
    },
}

#[cfg(feature = "serde")]
fn mean_gamma() -> f64 {
    JONSWAP_MEAN_GAMMA
}

impl SeaSpectrum {
    /// JONSWAP from Hs and Tp with γ = 3.3 and the standard normalisation when `gamma` is
    /// `None`.
    pub fn jonswap(hs_m: f64, tp_s: f64, gamma: Option<f64>, exact_hs: bool) -> Self {
        Self::Jonswap {
            hs_m,
            tp_s,
            gamma: gamma.unwrap_or(JONSWAP_MEAN_GAMMA),
            normalisation: if exact_hs {
                JonswapNormalisation::Exact
            } else {
                JonswapNormalisation::Standard
            },
        }
    }

    /// The spectrum S(ω), m²·s/rad.
    ///
    /// # Errors
    /// The family constructor's [`SpectrumError::OutOfRange`] naming the parameter.
    pub fn build(&self) -> Result<Arc<dyn Spectrum>, SpectrumError> {
        Ok(match *self {
            Self::PiersonMoskowitz { hs_m, tp_s } => {
                Arc::new(PiersonMoskowitz::from_hs_tp(hs_m, tp_s)?)
            }
            Self::PiersonMoskowitzWind { u10_m_s } => {
                Arc::new(PiersonMoskowitz::from_wind(u10_m_s)?)
            }
            Self::Jonswap {
                hs_m,
                tp_s,
                gamma,
                normalisation,
            } => Arc::new(Jonswap::from_hs_tp(hs_m, tp_s, gamma, normalisation)?),
            Self::JonswapFetch { u10_m_s, fetch_m } => {
                Arc::new(Jonswap::from_fetch(u10_m_s, fetch_m)?)
            }
            Self::Ittc { h13_m, t01_s } => Arc::new(Ittc::new(h13_m, t01_s)?),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SpectralMoments;

    #[test]
    fn each_family_builds_its_constructors_spectrum() {
        let at = [0.3, 0.6, 1.0, 1.7];
        let same = |a: &dyn Spectrum, b: &dyn Spectrum| {
            at.iter()
                .all(|&w| a.density(w).to_bits() == b.density(w).to_bits())
        };
        // The parameters through black_box: LLVM may fold `powi` of a constant at compile time
        // to other bits than the run-time call, which the spec's `build` makes.
        let bb = std::hint::black_box::<f64>;
        let u10 = 15.0;
        let cases: [(SeaSpectrum, Box<dyn Spectrum>); 5] = [
            (
                SeaSpectrum::PiersonMoskowitz {
                    hs_m: 4.0,
                    tp_s: 10.0,
                },
                Box::new(PiersonMoskowitz::from_hs_tp(bb(4.0), bb(10.0)).unwrap()),
            ),
            (
                SeaSpectrum::PiersonMoskowitzWind { u10_m_s: u10 },
                Box::new(PiersonMoskowitz::from_wind(bb(u10)).unwrap()),
            ),
            (
                SeaSpectrum::jonswap(4.0, 10.0, None, true),
                Box::new(
                    Jonswap::from_hs_tp(bb(4.0), bb(10.0), bb(3.3), JonswapNormalisation::Exact)
                        .unwrap(),
                ),
            ),
            (
                SeaSpectrum::JonswapFetch {
                    u10_m_s: 15.0,
                    fetch_m: 1e5,
                },
                Box::new(Jonswap::from_fetch(bb(15.0), bb(1e5)).unwrap()),
            ),
            (
                SeaSpectrum::Ittc {
                    h13_m: 5.0,
                    t01_s: 9.99,
                },
                Box::new(Ittc::new(bb(5.0), bb(9.99)).unwrap()),
            ),
        ];
        for (spec, want) in &cases {
            assert!(
                same(spec.build().unwrap().as_ref(), want.as_ref()),
                "{spec:?}"
            );
        }
        // The exact JONSWAP meets its Hs (an independent check of the mapping).
        let exact = SeaSpectrum::jonswap(4.0, 10.0, Some(2.0), true)
            .build()
            .unwrap();
        assert!((SpectralMoments::of(exact.as_ref(), None).unwrap().hs_m() - 4.0).abs() < 1e-6);
    }

    #[test]
    fn bad_parameters_name_themselves() {
        let e = SeaSpectrum::Ittc {
            h13_m: -1.0,
            t01_s: 9.0,
        }
        .build()
        .err()
        .unwrap();
        assert!(e.to_string().contains("h13_m"), "{e}");
        let e = SeaSpectrum::jonswap(4.0, 10.0, Some(0.5), false)
            .build()
            .err()
            .unwrap();
        assert!(e.to_string().contains("gamma"), "{e}");
    }

    #[cfg(feature = "serde")]
    #[test]
    fn tables_read_with_their_defaults_and_round_trip() {
        let j: SeaSpectrum = toml::from_str("kind = \"jonswap\"\nhs_m = 4.0\ntp_s = 10.0").unwrap();
        assert_eq!(j, SeaSpectrum::jonswap(4.0, 10.0, None, false));
        let e: SeaSpectrum = toml::from_str(
            "kind = \"jonswap\"\nhs_m = 4.0\ntp_s = 10.0\nnormalisation = \"exact\"",
        )
        .unwrap();
        assert_eq!(e, SeaSpectrum::jonswap(4.0, 10.0, None, true));
        let all = [
            SeaSpectrum::PiersonMoskowitz {
                hs_m: 3.0,
                tp_s: 8.0,
            },
            SeaSpectrum::PiersonMoskowitzWind { u10_m_s: 12.0 },
            SeaSpectrum::jonswap(3.0, 8.0, Some(2.0), true),
            SeaSpectrum::JonswapFetch {
                u10_m_s: 12.0,
                fetch_m: 5e4,
            },
            SeaSpectrum::Ittc {
                h13_m: 5.0,
                t01_s: 9.99,
            },
        ];
        for s in all {
            let text = toml::to_string(&s).unwrap();
            assert_eq!(toml::from_str::<SeaSpectrum>(&text).unwrap(), s, "{text}");
        }
        assert!(toml::from_str::<SeaSpectrum>("kind = \"ittc\"\nh13_m = 5.0\nt01 = 9.0").is_err());
    }
}
