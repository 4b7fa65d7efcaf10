//! Reading an assessment checks it whole, once, before any work: each field named by its path
//! in the file, each sea state's family and parameters, and the work limits. A value that
//! reads is a checked value: a spectrum that builds, a ship within its ranges.

use pararoll_assess::{AssessError, Assessment, SeaStateKind, ShipSpec};

const SHIP: &str = "[ship]\nlpp_m = 262.0\ngm_m = 1.965\ngamma = [1.0, 0.0, 0.0, 0.0, 0.0]\n\
                    rho = [0.3]\nroll_period_s = 25.1\nbeta1 = 3.64e-3\nbeta3 = 4.25\n";

fn read(sea: &str, analysis: &str) -> Result<Assessment, AssessError> {
    Assessment::from_toml_str(&format!("{SHIP}{sea}\n[analysis]\n{analysis}\n"))
}

fn refused(sea: &str) -> String {
    match read(sea, "") {
        Err(AssessError::Config(m)) => m,
        other => panic!("{sea}: not a config error: {other:?}"),
    }
}

#[test]
fn a_parameter_the_family_does_not_take_or_lacks_is_refused_by_index() {
    let ok = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n";
    let m = refused(&format!(
        "{ok}[[sea_states]]\nkind = \"pm\"\nhs = 5.0\nt01 = 9.0\n"
    ));
    assert_eq!(m, "sea_states[1].t01: does not apply to kind = \"pm\"");
    let m = refused(&format!(
        "{ok}[[sea_states]]\nkind = \"jonswap\"\nhs = 5.0\n"
    ));
    assert_eq!(m, "sea_states[1]: kind = \"jonswap\" needs hs and tp");
    let m = refused("[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\ntp = 9.0\n");
    assert_eq!(m, "sea_states[0].tp: does not apply to kind = \"ittc\"");
    let m = refused("[[sea_states]]\nkind = \"bretschneider\"\nhs = 5.0\n");
    assert!(
        m.starts_with("sea_states[0].kind = \"bretschneider\": allowed"),
        "{m}"
    );
}

#[test]
fn a_spectrum_its_constructor_refuses_is_refused_on_reading() {
    // γ < 1 passes the positive check but not JONSWAP's own.
    let m = refused("[[sea_states]]\nkind = \"jonswap\"\nhs = 5.0\ntp = 12.0\ngamma = 0.5\n");
    assert!(m.starts_with("sea_states[0]: "), "{m}");
    assert!(m.contains("0.5"), "{m}");
}

#[test]
fn what_reads_is_what_was_written() {
    let a = read(
        "[[sea_states]]\nkind = \"jonswap\"\nhs = 4.0\ntp = 11.0\nprobability = 0.25\n",
        "closure = 2\nthresholds_deg = [15.0]\nseed = 7\n",
    )
    .unwrap();
    let st = &a.sea_states()[0];
    assert_eq!(st.kind(), SeaStateKind::Jonswap);
    assert_eq!(
        (st.hs_m(), st.tp_s(), st.t01_s(), st.gamma()),
        (Some(4.0), Some(11.0), None, None)
    );
    assert_eq!(st.probability(), 0.25);
    assert_eq!(a.analysis().closure(), 2);
    assert_eq!(a.analysis().thresholds_deg(), &[15.0]);
    assert_eq!(a.analysis().seed(), 7);
    // The defaults of docs/assess.md.
    assert_eq!(a.analysis().realisations(), 20);
    assert_eq!(a.analysis().duration_s(), 1800.0);
    assert_eq!(a.ship().heading_deg(), 180.0);
    assert_eq!(a.ship().speed_m_s(), 0.0);
    // Hs 4 m of JONSWAP: m0 = Hs²/16 to the standard normalisation's few per cent.
    let s = st.sea_spectrum().unwrap();
    let (lo, hi, n) = (0.05, 4.0, 20_000);
    let dw = (hi - lo) / n as f64;
    let m0: f64 = (0..n)
        .map(|i| s.density(lo + (i as f64 + 0.5) * dw) * dw)
        .sum();
    assert!((m0 / 1.0 - 1.0).abs() < 0.05, "m0 = {m0} m², Hs²/16 = 1");
}

