//! p2's printed inputs, read once from `xtask/reference/p2.json`: what the p2 items (and p1's
//! stand-ins built on the same hull) are made from, so no figure repeats a number of the paper.

use pararoll_hull::C11Particulars;
use pararoll_spectra::Ittc;

use crate::reference::Reference;

/// The roll damping of p2 eq 18 at one Froude number (p2 §4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Damping {
    /// Linear damping β1, 1/s.
    pub beta1_per_s: f64,
    /// Cubic damping β3, s/rad².
    pub beta3_s_per_rad2: f64,
}

/// p2's sea state, ship and damping.
#[derive(Debug, Clone)]
pub struct P2Study {
    /// H1/3 of the ITTC sea, m.
    pub h13_m: f64,
    /// T01 of the ITTC sea, s.
    pub t01_s: f64,
    /// The wave length of Grim's effective wave (the ship's Lpp), m.
    pub effective_wave_length_m: f64,
    /// The C11's published particulars (p2 Table 3).
    pub c11: C11Particulars,
    /// The C11's natural roll period (p2 Table 3), s.
    pub roll_period_s: f64,
    /// Damping at Fn = 0.
    pub damping_fn0: Damping,
    /// Damping at Fn = 0.04.
    pub damping_fn004: Damping,
}

impl P2Study {
    /// Reads the study from the reference numbers.
    ///
    /// # Errors
    /// When a number is missing from `xtask/reference/p2.json`.
    pub fn from_reference(r: &Reference) -> anyhow::Result<Self> {
        let c11 = |k: &str| r.p2(&format!("/ship_C11_table3/{k}"));
        let damping = |fn_key: &str| -> anyhow::Result<Damping> {
            Ok(Damping {
                beta1_per_s: r.p2(&format!("/damping/{fn_key}/beta1"))?,
                beta3_s_per_rad2: r.p2(&format!("/damping/{fn_key}/beta3"))?,
            })
        };
        Ok(Self {
            h13_m: r.p2("/sea_state/H13_m")?,
            t01_s: r.p2("/sea_state/T01_s")?,
            effective_wave_length_m: r.p2("/sea_state/effective_wave_length_m")?,
            c11: C11Particulars {
                lpp_m: c11("Lpp_m")?,
                beam_m: c11("B_m")?,
                depth_m: c11("D_m")?,
                draught_m: c11("d_m")?,
                cb: c11("Cb")?,
                gm_m: c11("GM_m")?,
            },
            roll_period_s: c11("T_roll_s")?,
            damping_fn0: damping("Fn_0.00")?,
            damping_fn004: damping("Fn_0.04")?,
        })
    }

    /// The ITTC sea of p2 eq 1.
    ///
    /// # Errors
    /// When the spectrum rejects the reference's H1/3 or T01.
    pub fn sea(&self) -> anyhow::Result<Ittc> {
        Ok(Ittc::new(self.h13_m, self.t01_s)?)
    }

    /// The natural roll frequency ω0 = 2π/T_roll, rad/s.
    pub fn omega0_rad_s(&self) -> f64 {
        std::f64::consts::TAU / self.roll_period_s
    }
}
