//! The probability that a standard normal variable exceeds 3, by quadrature of its density
//! over [3, ∞), beside the value from the complementary error function's tables
//! (1.349898e-3).
//!
//! `cargo run -p pararoll-numeric --example normal_probability`

use pararoll_numeric::integrate;

fn main() -> Result<(), pararoll_numeric::NumericError> {
    let density = |x: f64| (-0.5 * x * x).exp() / (2.0 * std::f64::consts::PI).sqrt();
    let tail = integrate(density, 3.0, f64::INFINITY, 1e-12)?;
    println!(
        "P(Z > 3) = {:.9e} (tables: 1.349898e-3), estimated error {:.1e}, {} evaluations",
        tail.value, tail.error_estimate, tail.evaluations
    );
    Ok(())
}
