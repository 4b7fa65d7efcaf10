//! The serde forms (feature `serde`): [`LinearFilter`] as its coefficients `alpha` (α_1…α_n)
//! and gain `k`, validated by [`LinearFilter::new`] on the way in (an unstable or odd-order
//! filter is refused), and [`FitOptions`] as a table whose keys other than `order` default to
//! [`FitOptions::new`]'s values.

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::{FitOptions, LinearFilter, Weighting};

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct Coefficients {
    alpha: Vec<f64>,
    k: f64,
}

impl<'de> Deserialize<'de> for LinearFilter {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let c = Coefficients::deserialize(d)?;
        LinearFilter::new(c.alpha, c.k).map_err(D::Error::custom)
    }
}

impl Serialize for LinearFilter {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        Coefficients {
            alpha: self.alpha().to_vec(),
            k: self.k(),
        }
        .serialize(s)
    }
}

/// [`FitOptions`] with every key but `order` optional; `band_rad_s` is `[lower, upper]`.
#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct FitTable {
    order: usize,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    band_rad_s: Option<[f64; 2]>,
    #[serde(default)]
    points: Option<usize>,
    #[serde(default)]
    weighting: Option<Weighting>,
    #[serde(default)]
    match_variance: Option<bool>,
}

impl<'de> Deserialize<'de> for FitOptions {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let t = FitTable::deserialize(d)?;
        let defaults = FitOptions::new(t.order);
        let options = FitOptions {
            order: t.order,
            band_rad_s: t.band_rad_s.map(|[lo, hi]| (lo, hi)),
            points: t.points.unwrap_or(defaults.points),
            weighting: t.weighting.unwrap_or(defaults.weighting),
            match_variance: t.match_variance.unwrap_or(defaults.match_variance),
        };
        options.validate().map_err(D::Error::custom)?;
        Ok(options)
    }
}

impl Serialize for FitOptions {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        FitTable {
            order: self.order,
            band_rad_s: self.band_rad_s.map(|(lo, hi)| [lo, hi]),
            points: Some(self.points),
            weighting: Some(self.weighting),
            match_variance: Some(self.match_variance),
        }
        .serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn p2_table_1_reads_as_the_constructed_filter_and_bad_ones_are_refused() {
        let text = "alpha = [0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140]\nk = 0.0459";
        let f: LinearFilter = toml::from_str(text).unwrap();
        let want = LinearFilter::new(vec![0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140], 0.0459);
        assert_eq!(f, want.unwrap());
        let odd = toml::from_str::<LinearFilter>("alpha = [1.0, 2.0, 3.0]\nk = 1.0");
        assert!(odd.unwrap_err().to_string().contains("order"));
        // s² − s + 1 has poles in the right half-plane.
        let unstable = toml::from_str::<LinearFilter>("alpha = [-1.0, 1.0]\nk = 1.0");
        assert!(unstable.unwrap_err().to_string().contains("unstable"));
        let gain = toml::from_str::<LinearFilter>("alpha = [1.0, 1.0]\nk = 0.0");
        assert!(gain.unwrap_err().to_string().contains('k'));
        let json: LinearFilter =
            serde_json::from_str(r#"{"alpha": [1.0, 1.0], "k": 2.0}"#).unwrap();
        assert_eq!(json.k(), 2.0);
    }

    #[test]
    fn fit_options_default_like_new_and_are_checked() {
        let o: FitOptions = toml::from_str("order = 6").unwrap();
        assert_eq!(o, FitOptions::new(6));
        let o: FitOptions =
            toml::from_str("order = 4\nband_rad_s = [0.2, 1.5]\nweighting = \"target\"").unwrap();
        assert_eq!(o.band_rad_s, Some((0.2, 1.5)));
        assert_eq!(o.weighting, Weighting::Target);
        let few = toml::from_str::<FitOptions>("order = 6\npoints = 10");
        assert!(few.unwrap_err().to_string().contains("points"));
        let band = toml::from_str::<FitOptions>("order = 6\nband_rad_s = [1.0, 0.5]");
        assert!(band.is_err());
        assert!(toml::from_str::<FitOptions>("order = 6\npoint = 500").is_err());
    }

    proptest! {
        /// A stable filter and any valid options survive TOML and back unchanged.
        #[test]
        fn filters_and_options_round_trip(
            wn in proptest::collection::vec((0.1f64..3.0, 0.05f64..1.0), 1..4),
            k in 0.01f64..10.0,
            points in 100usize..1000,
            lo in 0.0f64..1.0, width in 0.1f64..3.0,
        ) {
            // A product of stable quadratic factors s² + 2ζω s + ω².
            let mut poly = vec![1.0];
            for (w, z) in &wn {
                let q = [1.0, 2.0 * z * w, w * w];
                let mut next = vec![0.0; poly.len() + 2];
                for (i, p) in poly.iter().enumerate() {
                    for (j, c) in q.iter().enumerate() {
                        next[i + j] += p * c;
                    }
                }
                poly = next;
            }
            let filter = LinearFilter::new(poly[1..].to_vec(), k).unwrap();
            let back: LinearFilter = toml::from_str(&toml::to_string(&filter).unwrap()).unwrap();
            prop_assert_eq!(back, filter);
            let options = FitOptions {
                band_rad_s: Some((lo, lo + width)),
                points,
                ..FitOptions::new(2 * wn.len())
            };
            let back: FitOptions = toml::from_str(&toml::to_string(&options).unwrap()).unwrap();
            prop_assert_eq!(back, options);
        }
    }
}
