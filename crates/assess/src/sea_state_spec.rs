//! A sea state of an assessment: its spectrum family and parameters and its probability. It is
//! read from a `[[sea_states]]` entry or a positive `[scatter]` cell and checked once, its
//! fields named as the user wrote them (`sea_states[i].hs`, or `scatter.hs_m[i]` for a cell);
//! a [`SeaStateSpec`] always describes a spectrum that can be built.

use pararoll_spectra::SeaSpectrum;
use serde::Deserialize;

use crate::AssessError;
use crate::field_check::{check, config};

/// One `[[sea_states]]` entry as written (docs/assess.md), before its check.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SeaStateToml {
    /// Spectrum family: `pm`, `jonswap` or `ittc`.
    pub(crate) kind: String,
    /// Significant wave height (H1/3 for ITTC), m.
    pub(crate) hs: Option<f64>,
    /// Peak period, s (PM, JONSWAP).
    pub(crate) tp: Option<f64>,
    /// Mean period T01, s (ITTC).
    pub(crate) t01: Option<f64>,
    /// JONSWAP peak enhancement γ (default 3.3).
    pub(crate) gamma: Option<f64>,
    /// Probability (weight) of the sea state in the operational rate (default 1).
    #[serde(default = "one")]
    pub(crate) probability: f64,
    /// The `[scatter]` cell (row, column) it came from; `None` for a `[[sea_states]]` entry.
    #[serde(skip)]
    pub(crate) cell: Option<(usize, usize)>,
}

impl SeaStateToml {
    /// The path of field `field` as the user wrote it: `sea_states[i].hs`, or for a scatter
    /// cell (row i, column j) `scatter.hs_m[i]`, `scatter.period_s[j]` (tp or t01),
    /// `scatter.probability[i][j]`, `scatter.kind`, `scatter.gamma`.
    fn path_of(&self, index: usize, field: &str) -> String {
        match self.cell {
            None => format!("sea_states[{index}].{field}"),
            Some((i, j)) => match field {
                "hs" => format!("scatter.hs_m[{i}]"),
                "tp" | "t01" => format!("scatter.period_s[{j}] ({field})"),
                "probability" => format!("scatter.probability[{i}][{j}]"),
                other => format!("scatter.{other}"),
            },
        }
    }

    /// The sea state as a whole: `sea_states[i]`, or `scatter cell [i][j]`.
    fn name(&self, index: usize) -> String {
        match self.cell {
            None => format!("sea_states[{index}]"),
            Some((i, j)) => format!("scatter cell [{i}][{j}]"),
        }
    }
}

fn one() -> f64 {
    1.0
}

/// The spectrum family of a sea state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeaStateKind {
    /// Pierson–Moskowitz from Hs and Tp (p1 eq 1.19), `kind = "pm"`.
    PiersonMoskowitz,
    /// JONSWAP from Hs, Tp and γ (p1 eq 1.22), `kind = "jonswap"`.
    Jonswap,
    /// ITTC from H1/3 and T01 (p2 eq 1), `kind = "ittc"`.
    Ittc,
}

impl SeaStateKind {
    /// The name the file gives it: `"pm"`, `"jonswap"` or `"ittc"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::PiersonMoskowitz => "pm",
            Self::Jonswap => "jonswap",
            Self::Ittc => "ittc",
        }
    }
}

/// A checked sea state: a known family with the parameters it needs and no other, each
/// positive, a spectrum the family's constructor accepts, and a probability ≥ 0. Made as part
/// of an [`crate::Assessment`].
#[derive(Debug, Clone, PartialEq)]
pub struct SeaStateSpec {
    kind: SeaStateKind,
    written: SeaStateToml,
    pub(crate) sea: SeaSpectrum,
}

