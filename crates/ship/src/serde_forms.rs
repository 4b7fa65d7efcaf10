//! The serde forms of the models (feature `serde`): tables of their parameters under the names
//! the docs give them, units in the names where they have one. Deserialising validates
//! through the models' own constructors, so a table out of range is refused with the
//! constructor's error (naming the parameter and its allowed range) and unknown keys are
//! refused too.

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::{DampedMathieu, GmVariation, ParametricPendulum, Restoring, RollModel};

/// Serde for a model with public fields: a table of exactly those fields (each optionally
/// renamed), deserialised through the validating function `$check`. The destructuring is
/// exhaustive, so a field added to the model without a serde form does not compile.
macro_rules! validated_table {
    ($ty:ident, $check:expr, { $($(#[$attr:meta])* $field:ident: $t:ty),+ $(,)? }) => {
        const _: () = {
            #[derive(Deserialize, Serialize)]
            #[serde(deny_unknown_fields)]
            struct Table {
                $($(#[$attr])* $field: $t),+
            }

            impl<'de> Deserialize<'de> for $ty {
                fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                    let Table { $($field),+ } = Table::deserialize(d)?;
                    let check: fn($ty) -> Result<$ty, crate::ShipError> = $check;
                    check($ty { $($field),+ }).map_err(D::Error::custom)
                }
            }

            impl Serialize for $ty {
                fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                    let $ty { $($field),+ } = *self;
                    Table { $($field),+ }.serialize(s)
                }
            }
        };
    };
}

validated_table!(DampedMathieu, |m| DampedMathieu::new(m.b, m.c, m.d, m.omega), {
    b: f64,
    c: f64,
    d: f64,
    omega: f64,
});

validated_table!(
    ParametricPendulum,
    |p| ParametricPendulum::new(p.b, p.omega0, p.h, p.omega),
    { b: f64, omega0: f64, h: f64, omega: f64 }
);

/// A restoring or GM table: abscissae and values.
#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RestoringTable {
    phi_rad: Vec<f64>,
    gz_over_gm: Vec<f64>,
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct GmTable {
    y_m: Vec<f64>,
    delta_gm_m: Vec<f64>,
}

/// [`RollModel`] as a table: `beta1` (1/s), `beta3` (s/rad²), `omega0` (rad/s), `gm_m` (m),
/// the restoring as `gamma` (γ1, γ3, …, γ9 of GZ/GM) or `restoring_table`, and the GM
/// variation as `rho` (ρ1, ρ2, … in m/mⁿ) or `gm_table`.
#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RollTable {
    beta1: f64,
    beta3: f64,
    omega0: f64,
    gm_m: f64,
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "pararoll_numeric::exact_length::option_array"
    )]
    gamma: Option<[f64; 5]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    restoring_table: Option<RestoringTable>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    rho: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    gm_table: Option<GmTable>,
}

impl<'de> Deserialize<'de> for RollModel {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let t = RollTable::deserialize(d)?;
        let restoring = match (t.gamma, t.restoring_table) {
            (Some(g), None) => Restoring::OddPolynomial(g),
            (None, Some(r)) => Restoring::Table {
                phi_rad: r.phi_rad,
                gz_over_gm: r.gz_over_gm,
            },
            _ => {
                return Err(D::Error::custom(
                    "the roll model needs exactly one of `gamma` and `restoring_table`",
                ));
            }
        };
        let gm_variation = match (t.rho, t.gm_table) {
            (Some(rho), None) => GmVariation::Polynomial(rho),
            (None, Some(g)) => GmVariation::Table {
                y_m: g.y_m,
                delta_gm_m: g.delta_gm_m,
            },
            _ => {
                return Err(D::Error::custom(
                    "the roll model needs exactly one of `rho` and `gm_table`",
                ));
            }
        };
        RollModel::new(t.beta1, t.beta3, t.omega0, t.gm_m, restoring, gm_variation)
            .map_err(D::Error::custom)
    }
}

impl Serialize for RollModel {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let (gamma, restoring_table) = match &self.restoring {
            Restoring::OddPolynomial(g) => (Some(*g), None),
            Restoring::Table {
                phi_rad,
                gz_over_gm,
            } => (
                None,
                Some(RestoringTable {
                    phi_rad: phi_rad.clone(),
                    gz_over_gm: gz_over_gm.clone(),
                }),
            ),
        };
        let (rho, gm_table) = match &self.gm_variation {
            GmVariation::Polynomial(rho) => (Some(rho.clone()), None),
            GmVariation::Table { y_m, delta_gm_m } => (
                None,
                Some(GmTable {
                    y_m: y_m.clone(),
                    delta_gm_m: delta_gm_m.clone(),
                }),
            ),
        };
        RollTable {
            beta1: self.beta1,
            beta3: self.beta3,
            omega0: self.omega0,
            gm_m: self.gm_m,
            gamma,
            restoring_table,
            rho,
            gm_table,
        }
        .serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{
        SpringDoublePendulum, SpringDoublePendulumParams, SpringPendulum, SpringPendulumParams,
    };
    use proptest::prelude::*;

    fn roll_toml(extra: &str) -> String {
        format!("beta1 = 0.004\nbeta3 = 4.25\nomega0 = 0.25\ngm_m = 1.965\n{extra}")
    }

