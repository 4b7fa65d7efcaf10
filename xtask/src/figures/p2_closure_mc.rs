//! Beyond p2: every closure order against the Monte Carlo of the same model — E[X1²], E[X1⁴]
//! and kurtosis, with p2's claims checked on our numbers.

use std::collections::{BTreeMap, HashMap};

use pararoll_filter::LinearFilter;

use crate::context::Context;
use crate::figures::closure_cases::{case, closure_results, shared_coefficients};
use crate::report::Report;
use crate::shared_results::{Case, ClosureResults, RollMoments};

/// Closure of every order against the Monte Carlo of the same model: E[X1²], E[X1⁴], kurtosis.
pub fn against_monte_carlo(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let res = closure_results(ctx)?;
    let mc = monte_carlo_moments(ctx)?;
    let id = "p2-closure-mc";
    report.section(id, "Closure against Monte Carlo — E[X1²], E[X1⁴] and kurtosis by closure order").text(
        "Each order's steady roll moments beside the Monte Carlo of the same model (8-state SDE, Euler–Maruyama at 0.001 s, 1 h per realisation from 5° roll with the filter stationary; 95 % intervals from the spread between realisations, the kurtosis's by the jackknife). `fn0` and `fn004` are the C11-class hull at Fn = 0 and 0.04 with our fitted filters; `shared` is examples/moments_roll_c11_class.toml (the DTC's lines at the C11's dimensions, 4 ρ terms, p2's Table 1 filter). K = 2 is given from p2's start (its time average) and from the consistent start; K = 3 and 4 from the consistent start. E[X1⁴] at K = 2 and 3 follows from cumulants up to K with the rest zero: Gaussian in roll, so their kurtosis is 3.",
    );
    let mut claims = Vec::new();
    for system in ["fn0", "fn004", "shared"] {
        let Some(m) = mc.get(system) else {
            report.text_on_last(&format!(
                "`{system}`: no Monte Carlo in this run (run p2-table4 too)."
            ))?;
            continue;
        };
        let base = format!("p2.closure_mc.{system}");
        quote_monte_carlo(report, &base, system, m)?;
        let rel = quote_closure_orders(report, res, &base, system, m)?;
        claims.extend(claims_checked(res, system, &rel)?);
    }
    if !claims.is_empty() {
        report.text_on_last(&format!(
            "p2's claims on our numbers: {}.",
            claims.join("; ")
        ))?;
    }
    Ok(())
}

/// The Monte Carlo roll moments by system: those p2-table4 cached ("fn0", "fn004") and the
/// `shared` system of examples/moments_roll_c11_class.toml, simulated here.
fn monte_carlo_moments(ctx: &Context) -> anyhow::Result<BTreeMap<String, RollMoments>> {
    let mc = ctx
        .p2_monte_carlo
        .lock()
        .map_err(|_| anyhow::anyhow!("Monte Carlo cache poisoned"))?
        .clone();
    let mut mc = mc;
    if !mc.contains_key("shared") {
        let c = shared_coefficients()?;
        let model = pararoll_ship::RollModel::new(
            c.beta1,
            c.beta3,
            c.omega0,
            c.gm_m,
            pararoll_ship::Restoring::OddPolynomial(c.gamma),
            pararoll_ship::GmVariation::Polynomial(c.rho.clone()),
        )?;
        let filter = LinearFilter::new(c.alpha.clone(), c.k)?;
        let runs = crate::figures::p2_monte_carlo::sde_runs(
            &model,
            &filter,
            ctx.realisations(100, 10),
            44,
        )?;
        mc.insert(
            "shared".to_owned(),
            crate::figures::p2_monte_carlo::roll_moments(&runs)?,
        );
    }
    Ok(mc)
}

/// The Monte Carlo E[X1²], E[X1⁴] and kurtosis of `system` with their 95 % half-widths.
fn quote_monte_carlo(
    report: &mut Report,
    base: &str,
    system: &str,
    m: &RollMoments,
) -> anyhow::Result<()> {
    report.quote(
        &format!("{base}.mc.E[X1^2]"),
        &format!("{system}: Monte Carlo E[X1²] ({} × 1 h)", m.realisations),
        "rad²",
        None,
        m.ex2.0,
    )?;
    report.quote(
        &format!("{base}.mc.E[X1^2].ci95"),
        &format!("{system}: its 95 % half-width"),
        "rad²",
        None,
        m.ex2.1,
    )?;
    report.quote(
        &format!("{base}.mc.E[X1^4]"),
        &format!("{system}: Monte Carlo E[X1⁴]"),
        "rad⁴",
        None,
        m.ex4.0,
    )?;
    report.quote(
        &format!("{base}.mc.E[X1^4].ci95"),
        &format!("{system}: its 95 % half-width"),
        "rad⁴",
        None,
        m.ex4.1,
    )?;
    report.quote(
        &format!("{base}.mc.kurtosis"),
        &format!("{system}: Monte Carlo kurtosis of roll"),
        "—",
        None,
        m.kurtosis.0,
    )?;
    report.quote(
        &format!("{base}.mc.kurtosis.ci95"),
        &format!("{system}: its 95 % half-width (jackknife)"),
        "—",
        None,
        m.kurtosis.1,
    )?;
    Ok(())
}

