//! A spring-pendulum vessel built from a hull: p1's heave–roll model (p1 eqs 1.5–1.8) with
//! its parameters from a loaded hull mesh, for when a vessel's effective parameters are not
//! public (p1's MARIN vessels X, Y, Z, the stand-in of p1 Figs 1.5 and 1.8–1.10).

use pararoll_hull::{HullMesh, LoadedHull};
use pararoll_numeric::{GRAVITY_M_S2, interpolate_uniform};
use pararoll_ship::{SpringPendulum, SpringPendulumParams, equivalent_pendulum_length_m};

use crate::AssessError;

/// p1's spring-pendulum (eq 1.5) with its parameters from a hull, and the hull's heave force
/// per unit wave amplitude for its floor (eqs 1.5 and 1.8):
/// - pendulum length l = g T²/4π² from the roll period T (p1 §1.3.1);
/// - oscillator mass M = ρ∇, the hull's displacement;
/// - pendulum mass m = I/l² from the roll inertia I = M (k B)², k =
///   [`GYRATION_OVER_BEAM`](Self::GYRATION_OVER_BEAM);
/// - heave stiffness k = ρ g A_wp from the hull's waterplane (added mass neglected), heave
///   damping b = 2 ζ ω_z (M + m) with ζ = [`HEAVE_DAMPING_RATIO`](Self::HEAVE_DAMPING_RATIO)
///   and ω_z = √(k/(M + m));
/// - roll damping c = β1 I;
/// - heave force per unit wave amplitude S(ω): the hull's Froude–Krylov force (the incident
///   pressure over the wetted surface, [`HullMesh::heave_froude_krylov_n_per_m`]), tabulated
///   on [`TRANSFER_POINTS`](Self::TRANSFER_POINTS) frequencies
///   [`TRANSFER_DOMEGA_RAD_S`](Self::TRANSFER_DOMEGA_RAD_S) apart from ω = 0 (deep water,
///   k = ω²/g) and interpolated linearly in ω, 0 beyond the table.
///
/// The model's floor amplitude and frequency are placeholders (0 m, 1 rad/s): the floor is
/// forced by a sea through [`SpringPendulumVessel::heave_transfer_n_per_m`] over
/// [`SpringPendulumVessel::heave_mass_kg`] ([`pararoll_ship::ForcedSpringPendulum`]).
/// Checked against the physics it stands in for: unlike a box's, the hull's heave force does
/// not vanish at λ = Lpp ([`SpringPendulumVessel::transfer_at_lpp_n_per_m`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SpringPendulumVessel {
    model: SpringPendulum,
    roll_period_s: f64,
    beta1_per_s: f64,
    roll_inertia_kg_m2: f64,
    waterplane_area_m2: f64,
    transfer_n_per_m: Vec<f64>,
    transfer_at_lpp_n_per_m: f64,
}

impl SpringPendulumVessel {
    /// Roll radius of gyration over the beam (a common estimate for merchant ships).
    pub const GYRATION_OVER_BEAM: f64 = 0.4;
    /// Heave damping ratio ζ assumed (no radiation damping is computed).
    pub const HEAVE_DAMPING_RATIO: f64 = 0.2;
    /// Step of the heave-force table in wave frequency, rad/s.
    pub const TRANSFER_DOMEGA_RAD_S: f64 = 0.005;
    /// Points of the heave-force table: ω = 0 … 4 rad/s.
    pub const TRANSFER_POINTS: usize = 801;

