"""The Python side of `cargo xtask bench --python`: one call of the `pararoll` package timed
as its users call it (best of 5), with the inputs of xtask/src/bench_bindings.rs.

    python benches/peers/binding_overhead.py fit|gm|closure   # prints RESULT <seconds>
"""

import pathlib
import sys
import time

import numpy as np

import pararoll

ROOT = pathlib.Path(__file__).resolve().parents[2]


def best_of(n, f):
    best = float("inf")
    for _ in range(n):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
    return best


def main(case):
    seen = pararoll.Spectrum.ittc(5.0, 9.99).effective_wave(262.0).encounter(0.0)
    if case == "fit":
        return best_of(5, lambda: pararoll.fit_filter(seen))
    if case == "gm":
        # The DTC at model scale as published (DtcParticulars::PUBLISHED: 1:59.407, GM 1.965 m).
        hull = pararoll.LoadedHull(
            mesh=ROOT / "data/dtc/DTC-scaled.stl.gz", mesh_scale=[59.407],
            lpp_m=355.0, draught_m=14.5, gm_m=1.965,
        )
        crests = 355.0 * np.arange(27) / 26.0
        return best_of(5, lambda: hull.gm_in_wave(355.0, 4.0, crests))
    if case == "closure":
        ship = pararoll.RollShip(
            lpp_m=262.0, gm_m=1.965, roll_period_s=25.1, beta1_per_s=3.64e-3, beta3_s_per_rad2=4.25,
            gamma=[0.922, 2.717, -4.768, 2.326, -0.390], rho=[0.507, 0.037, -0.0095, -0.0031],
        )
        f = pararoll.fit_filter(seen)
        return best_of(5, lambda: pararoll.closure_steady_state(ship, f, 3))
    raise SystemExit(f"unknown case {case!r}: fit, gm or closure")


if __name__ == "__main__":
    print(f"RESULT {main(sys.argv[1])}")
