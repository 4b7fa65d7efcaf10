//! The error type of the hull crate.

use crate::loading_checks::ASYMMETRY_TOLERANCE;

/// Everything that can go wrong with a hull or its hydrostatics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum HullError {
    /// A scalar parameter is NaN, infinite or outside its range.
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// Name of the parameter, with its unit.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// A sampling grid's parameter outside a range that depends on the grid's other
    /// parameters: a heel step against the largest heel, so that the curve keeps within
    /// [`crate::MAX_CURVE_POINTS`] points ([`crate::HeelGrid::new`]).
    #[error("parameter `{name}` = {value:e} is out of range: allowed {allowed}")]
    InvalidGrid {
        /// Name of the parameter, with its unit (`step_deg`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range for this grid, in words.
        allowed: String,
    },
    /// A loading or perpendiculars that do not fit the hull's own geometry: Lpp against the
    /// hull's length, the perpendiculars against its ends, the keel against the baseline, the
    /// draught against the depth, and Cb, beam and LCB against physical ranges.
    #[error("`{name}` = {value} does not fit the hull: allowed {allowed}")]
    AgainstGeometry {
        /// Name of the parameter or derived quantity, with its unit.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range for this hull, with the reason.
        allowed: String,
    },
    /// A hull that is not symmetric about its centreline y = 0 (upright it would heel: GZ at
    /// zero heel is the centre of buoyancy's offset, and BM about the centreline is wrong).
    #[error(
        "the hull is not symmetric about y = 0: its upright centre of buoyancy is at y = {ycb_m:.4} m; allowed |y| <= {allowed_m:.4} m ({ASYMMETRY_TOLERANCE} of the beam {beam_m:.3} m); check the mesh's axes and origin"
    )]
    Asymmetric {
        /// Transverse centre of buoyancy, upright at the draught, m.
        ycb_m: f64,
        /// The largest offset allowed, m.
        allowed_m: f64,
        /// The waterline beam, m.
        beam_m: f64,
    },
    /// Offsets that do not describe a hull, naming the station.
    #[error("offsets, station {station} (x = {x_m} m): {reason}")]
    InvalidStation {
        /// Zero-based index of the station in the order given.
        station: usize,
        /// Its longitudinal position, m.
        x_m: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// Too few stations.
    #[error("offsets need at least 3 stations, got {0}")]
    TooFewStations(usize),
    /// The equilibrium (sinkage and trim) did not converge.
    #[error("equilibrium not found at heel {heel_deg} deg: {reason}")]
    NoEquilibrium {
        /// Heel angle, degrees.
        heel_deg: f64,
        /// Why.
        reason: &'static str,
    },
    /// A least-squares fit that cannot be made.
    #[error("fit: {0}")]
    Fit(&'static str),
    /// A triangle mesh that is not a closed, consistently oriented hull surface.
    #[error("mesh: {0}")]
    Mesh(#[from] MeshError),
    /// A hull file could not be opened or read.
    #[error("{path}: {reason}")]
    Io {
        /// The file, as given.
        path: String,
        /// The system's message.
        reason: String,
    },
    /// A hull file was read but its content is not a valid hull.
    #[error("{path}: {source}")]
    InFile {
        /// The file, as given.
        path: String,
        /// What is wrong with it.
        source: Box<HullError>,
    },
    /// The input names no hull file or more than one.
    #[error("{what}: give exactly one")]
    ExactlyOneFile {
        /// The inputs in the caller's words (`--offsets/--mesh`, `ship.offsets, ship.mesh`).
        what: String,
    },
    /// Reading an offsets file failed.
    #[error("offsets file, line {line}: {reason}")]
    Parse {
        /// One-based line number.
        line: usize,
        /// What is wrong.
        reason: String,
    },
}

/// What is wrong with a triangle mesh, naming the facet (zero-based, in file order).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeshError {
    /// The file holds no facets.
    #[error("the mesh has no facets (empty file?)")]
    Empty,
    /// The file could not be read as STL (truncated, not STL, bad gzip).
    #[error("reading STL after {facets_read} facets: {reason}")]
    Read {
        /// Facets read before the failure.
        facets_read: usize,
        /// The reader's message.
        reason: String,
    },
    /// A binary STL whose header's facet count disagrees with the facets its bytes hold
    /// (84 header bytes, then 50 bytes a facet): truncated, padded, or a wrong header.
    #[error(
        "binary STL: the header says {header_facets} facets but the bytes after it hold {data_facets} facets and {extra_bytes} bytes more; allowed a header count equal to the facets held"
    )]
    FacetCount {
        /// The count in the header.
        header_facets: u32,
        /// Whole 50-byte facets after the header.
        data_facets: u64,
        /// Bytes left over after the whole facets.
        extra_bytes: u64,
    },
    /// A vertex coordinate is NaN or infinite.
    #[error("facet {facet}: a vertex coordinate is not finite")]
    NonFiniteVertex {
        /// The facet.
        facet: usize,
    },
    /// A facet with (near) zero area or two equal vertices.
    #[error("facet {facet}: degenerate (area {area_m2:e} m²)")]
    DegenerateFacet {
        /// The facet.
        facet: usize,
        /// Its area after scaling, m².
        area_m2: f64,
    },
    /// An edge used by only one facet (or by more than two): the surface is not closed.
    #[error(
        "facet {facet}: edge ({a:?})–({b:?}) is shared by {count} facet(s), not 2: the surface is not closed"
    )]
    OpenSurface {
        /// A facet on the offending edge.
        facet: usize,
        /// One end of the edge, m.
        a: [f64; 3],
        /// The other end, m.
        b: [f64; 3],
        /// How many facets use the edge.
        count: usize,
    },
    /// Two neighbouring facets run their shared edge in the same direction.
    #[error("facet {facet}: its orientation is inconsistent with facet {neighbour}")]
    InconsistentOrientation {
        /// The facet.
        facet: usize,
        /// The neighbour sharing the edge in the same direction.
        neighbour: usize,
    },
    /// The facets are wound consistently but inward (the enclosed volume is negative).
    #[error("the facets are wound inward (enclosed volume {volume_m3:e} m³); reverse them")]
    InwardOrientation {
        /// The signed enclosed volume, m³.
        volume_m3: f64,
    },
    /// The axis order is not a permutation of x, y, z.
    #[error("axes {0:?}: each of x, y, z must appear exactly once")]
    AxisOrder([Axis; 3]),
}