    /// The vessel of `hull` (a mesh, loaded to its draught and GM, water of the hull's
    /// density) with roll period `roll_period_s` (s) and linear roll damping `beta1_per_s`
    /// (β1 of p2 eq 18, 1/s).
    ///
    /// # Errors
    /// [`AssessError::OutOfRange`] naming `roll_period_s` (finite, > 0) or `beta1_per_s`
    /// (finite, ≥ 0); [`AssessError::Hull`] from the Froude–Krylov force and
    /// [`AssessError::Ship`] for a model the spring-pendulum refuses.
    pub fn from_hull(
        hull: &LoadedHull<HullMesh>,
        roll_period_s: f64,
        beta1_per_s: f64,
    ) -> Result<Self, AssessError> {
        let allowed = "(0, inf) s, finite";
        pararoll_numeric::above("roll_period_s", roll_period_s, 0.0, allowed)?;
        pararoll_numeric::at_least("beta1_per_s", beta1_per_s, 0.0, "[0, inf) 1/s, finite")?;
        let p = hull.particulars();
        let rho = hull.rho_kg_m3();
        let mass = p.displacement_kg;
        let length = equivalent_pendulum_length_m(roll_period_s);
        let inertia = mass * (Self::GYRATION_OVER_BEAM * p.beam_m).powi(2);
        let pendulum_mass = inertia / (length * length);
        let stiffness = rho * GRAVITY_M_S2 * p.waterplane_area_m2;
        let total = mass + pendulum_mass;
        let heave_omega = (stiffness / total).sqrt();
        let wavenumbers: Vec<f64> = (0..Self::TRANSFER_POINTS)
            .map(|i| (i as f64 * Self::TRANSFER_DOMEGA_RAD_S).powi(2) / GRAVITY_M_S2)
            .collect();
        let transfer_n_per_m =
            hull.hull()
                .heave_froude_krylov_n_per_m(p.draught_m, &wavenumbers, rho)?;
        let model = SpringPendulumParams {
            mass_m_kg: mass,
            pendulum_mass_kg: pendulum_mass,
            length_m: length,
            stiffness_n_m: stiffness,
            heave_damping: 2.0 * Self::HEAVE_DAMPING_RATIO * heave_omega * total,
            roll_damping: beta1_per_s * inertia,
            amplitude_m: 0.0,
            omega: 1.0,
        }
        .check()?;
        let omega_lpp =
            (GRAVITY_M_S2 * std::f64::consts::TAU / hull.perpendiculars().lpp_m()).sqrt();
        let transfer_at_lpp_n_per_m = interpolate_table(&transfer_n_per_m, omega_lpp);
        Ok(Self {
            model,
            roll_period_s,
            beta1_per_s,
            roll_inertia_kg_m2: inertia,
            waterplane_area_m2: p.waterplane_area_m2,
            transfer_n_per_m,
            transfer_at_lpp_n_per_m,
        })
    }

    /// The spring-pendulum (p1 eq 1.5).
    pub fn model(&self) -> &SpringPendulum {
        &self.model
    }

    /// The heaving mass M + m, kg: the floor acceleration is the heave force over it.
    pub fn heave_mass_kg(&self) -> f64 {
        self.model.mass_m_kg + self.model.pendulum_mass_kg
    }

    /// Heave force per unit wave amplitude S(ω) at wave frequency `omega_rad_s`, N/m: the
    /// hull's Froude–Krylov force, linear in ω between the table's points, 0 beyond the table
    /// (ω ≥ 4 rad/s) and for a negative or NaN ω.
    pub fn heave_transfer_n_per_m(&self, omega_rad_s: f64) -> f64 {
        interpolate_table(&self.transfer_n_per_m, omega_rad_s)
    }

    /// S at the wave as long as the hull (λ = Lpp, ω = √(2πg/Lpp)), N/m.
    pub fn transfer_at_lpp_n_per_m(&self) -> f64 {
        self.transfer_at_lpp_n_per_m
    }

    /// The roll period it was built from, s.
    pub fn roll_period_s(&self) -> f64 {
        self.roll_period_s
    }

    /// The linear roll damping β1 it was built from, 1/s.
    pub fn beta1_per_s(&self) -> f64 {
        self.beta1_per_s
    }

    /// The roll inertia I = M (k B)², kg m².
    pub fn roll_inertia_kg_m2(&self) -> f64 {
        self.roll_inertia_kg_m2
    }

    /// The hull's waterplane area A_wp, m².
    pub fn waterplane_area_m2(&self) -> f64 {
        self.waterplane_area_m2
    }

    /// The heave natural frequency √(k/(M + m)), rad/s (added mass neglected).
    pub fn heave_omega_rad_s(&self) -> f64 {
        self.model.oscillator_frequency()
    }
}

