//! The hull a command reads: offsets CSV or an STL mesh (optionally gzip-compressed), with
//! the mesh's axes, scale and origin. Parsing is the hull crate's (`HullGeometry::read_with`,
//! given `std::fs::read`); this names the flags.

use anyhow::Context;
use pararoll_hull::{Axis, MeshOptions};

/// Mesh options from an axes list such as `x,-y,z`, per-axis scales and an origin.
pub fn mesh_options(
    axes: &str,
    scale: [f64; 3],
    origin_m: [f64; 3],
    what: &str,
) -> anyhow::Result<MeshOptions> {
    Ok(MeshOptions {
        axes: Axis::parse_triple(axes).with_context(|| what.to_owned())?,
        scale,
        origin_m,
    })
}

/// Numbers separated by commas (spaces around them allowed), each finite.
fn parse_numbers(text: &str) -> Result<Vec<f64>, String> {
    text.split(',')
        .map(|p| {
            let p = p.trim();
            match p.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!("`{p}` is not a finite number")),
            }
        })
        .collect()
}

/// `--mesh-scale`: one factor for all three axes (`59.407`) or three (`sx,sy,sz`, each may be
/// negative to mirror its axis).
///
/// # Errors
/// A message naming the allowed forms for any other count or a value that is not a number.
pub fn parse_scale(text: &str) -> Result<[f64; 3], String> {
    match parse_numbers(text)?[..] {
        [s] => Ok([s; 3]),
        [x, y, z] => Ok([x, y, z]),
        ref v => Err(format!(
            "{} values: allowed one factor or three, e.g. 59.407 or -59.407,59.407,59.407",
            v.len()
        )),
    }
}

/// `--mesh-origin-m`: a point of exactly three comma-separated numbers, `x,y,z` (m).
///
/// # Errors
/// A message naming the allowed form for any other count or a value that is not a number.
pub fn parse_point(text: &str) -> Result<[f64; 3], String> {
    match parse_numbers(text)?[..] {
        [x, y, z] => Ok([x, y, z]),
        ref v => Err(format!(
            "{} values: allowed exactly three, x,y,z (m), e.g. 0,0,5",
            v.len()
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_and_points_take_their_documented_forms() {
        assert_eq!(parse_scale("59.407"), Ok([59.407; 3]));
        assert_eq!(
            parse_scale("-59.407, 59.407,59.407"),
            Ok([-59.407, 59.407, 59.407])
        );
        assert!(parse_scale("1,2").unwrap_err().contains("2 values"));
        assert!(parse_scale("1,x,2").unwrap_err().contains("`x`"));
        assert!(parse_scale("nan").is_err());
        assert_eq!(parse_point("0,0,5"), Ok([0.0, 0.0, 5.0]));
        assert!(parse_point("0,0,0,99").unwrap_err().contains("4 values"));
        assert!(parse_point("5").unwrap_err().contains("exactly three"));
    }
}
