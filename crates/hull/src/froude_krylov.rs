//! The Froude–Krylov heave force of a regular wave on a hull mesh: the incident wave's
//! pressure integrated over the wetted surface of the hull at rest (no diffraction).

use crate::HullError;
use crate::hydrostatics::FreeSurface;
use crate::mesh::HullMesh;
use crate::mesh_hydrostatics::P;
use pararoll_numeric::GRAVITY_M_S2;
use pararoll_numeric::positive;

impl HullMesh {
    /// Amplitude of the vertical Froude–Krylov force per unit wave amplitude, N/m, of regular
    /// deep-water waves of wavenumbers `wavenumbers_rad_m` (k = ω²/g) travelling along x, on
    /// the hull upright at level draught `draught_m` in water of density `rho_kg_m3`. The
    /// incident pressure ρ g a e^{k(z − T)} e^{−ikx} is integrated over the wetted surface:
    /// F/a = ρ g |∫ e^{k(z − T)} e^{−ikx} (−n_z) dS|. For a box of length L and waterplane
    /// A this is ρ g A e^{−kT} |sinc(kL/2)|, which vanishes at λ = L; a real hull's fine ends
    /// keep it from vanishing.
    ///
    /// # Errors
    /// [`HullError::OutOfRange`] for a draught or density not > 0, or a wavenumber not ≥ 0.
    pub fn heave_froude_krylov_n_per_m(
        &self,
        draught_m: f64,
        wavenumbers_rad_m: &[f64],
        rho_kg_m3: f64,
    ) -> Result<Vec<f64>, HullError> {
        let t = positive("draught_m", draught_m)?;
        let rho = positive("rho_kg_m3", rho_kg_m3)?;
        if let Some(&k) = wavenumbers_rad_m
            .iter()
            .find(|k| !(**k >= 0.0 && k.is_finite()))
        {
            return Err(HullError::OutOfRange {
                name: "wavenumber_rad_m",
                value: k,
                allowed: "[0, inf), finite",
            });
        }
        // The wetted surface once: for each sub-triangle its edge midpoints and the projected
        // area −n_z dS (upright, so y_e = y and ζ = z).
        let mut quad: Vec<(f64, f64, f64)> = Vec::new();
        self.for_each_wetted_triangle(
            &FreeSurface {
                heel_rad: 0.0,
                zeta0_m: t,
                trim_rad: 0.0,
                x_ref_m: 0.0,
                wave: None,
            },
            |a: P, b: P, c: P| {
                let an = 0.5 * ((b.x - a.x) * (c.ye - a.ye) - (b.ye - a.ye) * (c.x - a.x));
                for m in [P::mid(a, b), P::mid(b, c), P::mid(c, a)] {
                    quad.push((m.x, m.ze - t, -an / 3.0));
                }
            },
            |_| {},
        );
        Ok(wavenumbers_rad_m
            .iter()
            .map(|&k| {
                let (mut re, mut im) = (0.0, 0.0);
                for &(x, depth, w) in &quad {
                    let amp = w * (k * depth).exp();
                    let (s, c) = (k * x).sin_cos();
                    re += amp * c;
                    im -= amp * s;
                }
                rho * GRAVITY_M_S2 * re.hypot(im)
            })
            .collect())
    }
}
