//! The `report.md` of `pararoll assess --out`: the operational risk table and one paragraph
//! and figure per sea state, in words, from the library's result.

use pararoll_assess::{AssessmentResult, SeaStateResult, ShipSpec};

/// The report in markdown; `ship` is the spec's ship (roll period, speed, heading) and
/// `figures[k]` the roll-PDF figure of `result.sea_states[k]`.
pub fn report_markdown(
    result: &AssessmentResult,
    ship_spec: &ShipSpec,
    figures: &[String],
) -> String {
    let ship = &result.ship;
    let mut md = String::from("# pararoll assessment\n\n");
    md.push_str(&format!(
        "Ship: Lpp = {:.1} m, GM = {:.3} m, KG = {}, roll period {} s, restoring from {}; {}. Exposure {} h.\n\n",
        ship.lpp_m,
        ship.gm_m,
        ship.kg_m.map_or("not given".into(), |kg| format!("{kg:.2} m")),
        ship_spec.roll_period_s,
        ship.restoring_from,
        voyage(ship_spec, ship.lpp_m),
        result.exposure_h
    ));
    md.push_str("| threshold | long-run rate (1/h) | risk over the exposure |\n|---|---|---|\n");
    for c in &result.operational {
        md.push_str(&format!(
            "| {}° | {:.3e} | {:.3e} |\n",
            c.threshold_deg, c.rate_per_h, c.risk_over_exposure
        ));
    }
    if !result.failed_sea_states.is_empty() {
        let missing = result
            .operational
            .first()
            .map_or(0.0, |c| c.failed_fraction);
        md.push_str(&format!(
            "\n**{} sea state(s) failed** ({:.2} % of the scatter's probability). They count with a \
             rate of zero, so the rates and risks above are **lower bounds**; a blown-up Monte \
             Carlo is likely the worst sea state:\n\n",
            result.failed_sea_states.len(),
            100.0 * missing
        ));
        for f in &result.failed_sea_states {
            md.push_str(&format!(
                "- sea state {} ({}, Hs {} m, {}): {} failed: {}\n",
                f.sea_state,
                f.kind,
                f.hs.map_or("–".into(), |h| h.to_string()),
                match (f.t01, f.tp) {
                    (Some(t), _) => format!("T01 {t} s"),
                    (None, Some(t)) => format!("Tp {t} s"),
                    _ => "no period".into(),
                },
                f.stage,
                f.reason
            ));
        }
    }
    md.push_str("\n## Sea states\n\nRoll PDF of each sea state: the Monte Carlo histogram, the Gaussian of the same variance and the type-2 PDF fitted to the Monte Carlo moments (p2 eq 26). Filter fits, closure moments and rates with 95 % intervals are in result.json. Roll is φ; its r.m.s. is √E[φ²] in degrees.\n\n");
    for (k, st) in result.sea_states.iter().enumerate() {
        let i = st.sea_state;
        let closure = match st.closure.e_x1_sq_rad2 {
            Some(v) => format!("{} ({})", mean_square(v), st.closure.state),
            None => format!("none ({})", st.closure.state),
        };
        md.push_str(&format!(
            "### Sea state {i}: {}\n\nMonte Carlo E[φ²] = {}, kurtosis {:.2}; closure E[φ²] = {closure}.\n\n",
            heading(st, ship_spec, ship.lpp_m),
            mean_square(st.monte_carlo.e_x1_sq_rad2),
            st.monte_carlo.kurtosis,
        ));
        if let Some(f) = figures.get(k) {
            md.push_str(&format!("![roll PDF, sea state {i}]({f})\n\n"));
        }
    }
    md
}

/// E[φ²] in rad² with the r.m.s. roll in degrees beside it.
fn mean_square(e_phi2_rad2: f64) -> String {
    format!(
        "{e_phi2_rad2:.3e} rad² (r.m.s. roll {:.2}°)",
        e_phi2_rad2.max(0.0).sqrt().to_degrees()
    )
}

/// Speed (with its Froude number on `lpp_m`) and heading, in words.
fn voyage(ship: &ShipSpec, lpp_m: f64) -> String {
    let froude = ship.speed_m_s / (pararoll_numeric::GRAVITY_M_S2 * lpp_m).sqrt();
    let froude = if froude.is_finite() {
        format!(" (Fn {froude:.3})")
    } else {
        String::new()
    };
    let seas = match ship.heading_deg {
        h if (h - 180.0).abs() < 1e-9 => " (head seas)",
        h if h.abs() < 1e-9 || (h - 360.0).abs() < 1e-9 => " (following seas)",
        _ => "",
    };
    format!(
        "speed {} m/s{froude}, heading {}°{seas}",
        ship.speed_m_s, ship.heading_deg
    )
}

/// A sea state's heading line: spectrum, Hs, its period (T01 or Tp), speed and heading.
fn heading(st: &SeaStateResult, ship: &ShipSpec, lpp_m: f64) -> String {
    let mut parts = vec![st.kind.clone()];
    parts.push(match st.hs {
        Some(h) => format!("Hs {h} m"),
        None => "Hs not given".to_owned(),
    });
    if let Some(t) = st.t01 {
        parts.push(format!("T01 {t} s"));
    }
    if let Some(t) = st.tp {
        parts.push(format!("Tp {t} s"));
    }
    parts.push(voyage(ship, lpp_m));
    parts.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rms_roll_is_in_degrees_beside_the_mean_square() {
        // (5°)² in rad² reads back as 5°.
        let text = mean_square(5f64.to_radians().powi(2));
        assert!(text.ends_with("rad² (r.m.s. roll 5.00°)"), "{text}");
    }
}