#[test]
fn the_work_limit_is_checked_on_reading() {
    let sea = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n";
    let e = read(
        sea,
        "protocol = \"p2\"\nrealisations = 1000000\nduration_s = 3.6e5\n",
    )
    .unwrap_err();
    assert!(
        matches!(e, AssessError::TooMuchWork { .. }) && e.to_string().contains("path-steps"),
        "{e}"
    );
}

#[test]
fn the_ship_alone_reads_without_sea_states_and_is_checked() {
    let ship = ShipSpec::from_assessment_toml(SHIP).unwrap();
    assert_eq!(ship.roll_period_s(), 25.1);
    assert_eq!(ship.beta1_per_s(), 3.64e-3);
    let bad = SHIP.replace("roll_period_s = 25.1", "roll_period_s = 900.0");
    let e = ShipSpec::from_assessment_toml(&bad)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("ship.roll_period_s = 900: allowed [1, 600] s"),
        "{e}"
    );
    // Sea states that would not read are not read.
    let with_bad_sea = format!("{SHIP}[[sea_states]]\nkind = \"nonsense\"\n");
    assert!(ShipSpec::from_assessment_toml(&with_bad_sea).is_ok());
}

#[test]
fn a_shape_error_and_a_range_error_are_told_apart() {
    let text = format!("{SHIP}[[sea_states]]\nkind = \"ittc\"\nhs = -5.0\nt01 = 9.99\n");
    let de = toml::Deserializer::parse(&text).unwrap();
    let inner = Assessment::from_deserializer(de).unwrap();
    assert_eq!(
        inner.unwrap_err().to_string(),
        "sea_states[0].hs = -5: allowed (0, inf)"
    );
    let typo = text.replace("t01 =", "t0l =");
    let de = toml::Deserializer::parse(&typo).unwrap();
    assert!(Assessment::from_deserializer(de).is_err());
    // Through serde alone the check's message is the format's custom error.
    let e = toml::from_str::<Assessment>(&text).unwrap_err().to_string();
    assert!(e.contains("sea_states[0].hs = -5: allowed (0, inf)"), "{e}");
}

#[test]
fn a_scatter_cell_is_named_by_the_fields_the_user_wrote() {
    let scatter = |edit: &str| {
        let mut t = String::from(
            "[scatter]\nkind = \"ittc\"\nhs_m = [3.0, 5.0]\nperiod_s = [8.0, 10.0]\n\
             probability = [[0.25, 0.25], [0.25, 0.25]]\n",
        );
        t.push_str(edit);
        t
    };
    let m = refused(&scatter("").replace("hs_m = [3.0, 5.0]", "hs_m = [-3.0, 5.0]"));
    assert_eq!(m, "scatter.hs_m[0] = -3: allowed (0, inf)");
    let m = refused(&scatter("").replace("period_s = [8.0, 10.0]", "period_s = [8.0, 0.0]"));
    assert_eq!(m, "scatter.period_s[1] (t01) = 0: allowed (0, inf)");
    let m = refused(&scatter("").replace("kind = \"ittc\"", "kind = \"itc\""));
    assert!(m.starts_with("scatter.kind = \"itc\": allowed"), "{m}");
    let m = refused(&scatter("period = \"tp\"\n"));
    assert_eq!(
        m,
        "scatter.period = \"tp\": does not apply to kind = \"ittc\""
    );
    let jonswap = scatter("gamma = 0.5\n").replace("kind = \"ittc\"", "kind = \"jonswap\"");
    let m = refused(&jonswap);
    assert!(m.starts_with("scatter cell [0][0]: "), "{m}");
}