/// A file axis, possibly reversed, as used by [`crate::MeshOptions::axes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The file's x.
    X,
    /// The file's y.
    Y,
    /// The file's z.
    Z,
    /// The file's −x.
    NegX,
    /// The file's −y.
    NegY,
    /// The file's −z.
    NegZ,
}

impl Axis {
    /// (index into the file's xyz, sign).
    pub(crate) fn index_sign(self) -> (usize, f64) {
        match self {
            Axis::X => (0, 1.0),
            Axis::Y => (1, 1.0),
            Axis::Z => (2, 1.0),
            Axis::NegX => (0, -1.0),
            Axis::NegY => (1, -1.0),
            Axis::NegZ => (2, -1.0),
        }
    }
}

impl std::str::FromStr for Axis {
    type Err = HullError;

    /// `x`, `y`, `z`, `-x`, `-y` or `-z` (case-insensitive).
    fn from_str(s: &str) -> Result<Self, HullError> {
        Ok(match s.trim().to_ascii_lowercase().as_str() {
            "x" | "+x" => Axis::X,
            "y" | "+y" => Axis::Y,
            "z" | "+z" => Axis::Z,
            "-x" => Axis::NegX,
            "-y" => Axis::NegY,
            "-z" => Axis::NegZ,
            _ => {
                return Err(HullError::Parse {
                    line: 0,
                    reason: format!("axis `{s}`: allowed x, y, z, -x, -y, -z"),
                });
            }
        })
    }
}

impl From<pararoll_numeric::OutOfRange> for HullError {
    fn from(e: pararoll_numeric::OutOfRange) -> Self {
        Self::OutOfRange {
            name: e.name,
            value: e.value,
            allowed: e.allowed,
        }
    }
}
