//! The `report.md` of `pararoll assess --out`: the operational risk table and one paragraph
//! and figure per sea state, in words, from the library's result.

use pararoll_assess::AssessmentResult;

/// The report in markdown; `figures[i]` is the roll-PDF figure of sea state i.
pub fn report_markdown(
    result: &AssessmentResult,
    roll_period_s: f64,
    figures: &[String],
) -> String {
    let ship = &result.ship;
    let mut md = String::from("# pararoll assessment\n\n");
    md.push_str(&format!(
        "Ship: Lpp = {:.1} m, GM = {:.3} m, KG = {}, roll period {} s, restoring from {}. Exposure {} h.\n\n",
        ship.lpp_m,
        ship.gm_m,
        ship.kg_m.map_or("not given".into(), |kg| format!("{kg:.2} m")),
        roll_period_s,
        ship.restoring_from,
        result.exposure_h
    ));
    md.push_str("| threshold | long-run rate (1/h) | risk over the exposure |\n|---|---|---|\n");
    for c in &result.operational {
        md.push_str(&format!(
            "| {}° | {:.3e} | {:.3e} |\n",
            c.threshold_deg, c.rate_per_h, c.risk_over_exposure
        ));
    }
    md.push_str("\n## Sea states\n\nRoll PDF of each sea state: the Monte Carlo histogram, the Gaussian of the same variance and the type-2 PDF fitted to the Monte Carlo moments (p2 eq 26). Filter fits, closure moments and rates with 95 % intervals are in result.json.\n\n");
    for (i, st) in result.sea_states.iter().enumerate() {
        let closure = match st.closure.e_x1_sq_rad2 {
            Some(v) => format!("{v:.3e} rad² ({})", st.closure.state),
            None => format!("none ({})", st.closure.state),
        };
        md.push_str(&format!(
            "### Sea state {i}: {} Hs {} m\n\nMonte Carlo E[φ²] = {:.3e} rad², kurtosis {:.2}; closure E[φ²] = {closure}.\n\n",
            st.kind,
            st.hs.map_or("null".into(), |h| format!("{h:?}")),
            st.monte_carlo.e_x1_sq_rad2,
            st.monte_carlo.kurtosis,
        ));
        if let Some(f) = figures.get(i) {
            md.push_str(&format!("![roll PDF, sea state {i}]({f})\n\n"));
        }
    }
    md
}
