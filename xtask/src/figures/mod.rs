//! One module per figure (or group of panels) of the papers, in the papers' order.

pub mod closure_cases;
mod dtc_validation;
mod method_map;
mod method_table;
mod p1_fig1_10;
mod p1_fig1_7;
mod p1_fig1_8;
mod p1_models;
mod p1_printed_hs;
mod p1_vessel;
mod p2_closure;
mod p2_closure_mc;
mod p2_fig1;
mod p2_fig17;
mod p2_fig2;
mod p2_hull;
pub mod p2_monte_carlo;
pub mod p2_roll_pdfs;
pub mod p2_shared;
mod p2_table1;
mod p2_table2;
mod threshold_check;
mod threshold_map;

use crate::context::Context;
use crate::report::Report;

/// A figure builder: computes, plots, writes data and its report section.
pub type Build = fn(&Context, &mut Report) -> anyhow::Result<()>;

/// Every figure builder with the id prefix `--only` matches against, in the papers' order.
pub const ALL: &[(&str, Build)] = &[
    ("p1-fig1.2", p1_models::resonant_roll),
    ("p1-ince-strutt", p1_models::stability_chart),
    ("p1-fig1.5", p1_vessel::thresholds),
    ("p1-sdpm-energy", p1_models::energy_exchange),
    ("p1-fig1.7a", p1_fig1_7::pierson_moskowitz),
    ("p1-fig1.7b", p1_fig1_7::jonswap),
    ("p1-fig1.8", p1_fig1_8::wave_record),
    ("p1-fig1.8-hs", p1_printed_hs::printed_hs),
    ("p1-fig1.8-1.9-ship", p1_vessel::random_seas),
    ("p1-fig1.10", p1_fig1_10::risk_against_wind),
    ("p2-table1", p2_table1::coefficients),
    ("p2-fig1", p2_fig1::effective_wave),
    ("p2-fig2", p2_fig2::effective_wave_records_figure),
    ("p2-table2", p2_table2::statistics),
    ("p2-fig3", p2_table2::densities),
    ("hull-dtc", dtc_validation::dtc),
    ("p2-fig4", p2_hull::delta_gm),
    ("p2-fig5", p2_hull::gm_variation),
    ("p2-table3", p2_hull::particulars),
    ("p2-fig8", p2_hull::body_plan),
    ("p2-fig9", p2_hull::gz_curve),
    ("p2-table4", p2_monte_carlo::tables),
    ("p2-table5", p2_closure::tables_5_6),
    ("p2-fig10", p2_closure::figures),
    ("p2-fig17", p2_fig17::orders),
    ("p2-table7", p2_closure::table_7),
    ("p2-closure-mc", p2_closure_mc::against_monte_carlo),
    ("threshold-map", threshold_map::map),
    ("method-map", method_map::map),
];

/// The sections a builder of [`ALL`] opens beyond the one its id names, in the order it opens
/// them (the report's order test runs a full run's sections from [`ALL`] with these).
#[cfg(test)]
pub const ALSO_OPENS: &[(&str, &[&str])] = &[
    (
        "p2-table4",
        &["p2-fig12", "p2-fig13", "p2-fig15", "p2-fig16"],
    ),
    ("p2-table5", &["p2-table6"]),
    ("p2-fig10", &["p2-fig14"]),
];
