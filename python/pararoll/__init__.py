"""pararoll: parametric roll of ships in head and following seas.

The chain from a sea spectrum and a hull to the risk of large roll, computed by the pararoll
Rust crates (this package holds no numerics of its own):

- ``Spectrum``: PM, JONSWAP, ITTC (p1 eqs 1.21-1.22, p2 eq 1), tabulated or from MHKiT's
  S(f) in m^2/Hz; Grim's effective wave and encounter frequency (p2 eqs 2-6); moments;
  synthesis of time series (p2 eq 12, p1 eq 1.24).
- ``fit_filter`` -> ``Filter``: the stable 6th-order linear filter (p2 eqs 7-11), poles and
  Lyapunov variance.
- ``LoadedHull``: offsets or STL mesh -> particulars, GZ, GM in waves, Delta-GM (p2 Fig 4)
  and the restoring polynomials (p2 eqs 18-19); ``LoadedHull.from_preset(DTC, mesh, ...)``
  reads the Duisburg Test Case mesh in its frame and scale (``DTC``, a ``MeshPreset``).
- ``RollShip`` (or ``RollShip.from_hull(hull, roll_period_s, beta1_per_s, ...)``),
  ``roll_ensemble`` (Monte Carlo of the 8-state SDE, p2 eq 20),
  ``roll_superposition_ensemble`` (the same roll model driven by superposition records,
  p2 section 4.2) and
  ``closure_steady_state`` (moment closure, p2 eqs 13-24).
- Risk: ``probability_of_exceedance`` (p1 eq 1.31), ``rate_from_waiting_times``,
  ``rate_from_counts``, ``fit_extremes``, ``fit_roll_pdf`` (p2 eqs 25-28).
- ``assess``: the whole chain from a TOML string or a dict (docs/assess.md).

Units are SI and in the argument names (``_m``, ``_s``, ``_deg``, ``_rad_s``); angular
frequencies in rad/s and densities in m^2 s/rad, except the ``_hz`` helpers.

Array arguments are array-likes (lists, tuples, scalars, ints, float32, pandas Series, Index
or one-column DataFrame, xarray), converted by ``numpy.asarray(x, dtype=float64)``; they
must be 1-D (a single column is squeezed) and finite, and at most ``MAX_POINTS`` long
(``MAX_HULL_POINTS`` = 10 000 for hull curves, the CLI's cap; ``MAX_THRESHOLDS`` for roll
thresholds). Errors are ``ValueError`` (``TypeError`` for an unconvertible type, ``OSError``
for unreadable files) and name the argument or, for ``assess(dict)``, the key path.
"""

from ._pararoll import (
    DTC,
    MAX_HULL_POINTS,
    MAX_POINTS,
    MAX_THRESHOLDS,
    Filter,
    LoadedHull,
    MeshPreset,
    RollShip,
    Spectrum,
    __version__,
    assess,
    closure_steady_state,
    fit_extremes,
    fit_filter,
    fit_roll_pdf,
    probability_of_exceedance,
    rate_from_counts,
    rate_from_waiting_times,
    roll_ensemble,
    roll_superposition_ensemble,
)

__all__ = [
    "DTC",
    "MAX_HULL_POINTS",
    "MAX_POINTS",
    "MAX_THRESHOLDS",
    "Filter",
    "LoadedHull",
    "MeshPreset",
    "RollShip",
    "Spectrum",
    "__version__",
    "assess",
    "closure_steady_state",
    "fit_extremes",
    "fit_filter",
    "fit_roll_pdf",
    "probability_of_exceedance",
    "rate_from_counts",
    "rate_from_waiting_times",
    "roll_ensemble",
    "roll_superposition_ensemble",
]
