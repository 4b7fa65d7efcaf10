//! Physical constants, in one place for every layer.

/// Standard gravity used throughout pararoll, m/s² (the value p1 and p2 compute with).
pub const GRAVITY_M_S2: f64 = 9.81;

/// Density of sea water used throughout pararoll, kg/m³ (the ITTC's 1025 at about 15 °C).
pub const SEA_WATER_DENSITY_KG_M3: f64 = 1025.0;