/// The heave-force table at ω (rad/s).
fn interpolate_table(table: &[f64], omega_rad_s: f64) -> f64 {
    interpolate_uniform(
        table,
        0.0,
        SpringPendulumVessel::TRANSFER_DOMEGA_RAD_S,
        omega_rad_s,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn bad_inputs_are_refused_naming_the_parameter() {
        let hull = box_hull();
        let name = |r: Result<SpringPendulumVessel, AssessError>| match r {
            Err(AssessError::OutOfRange { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(
            name(SpringPendulumVessel::from_hull(&hull, 0.0, 0.01)),
            "roll_period_s"
        );
        assert_eq!(
            name(SpringPendulumVessel::from_hull(&hull, f64::NAN, 0.01)),
            "roll_period_s"
        );
        assert_eq!(
            name(SpringPendulumVessel::from_hull(&hull, 20.0, -1.0)),
            "beta1_per_s"
        );
    }

    #[test]
    fn a_box_vessel_has_the_closed_form_parameters() {
        let hull = box_hull();
        let v = SpringPendulumVessel::from_hull(&hull, 20.0, 0.01).unwrap();
        let p = hull.particulars();
        let l = GRAVITY_M_S2 * 400.0 / (4.0 * std::f64::consts::PI.powi(2));
        assert!((v.model().length_m - l).abs() < 1e-12 * l);
        let inertia = p.displacement_kg * (0.4 * p.beam_m).powi(2);
        assert!((v.roll_inertia_kg_m2() - inertia).abs() < 1e-9 * inertia);
        assert!((v.model().pendulum_mass_kg - inertia / (l * l)).abs() < 1e-9 * inertia / (l * l));
        let k = hull.rho_kg_m3() * GRAVITY_M_S2 * p.waterplane_area_m2;
        assert!((v.model().stiffness_n_m - k).abs() < 1e-9 * k);
        assert!((v.heave_omega_rad_s() - (k / v.heave_mass_kg()).sqrt()).abs() < 1e-12);
        // Long waves: the whole waterplane's ρ g A_wp; beyond the table: 0.
        let s0 = v.heave_transfer_n_per_m(0.0);
        assert!((s0 - k).abs() < 1e-6 * k, "{s0} vs {k}");
        assert_eq!(v.heave_transfer_n_per_m(4.5), 0.0);
        // A box's force nearly vanishes at λ = L (sinc(π) = 0, but e^{−kT} and the table's
        // linear interpolation leave a little).
        assert!(v.transfer_at_lpp_n_per_m() < 0.05 * k);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(12))]
        /// Whatever the roll period and damping, the pendulum rolls at the ship's period, the
        /// heave damping ratio is the assumed one and the roll damping per inertia is β1.
        #[test]
        fn the_pendulum_keeps_the_ships_period_and_the_assumed_damping(
            roll_period_s in 5.0f64..40.0,
            beta1_per_s in 0.0f64..0.1,
        ) {
            let hull = box_hull();
            let v = SpringPendulumVessel::from_hull(&hull, roll_period_s, beta1_per_s).unwrap();
            let m = v.model();
            let omega0 = std::f64::consts::TAU / roll_period_s;
            prop_assert!((m.pendulum_frequency() - omega0).abs() < 1e-12 * omega0);
            let zeta = m.heave_damping / (2.0 * v.heave_omega_rad_s() * v.heave_mass_kg());
            prop_assert!((zeta - SpringPendulumVessel::HEAVE_DAMPING_RATIO).abs() < 1e-12);
            let beta1 = m.roll_damping / v.roll_inertia_kg_m2();
            prop_assert!((beta1 - beta1_per_s).abs() <= 1e-12 * beta1_per_s.max(1e-300));
            // The inertia is the pendulum's: m l² = I.
            let pendulum_inertia = m.pendulum_mass_kg * m.length_m * m.length_m;
            prop_assert!((pendulum_inertia / v.roll_inertia_kg_m2() - 1.0).abs() < 1e-12);
        }
    }

    type Tri = [[f64; 3]; 3];

    /// A quad a–b–c–d (counter-clockwise seen from outside) split into n × m × 2 triangles.
    fn quad(out: &mut Vec<Tri>, a: [f64; 3], b: [f64; 3], d: [f64; 3], n: usize, m: usize) {
        let at = |i: usize, j: usize| -> [f64; 3] {
            let (u, v) = (i as f64 / n as f64, j as f64 / m as f64);
            std::array::from_fn(|k| a[k] + u * (b[k] - a[k]) + v * (d[k] - a[k]))
        };
        for i in 0..n {
            for j in 0..m {
                let (p, q, r, s) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                out.push([p, q, r]);
                out.push([p, r, s]);
            }
        }
    }

    /// A 100 m × 20 m × 10 m box mesh (200 cells along x), outward, floating at 5 m
    /// draught with GM 2 m.
    fn box_hull() -> LoadedHull<HullMesh> {
        let (l, b, d, n, k) = (100.0, 20.0, 10.0, 200, 6);
        let (y0, y1) = (-0.5 * b, 0.5 * b);
        let mut t = Vec::new();
        quad(&mut t, [0.0, y0, 0.0], [0.0, y1, 0.0], [l, y0, 0.0], k, n);
        quad(&mut t, [0.0, y0, d], [l, y0, d], [0.0, y1, d], n, k);
        quad(&mut t, [0.0, y0, 0.0], [l, y0, 0.0], [0.0, y0, d], n, k);
        quad(&mut t, [0.0, y1, 0.0], [0.0, y1, d], [l, y1, 0.0], k, n);
        quad(&mut t, [0.0, y0, 0.0], [0.0, y0, d], [0.0, y1, 0.0], k, k);
        quad(&mut t, [l, y0, 0.0], [l, y1, 0.0], [l, y0, d], k, k);
        let mesh = HullMesh::from_triangles(&t, &pararoll_hull::MeshOptions::default()).unwrap();
        LoadedHull::with_gm(
            mesh,
            pararoll_hull::Perpendiculars::new(0.0, l).unwrap(),
            5.0,
            2.0,
            pararoll_numeric::SEA_WATER_DENSITY_KG_M3,
        )
        .unwrap()
    }
}