    #[test]
    fn a_roll_table_reads_as_the_constructed_model() {
        let m: RollModel = toml::from_str(&roll_toml(
            "gamma = [1.0, -0.3, 0.0, 0.0, 0.0]\nrho = [0.35, 0.05]",
        ))
        .unwrap();
        let want = RollModel::new(
            0.004,
            4.25,
            0.25,
            1.965,
            Restoring::OddPolynomial([1.0, -0.3, 0.0, 0.0, 0.0]),
            GmVariation::Polynomial(vec![0.35, 0.05]),
        )
        .unwrap();
        assert_eq!(m, want);
        let tables: RollModel = toml::from_str(&roll_toml(
            "restoring_table = { phi_rad = [0.0, 0.5], gz_over_gm = [0.0, 0.4] }\n\
             gm_table = { y_m = [-1.0, 1.0], delta_gm_m = [0.3, -0.3] }",
        ))
        .unwrap();
        assert_eq!(
            toml::from_str::<RollModel>(&toml::to_string(&tables).unwrap()).unwrap(),
            tables
        );
    }

    #[test]
    fn bad_tables_are_refused_naming_the_parameter() {
        let err = |text: &str| toml::from_str::<RollModel>(text).unwrap_err().to_string();
        let negative = roll_toml("gamma = [1.0, 0.0, 0.0, 0.0, 0.0]\nrho = [0.3]")
            .replace("gm_m = 1.965", "gm_m = -1.0");
        assert!(err(&negative).contains("gm_m"), "{}", err(&negative));
        let both = roll_toml(
            "gamma = [1.0, 0.0, 0.0, 0.0, 0.0]\nrestoring_table = { phi_rad = [0.0, 0.5], \
             gz_over_gm = [0.0, 0.4] }\nrho = [0.3]",
        );
        assert!(
            err(&both).contains("exactly one of `gamma`"),
            "{}",
            err(&both)
        );
        // Six γ for five: refused, not truncated.
        let six = roll_toml("gamma = [1.0, 0.0, 0.0, 0.0, 0.0, 99.0]\nrho = [0.3]");
        assert!(
            err(&six).contains("gamma") && err(&six).contains("exactly 5"),
            "{}",
            err(&six)
        );
        // A restoring table with a repeated heel, through the serde form.
        let repeated = roll_toml(
            "restoring_table = { phi_rad = [0.0, 0.5, 0.5], gz_over_gm = [0.0, 0.4, 0.5] }\n\
             rho = [0.3]",
        );
        assert!(
            err(&repeated).contains("restoring table")
                && err(&repeated).contains("strictly increasing"),
            "{}",
            err(&repeated)
        );
        let typo = roll_toml("gamma = [1.0, 0.0, 0.0, 0.0, 0.0]\nrho = [0.3]\nbeta_1 = 0.1");
        assert!(err(&typo).contains("beta_1"), "{}", err(&typo));
        let m = toml::from_str::<DampedMathieu>("b = 0.1\nc = 1.0\nd = 0.2\nomega = -2.0");
        assert!(m.unwrap_err().to_string().contains("omega"));
        let sp = "mass_kg = 1.0\npendulum_mass_kg = 0.1\nlength_m = 0.0\nstiffness_n_m = 10.0\n\
                  heave_damping = 0.0\nroll_damping = 0.0\namplitude_m = 0.01\nomega = 3.0";
        let e = toml::from_str::<SpringPendulum>(sp)
            .unwrap_err()
            .to_string();
        assert!(e.contains("length_m"), "{e}");
    }

    proptest! {
        /// Every valid model survives TOML and back unchanged, bit for bit.
        #[test]
        fn valid_models_round_trip_through_toml(
            b in 0.0f64..1.0, c in 0.01f64..4.0, d in -2.0f64..2.0, omega in 0.1f64..5.0,
            h in -0.9f64..0.9,
            gamma3 in -1.0f64..1.0,
            rho in proptest::collection::vec(-1.0f64..1.0, 1..5),
            masses in proptest::array::uniform2(0.1f64..10.0),
            lengths in proptest::array::uniform2(0.1f64..2.0),
        ) {
            let mathieu = DampedMathieu::new(b, c, d, omega).unwrap();
            let back: DampedMathieu = toml::from_str(&toml::to_string(&mathieu).unwrap()).unwrap();
            prop_assert_eq!(back, mathieu);
            let pendulum = ParametricPendulum::new(b, omega, h, 2.0 * omega).unwrap();
            let back: ParametricPendulum =
                toml::from_str(&toml::to_string(&pendulum).unwrap()).unwrap();
            prop_assert_eq!(back, pendulum);
            let spring = SpringPendulumParams {
                mass_m_kg: masses[0], pendulum_mass_kg: masses[1], length_m: lengths[0],
                stiffness_n_m: c * 10.0, heave_damping: b, roll_damping: b, amplitude_m: 0.01,
                omega,
            }.check().unwrap();
            let back: SpringPendulum = toml::from_str(&toml::to_string(&spring).unwrap()).unwrap();
            prop_assert_eq!(back, spring);
            let double = SpringDoublePendulumParams {
                mass_kg: masses[0], stiffness_n_m: c * 10.0, heave_damping: b,
                pendulum_mass_kg: masses, length_m: lengths, pendulum_damping: [b, b],
            }.check().unwrap();
            let back: SpringDoublePendulum =
                toml::from_str(&toml::to_string(&double).unwrap()).unwrap();
            prop_assert_eq!(back, double);
            let roll = RollModel::new(
                b, 4.25, omega, 1.965,
                Restoring::OddPolynomial([1.0, gamma3, 0.0, 0.0, 0.0]),
                GmVariation::Polynomial(rho),
            ).unwrap();
            let back: RollModel = toml::from_str(&toml::to_string(&roll).unwrap()).unwrap();
            prop_assert_eq!(back, roll);
        }
    }
}
