//! p2 Figure 2, superposition curve: the effective wave by equal-energy superposition
//! (p2 eq 12). The SDE curve comes with the filter crate.

use std::f64::consts::PI;

use pararoll_spectra::{Discretisation, GrimEffectiveWave, Ittc};
use pararoll_synth::{AmplitudeRule, Superposition};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::context::Context;
use crate::csv_table::CsvTable;
use crate::plot::{LineChart, Series};
use crate::record_moments;
use crate::report::Report;

const COMPONENTS: usize = 1000;
const DURATION_S: f64 = 3600.0;
const DT_S: f64 = 0.1;
const SEED: u64 = 2_002;
const SHOWN_S: f64 = 400.0;

/// One hour of the effective wave by superposition.
pub fn effective_wave_record(ctx: &Context, report: &mut Report) -> anyhow::Result<()> {
    let id = "p2-fig2";
    let r = &ctx.reference;
    let sea = Ittc::new(r.p2("/sea_state/H13_m")?, r.p2("/sea_state/T01_s")?)?;
    let effective = GrimEffectiveWave::new(sea, r.p2("/sea_state/effective_wave_length_m")?, PI)?;
    let bins = Discretisation::equal_energy(&effective, COMPONENTS)?;
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(SEED);
    let wave = Superposition::new(&bins, AmplitudeRule::Fixed, &mut rng);
    let n = (DURATION_S / DT_S) as usize;
    let eta = wave.sample_uniform(0.0, DT_S, n)?;
    let t: Vec<f64> = (0..n).map(|j| j as f64 * DT_S).collect();
    let shown = (SHOWN_S / DT_S) as usize;
    CsvTable::new()
        .column("t_s", t[..shown].to_vec())
        .column("eta_eff_superposition_m", eta[..shown].to_vec())
        .write(&ctx.data_path(id))?;
    LineChart {
        title: "p2 Fig 2: effective wave by superposition (equal energy, 1000 components)"
            .to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "effective wave amidships [m]".to_owned(),
        series: vec![Series::line(
            "superposition",
            t.iter()
                .copied()
                .zip(eta.iter().copied())
                .take(shown)
                .collect(),
        )],
    }
    .render(&ctx.figure_stem(id))?;
    report
        .section(
            id,
            "p2 Figure 2 — effective wave time series (superposition)",
        )
        .text(&format!(
            "p2 eq 12 on S_eff (p2 Fig 1) with {COMPONENTS} equal-energy components (p2 ref. 38; \
             the paper does not give N) and uniform phases, seed {SEED}, one hour at \
             dt = {DT_S} s; the first {SHOWN_S} s are drawn. The statistics below are of this \
             one record; p2 Table 2's columns (100 realisations, superposition and SDE) come \
             with the filter crate. The SDE curve of the figure also comes with it.",
        ))
        .figure(id);
    record_moments::quote(
        report,
        "p2.fig2.superposition",
        "the superposition record",
        &eta,
    )?;
    Ok(())
}
