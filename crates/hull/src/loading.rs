//! A loading condition: the level draught, the stability as KG or GM, and the water density,
//! applied to any hull geometry in one place (the CLI's flags, the assessment's `[ship]` table
//! and the Python binding all name one of these). With the `serde` feature it reads as a table
//! `{ draught_m, kg_m or gm_m, rho_kg_m3 }`.

use crate::{HullError, Hydrostatics, LoadedHull, Perpendiculars};

/// The vertical position of the centre of gravity, given either way.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stability {
    /// KG, m above the baseline: GM follows from the hydrostatics.
    Kg {
        /// KG, m.
        kg_m: f64,
    },
    /// Calm-water GM, m: KG = KM − GM.
    Gm {
        /// GM, m.
        gm_m: f64,
    },
}

impl Stability {
    /// The one of `kg_m` and `gm_m` that is given; `None` when both or neither are (the
    /// caller names its own inputs in the error).
    pub fn from_kg_or_gm(kg_m: Option<f64>, gm_m: Option<f64>) -> Option<Self> {
        match (kg_m, gm_m) {
            (Some(kg_m), None) => Some(Self::Kg { kg_m }),
            (None, Some(gm_m)) => Some(Self::Gm { gm_m }),
            _ => None,
        }
    }
}

/// A loading condition of a hull floating level in calm water.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loading {
    /// Level draught, m.
    pub draught_m: f64,
    /// KG or GM.
    pub stability: Stability,
    /// Water density, kg/m³ (sea water, 1025, by default in the serde form).
    pub rho_kg_m3: f64,
}

impl Loading {
    /// `hull` loaded so: [`LoadedHull::new`] for a KG, [`LoadedHull::with_gm`] for a GM.
    ///
    /// # Errors
    /// As those constructors (a draught, KG, GM or density out of range, named).
    pub fn load<H: Hydrostatics>(
        &self,
        hull: H,
        perpendiculars: Perpendiculars,
    ) -> Result<LoadedHull<H>, HullError> {
        match self.stability {
            Stability::Kg { kg_m } => {
                LoadedHull::new(hull, perpendiculars, self.draught_m, kg_m, self.rho_kg_m3)
            }
            Stability::Gm { gm_m } => {
                LoadedHull::with_gm(hull, perpendiculars, self.draught_m, gm_m, self.rho_kg_m3)
            }
        }
    }
}

#[cfg(feature = "serde")]
mod serde_form {
    use serde::de::Error as _;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use pararoll_numeric::SEA_WATER_DENSITY_KG_M3;

    use super::{Loading, Stability};

    fn sea_water() -> f64 {
        SEA_WATER_DENSITY_KG_M3
    }

    #[derive(Deserialize, Serialize)]
    #[serde(deny_unknown_fields)]
    struct Table {
        draught_m: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        kg_m: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        gm_m: Option<f64>,
        #[serde(default = "sea_water")]
        rho_kg_m3: f64,
    }

    impl<'de> Deserialize<'de> for Loading {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            let t = Table::deserialize(d)?;
            let stability = Stability::from_kg_or_gm(t.kg_m, t.gm_m)
                .ok_or_else(|| D::Error::custom("kg_m, gm_m: give exactly one"))?;
            Ok(Loading {
                draught_m: t.draught_m,
                stability,
                rho_kg_m3: t.rho_kg_m3,
            })
        }
    }

    impl Serialize for Loading {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            let (kg_m, gm_m) = match self.stability {
                Stability::Kg { kg_m } => (Some(kg_m), None),
                Stability::Gm { gm_m } => (None, Some(gm_m)),
            };
            Table {
                draught_m: self.draught_m,
                kg_m,
                gm_m,
                rho_kg_m3: self.rho_kg_m3,
            }
            .serialize(s)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{C11Particulars, c11_standin};
    use pararoll_numeric::SEA_WATER_DENSITY_KG_M3;

    #[test]
    fn kg_and_gm_loadings_of_one_hull_agree() {
        let standin = c11_standin(&C11Particulars::TABLE3).unwrap();
        let (hull, perp) = (standin.hull().clone(), standin.perpendiculars());
        let draught_m = standin.particulars().draught_m;
        let by_gm = Loading {
            draught_m,
            stability: Stability::Gm { gm_m: 1.965 },
            rho_kg_m3: SEA_WATER_DENSITY_KG_M3,
        }
        .load(hull.clone(), perp)
        .unwrap();
        let by_kg = Loading {
            draught_m,
            stability: Stability::Kg { kg_m: by_gm.kg_m() },
            rho_kg_m3: SEA_WATER_DENSITY_KG_M3,
        }
        .load(hull, perp)
        .unwrap();
        assert!((by_kg.particulars().gm_m - 1.965).abs() < 1e-9);
        assert_eq!(Stability::from_kg_or_gm(Some(1.0), Some(2.0)), None);
        assert_eq!(Stability::from_kg_or_gm(None, None), None);
    }

    #[cfg(feature = "serde")]
    #[test]
    fn a_table_needs_exactly_one_of_kg_and_gm() {
        let l: Loading = toml::from_str("draught_m = 11.5\ngm_m = 1.965").unwrap();
        assert_eq!(l.stability, Stability::Gm { gm_m: 1.965 });
        assert_eq!(l.rho_kg_m3, SEA_WATER_DENSITY_KG_M3);
        let both = toml::from_str::<Loading>("draught_m = 11.5\ngm_m = 1.0\nkg_m = 9.0");
        assert!(both.unwrap_err().to_string().contains("exactly one"));
        let back: Loading = toml::from_str(&toml::to_string(&l).unwrap()).unwrap();
        assert_eq!(back, l);
    }
}
