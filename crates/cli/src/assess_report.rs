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
        ship_spec.roll_period_s(),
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
    md.push_str("\n## Sea states\n\nRoll PDF of each sea state: the Monte Carlo histogram, the Gaussian of the same variance and the type-2 PDF fitted to the Monte Carlo moments (p2 eq 26). Rates count exceedance clusters (entries into |φ| > c declustered by runs of two roll periods: a burst of parametric roll is one event), with 95 % intervals that allow for over-dispersion between paths; raw entries are given beside them. Filter fits, closure moments and every interval are in result.json. Roll is φ; its r.m.s. is √E[φ²] in degrees.\n\n");
    for (k, st) in result.sea_states.iter().enumerate() {
        let i = st.sea_state;
        let closure = match st.closure.e_x1_sq_rad2 {
            Some(v) => format!("{} ({})", mean_square(v), st.closure.state),
            None => format!("none ({})", st.closure.state),
        };
        let averaging = match st.averaging.e_x1_sq_rad2 {
            Some(v) => format!("{} ({})", mean_square(v), st.averaging.state),
            None => format!("none ({})", st.averaging.state),
        };
        let averaging_flag = match st.averaging.within_interval {
            Some(false) => " (outside the Monte Carlo's interval)",
            _ => "",
        };
        md.push_str(&format!(
            "### Sea state {i}: {}\n\n{} Closure E[φ²] = {closure}. Stochastic averaging E[φ²] = {averaging}{averaging_flag}.\n\n",
            heading(st, ship_spec, ship.lpp_m),
            monte_carlo_line(&st.monte_carlo),
        ));
        md.push_str(&threshold_table(st));
        if let Some(f) = figures.get(k) {
            md.push_str(&format!("![roll PDF, sea state {i}]({f})\n\n"));
        }
    }
    md
}

/// The Monte Carlo in words: its protocol, E[φ²] with its interval, the kurtosis, and the
/// stationary protocol's verdict; and a flag when the closure lies outside the interval.
fn monte_carlo_line(mc: &pararoll_assess::MonteCarloSummary) -> String {
    use pararoll_assess::{Protocol, Stationarity};
    let interval = mc.e_x1_sq_95.map_or(String::new(), |[lo, hi]| {
        format!(" (95 % from the paths: {lo:.3e} to {hi:.3e})")
    });
    let protocol = match mc.protocol {
        Protocol::P2 => format!(
            "p2's protocol ({} paths of {} s from 5°, no burn-in: the start is in the statistics)",
            mc.realisations, mc.duration_s
        ),
        Protocol::Stationary => format!(
            "stationary protocol ({} paths of {} s after a {:.0} s burn-in)",
            mc.realisations, mc.duration_s, mc.burn_in_s
        ),
    };
    let verdict = match &mc.stationarity {
        None => String::new(),
        Some(Stationarity::Stationary) => " Stationary.".into(),
        Some(Stationarity::Upright) => {
            " **Upright**: the roll decayed from its small start; the stationary roll is zero and the E[φ²] above is what was left of the start.".into()
        }
        Some(Stationarity::NotStationary { reason }) => {
            format!(" **Not stationary**: {reason}. Treat the numbers as indicative only.")
        }
    };
    let flag = match mc.closure_within_interval {
        Some(false) => {
            " **The closure lies outside the Monte Carlo's interval**: do not use it for this sea state."
        }
        _ => "",
    };
    format!(
        "Monte Carlo, {protocol}: E[φ²] = {}{interval}, kurtosis {}.{verdict}{flag}",
        mean_square(mc.e_x1_sq_rad2),
        mc.kurtosis
            .map_or_else(|| "undefined (no roll)".to_owned(), |k| format!("{k:.2}"))
    )
}

/// Per threshold: raw entries, the declustered clusters, the extremal index, the cluster rate
/// with its over-dispersed interval, and the tail rate of the GPD fit where there is one.
fn threshold_table(st: &SeaStateResult) -> String {
    let mut t = String::from(
        "| threshold | entries | clusters | extremal index | cluster rate (1/h) | 95 % | GPD tail rate (1/h) |\n|---|---|---|---|---|---|---|\n",
    );
    for r in &st.thresholds {
        t.push_str(&format!(
            "| {}° | {} | {} | {} | {:.3e} | {:.2e}–{:.2e} | {} |\n",
            r.threshold_deg,
            r.mc_entries,
            r.clusters,
            r.extremal_index.map_or("–".into(), |x| format!("{x:.2}")),
            r.rate_per_h,
            r.rate_95[0],
            r.rate_95[1],
            match (r.tail_rate_per_h, r.tail_rate_95) {
                (Some(v), Some([lo, hi])) => format!("{v:.2e} ({lo:.1e}–{hi:.1e})"),
                _ => "–".into(),
            }
        ));
    }
    t.push('\n');
    t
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
    let froude = pararoll_spectra::froude_number(ship.speed_m_s(), lpp_m);
    let froude = if froude.is_finite() {
        format!(" (Fn {froude:.3})")
    } else {
        String::new()
    };
    let seas = match ship.heading_deg() {
        h if (h - 180.0).abs() < 1e-9 => " (head seas)",
        h if h.abs() < 1e-9 || (h - 360.0).abs() < 1e-9 => " (following seas)",
        _ => "",
    };
    format!(
        "speed {} m/s{froude}, heading {}°{seas}",
        ship.speed_m_s(),
        ship.heading_deg()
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
