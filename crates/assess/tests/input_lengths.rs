//! Lists of the wrong length and bad restoring tables in an assessment are refused, naming the
//! key (through TOML's own error) and the allowed length, never truncated (issue #24).

use pararoll_assess::Assessment;

fn examples() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

const DAMPING: &str = "roll_period_s = 25.1\nbeta1 = 3.64e-3\nbeta3 = 4.25\n";
const SEA: &str = "[[sea_states]]\nkind = \"ittc\"\nhs = 5.0\nt01 = 9.99\n";

fn refused(ship: &str) -> String {
    match Assessment::from_toml_str(&format!("[ship]\n{ship}\n{DAMPING}\n{SEA}")) {
        Err(e) => e.to_string(),
        Ok(a) => match a.ship().roll_ship(&files(&a)) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("accepted: {ship}"),
        },
    }
}

#[test]
fn mesh_vectors_of_the_wrong_length_are_refused() {
    let mesh = "mesh = \"../data/dtc/DTC-scaled.stl.gz\"\nlpp_m = 355.0\ndraught_m = 14.5\ngm_m = 2.0\nmesh_scale = 59.407\n";
    let e = refused(&format!("{mesh}mesh_origin_m = [0.0, 0.0, 0.0, 99.0]"));
    assert!(
        e.contains("mesh_origin_m") && e.contains("4 values") && e.contains("exactly 3"),
        "{e}"
    );
    let e = refused(&format!("{mesh}mesh_origin_m = [0.0, 0.0]"));
    assert!(e.contains("mesh_origin_m") && e.contains("2 values"), "{e}");
    let per_axis = mesh.replace(
        "mesh_scale = 59.407",
        "mesh_scale = [59.407, 59.407, 59.407, 1.0]",
    );
    let e = refused(&per_axis);
    assert!(
        e.contains("mesh_scale") && e.contains("4 values") && e.contains("exactly 3"),
        "{e}"
    );
}

#[test]
fn table_rows_of_the_wrong_length_and_bad_gz_tables_are_refused() {
    let base = "lpp_m = 262.0\ngm_m = 1.965\nrho = [0.3]\n";
    let e = refused(&format!(
        "{base}gz_table = [[0, 0], [10, 0.3, 99], [20, 0.6], [30, 0.8], [40, 0.9]]"
    ));
    assert!(
        e.contains("gz_table") && e.contains("row 1") && e.contains("exactly 2"),
        "{e}"
    );
    // Duplicate heels.
    let e = refused(&format!(
        "{base}gz_table = [[0, 0], [10, 0.3], [10, 0.35], [30, 0.8], [40, 0.9]]"
    ));
    assert!(
        e.contains("gz_table") && e.contains("strictly increasing"),
        "{e}"
    );
    // Heels up to 400°.
    let e = refused(&format!(
        "{base}gz_table = [[0, 0], [10, 0.3], [20, 0.6], [30, 0.8], [400, 0.9]]"
    ));
    assert!(e.contains("gz_table") && e.contains("[-pi, pi]"), "{e}");
    // GZ ≠ 0 upright.
    let e = refused(&format!(
        "{base}gz_table = [[0, 0.2], [10, 0.3], [20, 0.6], [30, 0.8], [40, 0.9]]"
    ));
    assert!(e.contains("gz_table") && e.contains("GZ(0) = 0"), "{e}");
}

#[test]
fn the_shipped_mesh_example_still_reads_and_loads() {
    // Per-axis mesh_scale (a list of 3) and the DTC's lines stretched to the C11's: accepted
    // by every geometry check, its restoring fitted.
    let text = std::fs::read_to_string(examples().join("assess_c11_class.toml")).unwrap();
    let a = Assessment::from_toml_str(&text).unwrap();
    let (ship, provenance) = a.ship().roll_ship(&files(&a)).unwrap();
    assert_eq!(provenance.source, "mesh");
    assert!((ship.gm_m() - 1.965).abs() < 1e-9, "{}", ship.gm_m());
}

/// The files the spec names, read from the examples folder.
fn files(a: &pararoll_assess::Assessment) -> pararoll_assess::ResolvedInputs {
    pararoll_assess::ResolvedInputs::read_with(a.ship(), &examples(), |p| std::fs::read(p)).unwrap()
}
