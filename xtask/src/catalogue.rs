//! Every figure and table of both papers, in order, with how far we reproduce it.

use crate::report::{Report, Status};

fn drawing(what: &str) -> Status {
    Status::NotReproducible(format!("{what}; a drawing, it carries no data"))
}

/// Lists every item in the report's summary table.
pub fn list_all(report: &mut Report) {
    let items: Vec<(&str, &str, Status)> = vec![
        ("p1-fig1.1", "p1 Figure 1.1", drawing("waterline change along a passing wave")),
        (
            "p1-fig1.2",
            "p1 Figure 1.2",
            Status::StandIn("p1 gives no parameters; C11 roll period with a chosen damping and GM modulation".to_owned()),
        ),
        (
            "p1-ince-strutt",
            "p1 §1.2.1 threshold (no figure in p1)",
            Status::Reproduced,
        ),
        ("p1-fig1.3", "p1 Figure 1.3", drawing("cross-section of a floating container")),
        ("p1-fig1.4", "p1 Figure 1.4", drawing("sketch of the spring-pendulum model")),
        (
            "p1-fig1.5",
            "p1 Figure 1.5",
            Status::StandIn("MARIN's vessels X, Y, Z are not public: a spring-pendulum built from the C11-class hull of real lines; its status is computed from the threshold's shape".to_owned()),
        ),
        ("p1-fig1.6", "p1 Figure 1.6", drawing("sketch of the spring–double pendulum")),
        (
            "p1-sdpm-energy",
            "p1 §1.4 energy exchange (no figure in p1)",
            Status::StandIn("p1 gives no parameters; a pendulum tuned to the 2:1 internal resonance".to_owned()),
        ),
        ("p1-fig1.7a", "p1 Figure 1.7a", Status::Reproduced),
        ("p1-fig1.7b", "p1 Figure 1.7b", Status::Reproduced),
        ("p1-fig1.8", "p1 Figure 1.8 (wave panels)", Status::Reproduced),
        (
            "p1-fig1.8-hs",
            "p1 Figures 1.8–1.9 (printed Hs)",
            Status::Partial(
                "the printed Hs is compared with the standard PM spectrum; it cannot be matched without the paper's random spectra".to_owned(),
            ),
        ),
        (
            "p1-fig1.8-1.9-ship",
            "p1 Figures 1.8–1.9 (heave and roll panels)",
            Status::StandIn("p1's effective vessel parameters are not public: the C11-based spring-pendulum stand-in".to_owned()),
        ),
        (
            "p1-fig1.10",
            "p1 Figure 1.10",
            Status::StandIn("the C11-based spring-pendulum stand-in for p1's unpublished effective vessel".to_owned()),
        ),
        ("p2-table1", "p2 Table 1", Status::Partial("the method is reproduced (a 6th-order filter fitted to the effective-wave spectrum under a stability constraint, and its spectrum matches); the coefficients are not p2's (p2 gives neither its objective nor its band, so they need not agree)".to_owned())),
        ("p2-fig1", "p2 Figure 1", Status::Reproduced),
        ("p2-fig2", "p2 Figure 2", Status::Reproduced),
        ("p2-table2", "p2 Table 2", Status::Reproduced),
        ("p2-fig3", "p2 Figure 3", Status::Reproduced),
        ("p2-fig4", "p2 Figure 4", Status::StandIn("the C11's offsets are not public: the DTC's real lines transformed by Lackenby's method to the C11's Cb 0.562, then scaled to its Lpp, B and T; sections and flare are the DTC's; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-fig5", "p2 Figures 5–7", Status::StandIn("GM variation through the ΔGM curve of the C11-class hull from real lines; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-table3", "p2 Table 3", Status::StandIn("the C11's offsets are not public: the DTC's real lines transformed by Lackenby's method to the C11's Cb 0.562, then scaled to its Lpp, B and T; GM set to 1.965 m; the LCB is the DTC's fraction (the C11's is not published); checked against the physics it stands in for: the C11's displacement, a crest amidships lowering GM (Fig 4), GZ close to linear (Fig 9; crates/hull/tests/form_transform.rs)".to_owned())),
        (
            "p2-fig8",
            "p2 Figure 8",
            Status::StandIn("the C11 body plan is not public: the body plan of the C11-class hull from the DTC's lines; the hull checked against the physics it stands in for in Table 3's row".to_owned()),
        ),
        ("p2-fig9", "p2 Figure 9", Status::StandIn("GZ of the C11-class hull from the DTC's real lines; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-table4", "p2 Tables 4–6 (Monte Carlo columns)", Status::StandIn("superposition and SDE Monte Carlo with the C11-class hull from real lines; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-table5", "p2 Tables 5–6", Status::StandIn("closure columns with the C11-class hull from real lines (Monte Carlo columns in the Table 4 section); the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-fig10", "p2 Figures 10, 11, 18", Status::StandIn("moment transients with the C11-class hull's restoring terms; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-fig12", "p2 Figure 12", Status::StandIn("SDE roll with the C11-class hull from real lines; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-fig13", "p2 Figure 13", Status::StandIn("SDE and superposition roll PDFs with the C11-class hull from real lines; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-fig14", "p2 Figure 14", Status::NotReproduced("PDFs fitted to closure moments: set from the result when the closure has a stable rolling root".to_owned())),
        ("p2-fig15", "p2 Figure 15", Status::StandIn("type 1 and type 2 PDFs fitted to the SDE moments of the C11-class hull's parametric roll; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
        ("p2-fig16", "p2 Figure 16", Status::StandIn("type 2 PDF fitted to the SDE moments at Fn = 0.04 with the C11-class hull (checked in Table 3's row); the closure-moment curve is left out (see Fig 14)".to_owned())),
        ("p2-fig17", "p2 Figure 17", Status::Reproduced),
        ("p2-table7", "p2 Table 7 (+ our 4th order)", Status::StandIn("3rd- and 4th-order closure with the C11-class hull's restoring terms, from a consistent start, stable roots; the hull checked against the physics it stands in for in Table 3's row".to_owned())),
    ];
    for (id, label, status) in items {
        report.catalogue(id, label, status);
    }
    // Table 6 is listed with Table 5 ("p2 Tables 5–6") but has a section of its own.
    report.place_after("p2-table6", "p2-table5");
}