impl SeaStateSpec {
    /// Checks sea state `index` of the expanded list, its fields named as the user wrote them
    /// (`sea_states[index].…`, or the `[scatter]` field the cell came from).
    pub(crate) fn check(index: usize, st: SeaStateToml) -> Result<Self, AssessError> {
        let at = st.name(index);
        let kind = match st.kind.as_str() {
            "pm" => SeaStateKind::PiersonMoskowitz,
            "jonswap" => SeaStateKind::Jonswap,
            "ittc" => SeaStateKind::Ittc,
            other => {
                return config(format!(
                    "{} = \"{other}\": allowed \"pm\", \"jonswap\" or \"ittc\"",
                    st.path_of(index, "kind")
                ));
            }
        };
        for (name, value) in [
            ("hs", st.hs),
            ("tp", st.tp),
            ("t01", st.t01),
            ("gamma", st.gamma),
        ] {
            if let Some(v) = value {
                check(&st.path_of(index, name), v, v > 0.0, "(0, inf)")?;
            }
        }
        check(
            &st.path_of(index, "probability"),
            st.probability,
            st.probability >= 0.0,
            "[0, inf)",
        )?;
        let sea = sea_of(index, &at, kind, &st)?;
        if let Err(e) = sea.build() {
            return config(format!("{at}: {e}"));
        }
        Ok(Self {
            kind,
            written: st,
            sea,
        })
    }

    /// The spectrum family.
    pub fn kind(&self) -> SeaStateKind {
        self.kind
    }

    /// `hs`: the significant wave height (H1/3 for ITTC), m.
    pub fn hs_m(&self) -> Option<f64> {
        self.written.hs
    }

    /// `tp`: the peak period, s (PM, JONSWAP).
    pub fn tp_s(&self) -> Option<f64> {
        self.written.tp
    }

    /// `t01`: the mean period T01, s (ITTC).
    pub fn t01_s(&self) -> Option<f64> {
        self.written.t01
    }

    /// `gamma`: the JONSWAP peak enhancement γ as given (`None`: 3.3).
    pub fn gamma(&self) -> Option<f64> {
        self.written.gamma
    }

    /// `probability`: the weight of the sea state in the operational rate.
    pub fn probability(&self) -> f64 {
        self.written.probability
    }
}

/// The spectrum of a sea state of family `kind`: PM takes `hs` and `tp`, JONSWAP `hs`, `tp` and
/// optionally `gamma`, ITTC `hs` (H1/3) and `t01`; a parameter the family does not take is an
/// error, not ignored.
fn sea_of(
    index: usize,
    at: &str,
    kind: SeaStateKind,
    st: &SeaStateToml,
) -> Result<SeaSpectrum, AssessError> {
    let name = kind.name();
    // A scatter's columns are all of one period, which `scatter.period` chose.
    let not_here = |names: &[(&str, bool)]| match names.iter().find(|(_, given)| *given) {
        Some((field @ ("tp" | "t01"), _)) if st.cell.is_some() => config(format!(
            "scatter.period = \"{field}\": does not apply to kind = \"{name}\""
        )),
        Some((field, _)) => config(format!(
            "{}: does not apply to kind = \"{name}\"",
            st.path_of(index, field)
        )),
        None => Ok(()),
    };
    let needs = |what: &str| config(format!("{at}: kind = \"{name}\" needs {what}"));
    match kind {
        SeaStateKind::PiersonMoskowitz => {
            not_here(&[("t01", st.t01.is_some()), ("gamma", st.gamma.is_some())])?;
            let (Some(hs_m), Some(tp_s)) = (st.hs, st.tp) else {
                return needs("hs and tp");
            };
            Ok(SeaSpectrum::PiersonMoskowitz { hs_m, tp_s })
        }
        SeaStateKind::Jonswap => {
            not_here(&[("t01", st.t01.is_some())])?;
            let (Some(hs), Some(tp)) = (st.hs, st.tp) else {
                return needs("hs and tp");
            };
            Ok(SeaSpectrum::jonswap(hs, tp, st.gamma, false))
        }
        SeaStateKind::Ittc => {
            not_here(&[("tp", st.tp.is_some()), ("gamma", st.gamma.is_some())])?;
            let (Some(h13_m), Some(t01_s)) = (st.hs, st.t01) else {
                return needs("hs (H1/3) and t01");
            };
            Ok(SeaSpectrum::Ittc { h13_m, t01_s })
        }
    }
}
