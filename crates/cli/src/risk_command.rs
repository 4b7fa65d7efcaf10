//! `pararoll risk …`: Poisson risk, waiting times, extremes, PDF fits.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use clap::{Args, Subcommand, ValueEnum};
use pararoll_risk::{
    ExtremeFit, ExtremeModel, FittedPdf, PdfFamily, RateEstimate, WaitingTime, mean_residual_life,
    paper_corrected_rate, probability_of_exceedance,
};
use serde_json::json;

use crate::numeric_csv;

/// `pararoll risk <verb>`.
#[derive(Debug, Args)]
pub struct RiskCommand {
    #[command(subcommand)]
    verb: RiskVerb,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Method {
    Gev,
    Gumbel,
    Gpd,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Family {
    #[value(name = "1")]
    One,
    #[value(name = "2")]
    Two,
}

#[derive(Debug, Subcommand)]
enum RiskVerb {
    /// pr(loss) = 1 − exp(−λT) (p1 eq 1.31): JSON.
    Poisson {
        /// Event rate λ, 1/h.
        #[arg(long)]
        rate: f64,
        /// Exposure T, h.
        #[arg(long)]
        exposure_h: f64,
    },
    /// Rate from waiting times with censoring (CSV `duration_h,event`): JSON.
    WaitingTimes {
        /// CSV with header and rows `duration_h,event` (event 1 or 0 for censored).
        file: PathBuf,
        /// Maximum simulated duration, h (for p1's correction).
        #[arg(long)]
        max_duration_h: f64,
        /// Confidence of the interval.
        #[arg(long, default_value_t = 0.95)]
        confidence: f64,
        /// Exposure for the risk, h [default: the maximum duration].
        #[arg(long)]
        exposure_h: Option<f64>,
    },
    /// Extreme-value fit of a one-column CSV of maxima (or of all values for GPD): JSON.
    Extremes {
        /// CSV with a header and one value per row.
        file: PathBuf,
        /// Model.
        #[arg(long, value_enum)]
        method: Method,
        /// GPD threshold.
        #[arg(long)]
        threshold: Option<f64>,
        /// Return period, blocks (GEV, Gumbel) or observations (GPD).
        #[arg(long, default_value_t = 100.0)]
        return_period: f64,
    },
    /// Fit p2's PDF family 1 or 2 to moments (JSON `{"moments": [E[X], …, E[X^6]]}`, rad): JSON.
    PdfFit {
        /// Moments JSON.
        #[arg(long, value_name = "FILE")]
        moments: PathBuf,
        /// Family: 1 (p2 eq 25) or 2 (eq 26, symmetric).
        #[arg(long, value_enum)]
        family: Family,
        /// Levels for P(|X| > level), degrees.
        #[arg(long, value_delimiter = ',', default_value = "10,20,30")]
        levels_deg: Vec<f64>,
    },
}

impl RiskCommand {
    /// Runs the verb, writing JSON to `out`.
    pub fn run(self, out: &mut dyn Write) -> anyhow::Result<()> {
        let value = match self.verb {
            RiskVerb::Poisson { rate, exposure_h } => json!({
                "rate_per_h": rate, "exposure_h": exposure_h,
                "probability": probability_of_exceedance(rate, exposure_h)?,
                "mean_waiting_time_h": 1.0 / rate,
            }),
            RiskVerb::WaitingTimes {
                file,
                max_duration_h,
                confidence,
                exposure_h,
            } => waiting_times(&file, max_duration_h, confidence, exposure_h)?,
            RiskVerb::Extremes {
                file,
                method,
                threshold,
                return_period,
            } => extremes(&file, method, threshold, return_period)?,
            RiskVerb::PdfFit {
                moments,
                family,
                levels_deg,
            } => pdf_fit(&moments, family, &levels_deg)?,
        };
        serde_json::to_writer_pretty(&mut *out, &value)?;
        writeln!(out)?;
        Ok(())
    }
}

/// `pararoll risk waiting-times`: the censored-MLE rate of the waiting times in `file`, its
/// interval and the risk over the exposure (p1 eq 1.31).
fn waiting_times(
    file: &Path,
    max_duration_h: f64,
    confidence: f64,
    exposure_h: Option<f64>,
) -> anyhow::Result<serde_json::Value> {
    let table = numeric_csv::read(file, 2, "duration_h,event")?;
    table
        .expect_names(&[Some("duration_h"), Some("event")])
        .with_context(|| file.display().to_string())?;
    let obs: Vec<WaitingTime> = table
            .rows
            .iter()
            .enumerate()
            .map(|(i, r)| match r[1] {
                0.0 => Ok(WaitingTime { duration_h: r[0], event: false }),
                1.0 => Ok(WaitingTime { duration_h: r[0], event: true }),
                code => bail!(
                    "{}: data row {}: event = {code}: allowed 1 (the event ended the run) or 0 (censored)",
                    file.display(),
                    i + 1
                ),
            })
            .collect::<anyhow::Result<_>>()?;
    let est = RateEstimate::censored_mle(&obs, confidence)?;
    let t = exposure_h.unwrap_or(max_duration_h);
    Ok(json!({
        "rate_per_h": est.rate_per_h, "lower_per_h": est.lower_per_h, "upper_per_h": est.upper_per_h,
        "confidence": confidence, "events": est.events, "exposure_h": est.exposure_h,
        "risk": probability_of_exceedance(est.rate_per_h, t)?,
        "risk_lower": probability_of_exceedance(est.lower_per_h, t)?,
        "risk_upper": probability_of_exceedance(est.upper_per_h, t)?,
        "risk_exposure_h": t,
        "paper_corrected_rate_per_h": paper_corrected_rate(&obs, max_duration_h)?,
        "rows_read": obs.len(),
    }))
}

/// `pararoll risk extremes`: the extreme-value fit of the values in `file` and a return level.
fn extremes(
    file: &Path,
    method: Method,
    threshold: Option<f64>,
    return_period: f64,
) -> anyhow::Result<serde_json::Value> {
    let data: Vec<f64> = numeric_csv::read(file, 1, "roll_max_deg")?
        .rows
        .into_iter()
        .map(|r| r[0])
        .collect();
    let model = match method {
        Method::Gev => ExtremeModel::Gev,
        Method::Gumbel => ExtremeModel::Gumbel,
        Method::Gpd => ExtremeModel::Gpd,
    };
    let fit = ExtremeFit::fit(model, &data, threshold)?;
    let (z, lo, hi) = fit.return_level(return_period)?;
    let mrl = threshold.map(|u| mean_residual_life(&data, &[u]));
    Ok(json!({
        "method": format!("{method:?}").to_lowercase(),
        "location": fit.location, "scale": fit.scale, "shape": fit.shape,
        "standard_errors": fit.standard_errors, "log_likelihood": fit.log_likelihood, "n": fit.n,
        "return_period": return_period, "return_level": z, "return_level_95": [lo, hi],
        "mean_residual_life_at_threshold": mrl,
        "rows_read": data.len(),
    }))
}

/// `pararoll risk pdf-fit`: p2's PDF family fitted to the moments in `moments` (eqs 25–28) and
/// its exceedance probabilities at `levels_deg`.
fn pdf_fit(
    moments: &Path,
    family: Family,
    levels_deg: &[f64],
) -> anyhow::Result<serde_json::Value> {
    let text = std::fs::read_to_string(moments)
        .with_context(|| format!("reading {}", moments.display()))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("{}: not JSON", moments.display()))?;
    let m: Vec<f64> = v["moments"]
        .as_array()
        .with_context(|| {
            format!(
                "{}: expected {{\"moments\": [E[X], E[X^2], …]}}",
                moments.display()
            )
        })?
        .iter()
        .map(|x| x.as_f64().context("moments must be numbers"))
        .collect::<anyhow::Result<_>>()?;
    let fam = if family == Family::One {
        PdfFamily::Type1
    } else {
        PdfFamily::Type2
    };
    let fit = FittedPdf::fit(fam, &m, &vec![1.0; m.len()])?;
    let exceed: Vec<serde_json::Value> = levels_deg
        .iter()
        .map(|&d| Ok(json!({"level_deg": d, "probability": fit.exceedance(d.to_radians())?})))
        .collect::<anyhow::Result<_>>()?;
    let number = if fam == PdfFamily::Type1 { 1 } else { 2 };
    Ok(json!({
        "family": number, "d": fit.d, "c": fit.c, "objective": fit.objective, "exceedance": exceed,
    }))
}