/// Each closure order's E[X1²], E[X1⁴] and kurtosis for `system`, with E[X1²] relative to the
/// Monte Carlo; returns those relative differences by row name.
fn quote_closure_orders(
    report: &mut Report,
    res: &ClosureResults,
    base: &str,
    system: &str,
    m: &RollMoments,
) -> anyhow::Result<HashMap<String, f64>> {
    let rows: Vec<(String, &Case)> = vec![
        ("closure2_p2_start".to_owned(), case(res, system, "p2", 2)?),
        ("closure2".to_owned(), case(res, system, "consistent", 2)?),
        ("closure3".to_owned(), case(res, system, "consistent", 3)?),
        ("closure4".to_owned(), case(res, system, "consistent", 4)?),
    ];
    let mut rel = HashMap::new();
    for (name, c) in &rows {
        if c.roll_raw[1].is_nan() {
            report.text_on_last(&format!("`{system}` {name}: {}", c.method))?;
            continue;
        }
        let (e2, e4) = (c.roll_raw[1], c.roll_raw[3]);
        let d = e2 / m.ex2.0 - 1.0;
        rel.insert(name.clone(), d);
        report.quote(
            &format!("{base}.{name}.E[X1^2]"),
            &format!("{system}: E[X1²], {name}"),
            "rad²",
            None,
            e2,
        )?;
        report.quote(
            &format!("{base}.{name}.E[X1^2].relative_to_mc"),
            &format!("{system}: E[X1²] of {name} / Monte Carlo − 1"),
            "—",
            None,
            d,
        )?;
        report.quote(
            &format!("{base}.{name}.E[X1^4]"),
            &format!("{system}: E[X1⁴], {name}"),
            "rad⁴",
            None,
            e4,
        )?;
        report.quote(
            &format!("{base}.{name}.kurtosis"),
            &format!("{system}: kurtosis, {name}"),
            "—",
            None,
            e4 / (e2 * e2),
        )?;
    }
    Ok(rel)
}

/// p2's claims checked on our numbers for `system`: whether K = 3 is closer to the Monte Carlo
/// than K = 2 from p2's start, and whether the oscillation of E[X1²] vanishes at K = 3.
fn claims_checked(
    res: &ClosureResults,
    system: &str,
    rel: &HashMap<String, f64>,
) -> anyhow::Result<Vec<String>> {
    let mut claims = Vec::new();
    if let (Some(d2), Some(d3)) = (rel.get("closure2_p2_start"), rel.get("closure3")) {
        claims.push(format!(
            "`{system}`: K = 3 is {} K = 2 (p2's start): |ΔE[X1²]| {:.0} % against {:.0} %",
            if d3.abs() < d2.abs() {
                "closer to the Monte Carlo than"
            } else {
                "not closer than"
            },
            100.0 * d3.abs(),
            100.0 * d2.abs()
        ));
    }
    let k2 = case(res, system, "p2", 2)?;
    let k3 = case(res, system, "consistent", 3)?;
    claims.push(if k2.oscillation.is_nan() {
            format!(
                "`{system}`: at K = 2 from p2's start nothing oscillates to compare ({}); K = 3 is {} (relative peak-to-peak over the last window {:.1e})",
                k2.method,
                if k3.oscillation < 1e-2 { "stationary" } else { "not stationary" },
                k3.oscillation
            )
        } else {
            format!(
                "`{system}`: the oscillation of E[X1²] {} at K = 3 (relative peak-to-peak over the last window {:.1e} at K = 3, {:.2} at K = 2 from p2's start)",
                if k3.oscillation < 1e-2 && k2.oscillation > 1e-2 { "vanishes" } else { "does not vanish" },
                k3.oscillation,
                k2.oscillation
            )
        });
    Ok(claims)
}
