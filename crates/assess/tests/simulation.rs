//! `SimulationSpec`: read and checked from TOML before any work, and run against closed forms.

use pararoll_assess::{AssessError, SimulationOutput, SimulationSpec};

/// An undamped, unmodulated pendulum (h = 0, b = 0) from rest at φ0: φ = φ0 cos ω0 t to
/// RK4's accuracy, so its largest roll is φ0 and its mean over whole periods is about 0.
fn free_pendulum(output: &str, realisations: usize) -> String {
    format!(
        r#"
duration_s = 251.0
dt_s = 0.01
record_every = 1
output = "{output}"
realisations = {realisations}
threshold_deg = 0.5

[model]
kind = "parametric-pendulum"
b = 0.0
omega0 = 0.2503
h = 0.0
omega = 0.5006
initial = [0.01745, 0.0]
"#
    )
}

#[test]
fn a_free_pendulum_keeps_its_amplitude_and_records_its_start() {
    let spec = SimulationSpec::from_toml_str(&free_pendulum("csv", 1)).unwrap();
    let sim = spec.run(None, None).unwrap();
    assert_eq!(sim.state_names, ["phi_rad", "phi_dot_rad_s"]);
    let r = &sim.realisations[0];
    assert!((r.max_roll_deg - 0.01745f64.to_degrees()).abs() < 1e-6);
    // Ten periods of 25.1 s: the mean is near zero, the variance φ0²/2.
    assert!(r.roll_mean_rad.abs() < 1e-4, "{}", r.roll_mean_rad);
    assert!((r.roll_variance_rad2 / (0.01745f64.powi(2) / 2.0) - 1.0).abs() < 1e-2);
    assert_eq!(r.first_exceedance_s, Some(0.01));
    assert_eq!(r.rows.len(), 25_101);
    assert_eq!(r.rows[0], (0.0, vec![0.01745, 0.0]));
    assert!(sim.blow_ups().is_empty());
}

#[test]
fn the_checks_come_before_any_work_and_name_the_key() {
    let two = SimulationSpec::from_toml_str(&free_pendulum("summary", 2));
    let err = two.unwrap_err().to_string();
    assert!(err.contains("realisations > 1"), "{err}");
    let spec = SimulationSpec::from_toml_str(&free_pendulum("summary", 1)).unwrap();
    let shard = spec.run(Some((0, 2)), None).unwrap_err().to_string();
    assert!(shard.contains("a shard needs"), "{shard}");
    assert_eq!(spec.output(), SimulationOutput::Summary);
    // Deserialising checks too: no value of the type skips the checks.
    let direct: Result<SimulationSpec, _> = toml::from_str(&free_pendulum("summary", 2));
    assert!(direct.unwrap_err().to_string().contains("realisations > 1"));
    let bad = free_pendulum("csv", 1).replace("dt_s = 0.01", "dt_s = -1.0");
    assert!(matches!(
        SimulationSpec::from_toml_str(&bad),
        Err(AssessError::Integrate(_))
    ));
    let nan = free_pendulum("csv", 1).replace("h = 0.0", "h = nan");
    assert!(
        SimulationSpec::from_toml_str(&nan)
            .unwrap_err()
            .to_string()
            .contains("model.h")
    );
    let rows = free_pendulum("csv", 1).replace("duration_s = 251.0", "duration_s = 2e5");
    let err = SimulationSpec::from_toml_str(&rows)
        .unwrap_err()
        .to_string();
    assert!(err.contains("rows"), "{err}");
}
