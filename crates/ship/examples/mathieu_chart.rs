//! A coarse Ince–Strutt chart of the damped Mathieu equation (p1 eqs 1.3–1.4): `#` where the
//! upright state is unstable (parametric roll), `.` where it is stable.
//!
//! `cargo run -p pararoll-ship --example mathieu_chart`

use pararoll_ship::DampedMathieu;

fn main() -> Result<(), pararoll_ship::ShipError> {
    println!("d (rows, 0..1) against c (columns, 0..3), b = 0.02, ω = 2");
    for row in (0..=10).rev() {
        let d = f64::from(row) / 10.0;
        let line: String = (0..=60)
            .map(|col| {
                let c = 3.0 * f64::from(col) / 60.0;
                match DampedMathieu::new(0.02, c, d, 2.0) {
                    Ok(m) if !m.floquet_multipliers().is_stable() => '#',
                    _ => '.',
                }
            })
            .collect();
        println!("{d:4.1} {line}");
    }
    Ok(())
}