#[test]
fn weights_budgets_headings_and_ranges_are_refused_on_reading() {
    let zero = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\nprobability = 0.0\n";
    let m = refused(&format!("{zero}{zero}"));
    assert!(
        m.starts_with("sea_states: the probabilities sum to 0"),
        "{m}"
    );
    let sea = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n";
    // Eight first paths of 1e9 s of burn-in cannot fit a budget of 1000 path-steps.
    let e = read(sea, "burn_in_s = 1e9\nmax_path_steps = 1000.0\n").unwrap_err();
    assert!(
        matches!(e, AssessError::TooMuchWork { .. }) && e.to_string().contains("first paths"),
        "{e}"
    );
    // The stationary protocol's first batch is p2's template of `realisations` paths.
    let e = read(sea, "realisations = 200000\nduration_s = 1800.0\n").unwrap_err();
    assert!(
        matches!(e, AssessError::TooMuchWork { .. }) && e.to_string().contains("first batch"),
        "{e}"
    );
    // Under p2's protocol the stationary budget does not apply.
    assert!(read(sea, "protocol = \"p2\"\nmax_path_steps = 1000.0\n").is_ok());
    let ship = |from: &str, to: &str| {
        Assessment::from_toml_str(&format!("{}{sea}", SHIP.replace(from, to)))
            .unwrap_err()
            .to_string()
    };
    let e = ship("beta3 = 4.25", "beta3 = 4.25\nheading_deg = 90.0");
    assert!(
        e.starts_with("ship.heading_deg = 90: allowed a heading other than 90"),
        "{e}"
    );
    let e = ship("gm_m = 1.965", "gm_m = 1e6");
    assert_eq!(e, "ship.gm_m = 1e6: allowed (0, 100] m");
    let e = ship("roll_period_s = 25.1", "roll_period_s = 1e-6");
    assert!(
        e.starts_with("ship.roll_period_s = 1e-6: allowed [1, 600] s"),
        "{e}"
    );
    let e = ship("beta1 = 3.64e-3", "beta1 = 1e6");
    assert!(
        e.starts_with("ship.beta1 = 1e6: allowed [0, 10] 1/s"),
        "{e}"
    );
    let many = vec!["10.0"; 1001].join(", ");
    let m = match read(sea, &format!("thresholds_deg = [{many}]\n")) {
        Err(AssessError::Config(m)) => m,
        other => panic!("{other:?}"),
    };
    assert_eq!(
        m,
        "analysis.thresholds_deg: 1001 thresholds: allowed at most 1000"
    );
}

#[test]
fn the_ship_alone_refuses_tables_an_assessment_does_not_have() {
    let e = ShipSpec::from_assessment_toml(&format!("{SHIP}[foo]\nx = 1\n"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("unknown field `foo`"), "{e}");
    // The tables of an assessment are taken and not read.
    let full = format!("{SHIP}[analysis]\nclosure = 3\n[scatter]\nkind = \"x\"\n");
    assert!(ShipSpec::from_assessment_toml(&full).is_ok());
}

/// With two paths the Student-t half-width of E[X1²] exceeds the estimate (t = 12.7 at one
/// degree of freedom); the reported interval stops at what is possible.
#[test]
fn intervals_of_few_paths_stop_at_what_is_possible() {
    let sea = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n";
    let a = read(
        sea,
        "protocol = \"p2\"\nrealisations = 2\nduration_s = 20.0\nclosure = 2\n",
    )
    .unwrap();
    let r = a
        .run(&pararoll_assess::ResolvedInputs::none(), None)
        .unwrap();
    let mc = &r.sea_states[0].monte_carlo;
    let [lo, hi] = mc.e_x1_sq_95.unwrap();
    assert!(
        lo >= 0.0 && lo <= mc.e_x1_sq_rad2 && mc.e_x1_sq_rad2 <= hi,
        "{lo} {hi}"
    );
    if let Some([klo, khi]) = mc.kurtosis_95 {
        assert!(klo >= 1.0 && klo <= khi, "{klo} {khi}");
    }
}

#[test]
fn a_gz_table_needs_five_rows() {
    let ship = SHIP.replace(
        "gamma = [1.0, 0.0, 0.0, 0.0, 0.0]",
        "gz_table = [[0, 0], [10, 0.3], [20, 0.6], [30, 0.8]]",
    );
    let sea = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n";
    let a = Assessment::from_toml_str(&format!("{ship}{sea}")).unwrap();
    let e = a
        .ship()
        .roll_ship(&pararoll_assess::ResolvedInputs::none())
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "ship.gz_table has 4 rows: allowed at least 5 [heel_deg, gz_m] rows"
    );
}
