//! Quoting the sample moments of a synthesised record in the report.

use pararoll_synth::SampleMoments;

use crate::report::Report;

/// Quotes mean, variance, skewness and kurtosis of `samples`, each with its standard error,
/// under `<prefix>.<statistic>` and `<prefix>.<statistic>_se`.
pub fn quote(
    report: &mut Report,
    prefix: &str,
    what: &str,
    samples: &[f64],
) -> anyhow::Result<SampleMoments> {
    let m = SampleMoments::of(samples)?;
    let rows = [
        ("mean", "mean", "m", m.mean, m.mean_se),
        ("variance", "variance", "m²", m.variance, m.variance_se),
        ("skewness", "skewness", "—", m.skewness, m.skewness_se),
        (
            "kurtosis",
            "kurtosis (Gaussian = 3)",
            "—",
            m.kurtosis,
            m.kurtosis_se,
        ),
    ];
    for (key, name, unit, value, se) in rows {
        report.quote(
            &format!("{prefix}.{key}"),
            &format!("{name} of {what}"),
            unit,
            None,
            value,
        )?;
        report.quote(
            &format!("{prefix}.{key}_se"),
            &format!("standard error of the {name} of {what} (independent-sample formula)"),
            unit,
            None,
            se,
        )?;
    }
    Ok(m)
}
