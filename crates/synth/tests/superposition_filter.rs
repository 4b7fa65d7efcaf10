//! `Superposition::filtered` against the direct sum of gain × component.

use pararoll_synth::Superposition;

#[test]
fn filtered_components_are_the_gain_times_the_signal() {
    let w = Superposition::from_components(
        vec![0.3, 0.7, 1.1],
        vec![1.0, 0.5, 0.2],
        vec![0.1, -1.0, 2.0],
    )
    .unwrap();
    let gain = |om: f64| 2.0 - 3.0 * om; // positive, then negative
    let f = w.filtered(gain).unwrap();
    for t in [0.0, 1.7, 12.3] {
        let direct: f64 = (0..3)
            .map(|k| {
                gain(w.omega_rad_s()[k])
                    * w.amplitude_m()[k]
                    * (w.omega_rad_s()[k] * t + w.phase_rad()[k]).cos()
            })
            .sum();
        assert!((f.elevation_m(t) - direct).abs() < 1e-12, "{t}");
    }
    assert!(w.filtered(|_| f64::NAN).is_err());
}
