"""Parametric roll of a C11-class container ship, from the sea to the risk, in one script.

    pip install ./python        # from the repository root
    python python/examples/parametric_roll.py [--out DIR]

Steps: p2's ITTC sea (H1/3 = 5 m, T01 = 9.99 s); the DTC's public hull lines stretched to the
C11's Lpp, beam and draught and transformed by Lackenby's method to its Cb 0.562 (the C11-class
hull of docs/hull.md); GM in waves and the restoring polynomials
(p2 eqs 18-19); Grim's effective wave and its 6th-order filter (p2 eqs 2-11); a Monte Carlo
of the 8-state roll SDE (p2 eq 20); closure moments (p2 eqs 13-24); the roll PDF (eq 26)
and the Poisson risk of exceeding 20 degrees over 100 h (p1 eq 1.31). With matplotlib
installed, figures go to --out (default: the current folder).
"""

import argparse
import pathlib
import time

import numpy as np

import pararoll

ROOT = pathlib.Path(__file__).resolve().parents[2]
# File units -> m per axis: model scale 59.407 times (262/355, 40/51, 11.5/14.5).
DTC_TO_C11 = [43.84403943661971, 46.59372549019607, 47.115896551724134]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
    parser.add_argument("--realisations", type=int, default=8)
    parser.add_argument("--duration-s", type=float, default=1800.0)
    args = parser.parse_args()
    started = time.time()

    sea = pararoll.Spectrum.ittc(5.0, 9.99)
    print(f"sea: {sea}, Hs = {sea.moments()['hs_m']:.3f} m")

    stretched = pararoll.LoadedHull(
        mesh=ROOT / "data/dtc/DTC-scaled.stl.gz", mesh_scale=DTC_TO_C11,
        lpp_m=262.0, draught_m=11.5, gm_m=1.965,
    )
    # Sections moved along the length to the C11's fullness (LCB/Lpp kept).
    hull, form = stretched.transformed(0.562, gm_m=1.965)
    print(f"Lackenby: Cb {form['before']['cb']:.3f} -> {form['after']['cb']:.3f}")
    p = hull.particulars()
    print(f"hull: Lpp {p['lpp_m']:.1f} m, B {p['beam_m']:.1f} m, Cb {p['cb']:.3f}, GM {p['gm_m']:.3f} m")
    crests = np.linspace(0.0, 262.0, 27)
    gm_wave = hull.gm_in_wave(262.0, 8.0, crests)
    print(f"GM in a 262 m, 8 m wave: {gm_wave.min():.3f} .. {gm_wave.max():.3f} m over the crest positions")
    restoring = hull.restoring_fit()

    ship = pararoll.RollShip(
        lpp_m=262.0, gm_m=restoring["gm_m"], roll_period_s=25.1,
        beta1_per_s=3.64e-3, beta3_s_per_rad2=4.25,
        gamma=restoring["gamma"], rho=restoring["rho"],
    )
    seen = sea.effective_wave(262.0).encounter(0.0)
    filt = pararoll.fit_filter(seen)
    print(f"filter: relative L2 error {filt.relative_l2_error:.3f}, variance {filt.stationary_variance_m2():.4f} m^2")

    mc = pararoll.roll_ensemble(ship, filt, realisations=args.realisations,
                                duration_s=args.duration_s, seed=1, thresholds_deg=[20.0])
    closure = pararoll.closure_steady_state(ship, filt, order=3)
    print(f"E[phi^2]: Monte Carlo {mc['e_x1_sq_rad2']:.4f} rad^2 (kurtosis {mc['kurtosis']:.2f}), "
          f"closure K=3 {closure['e_x1_sq_rad2']:.4f} rad^2 ({closure['source']})")
    print(f"largest roll {mc['max_abs_roll_deg'].max():.1f} deg")

    pdf = pararoll.fit_roll_pdf(list(mc["raw_roll_moments"]), family=2, x=np.radians([20.0]))
    rate = pararoll.rate_from_counts(mc["entries"][0], mc["exposure_h"])
    risk = pararoll.probability_of_exceedance(rate["rate_per_h"], 100.0)
    print(f"P(|phi| > 20 deg) from the type-2 PDF: {pdf['exceedance'][0]:.2e}")
    print(f"entries into |phi| > 20 deg: {rate['events']} in {rate['exposure_h']:.1f} h, "
          f"rate {rate['rate_per_h']:.2f}/h [{rate['lower_per_h']:.2f}, {rate['upper_per_h']:.2f}], "
          f"risk over 100 h {risk:.3f}")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no figures")
    else:
        args.out.mkdir(parents=True, exist_ok=True)
        fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
        w = np.linspace(0.1, 1.6, 400)
        ax[0].plot(w, seen.density(w), label="effective wave")
        ax[0].plot(w, filt.density(w), "--", label="6th-order filter")
        ax[0].set(xlabel="omega (rad/s)", ylabel="S (m^2 s/rad)", title="excitation")
        ax[0].legend()
        ax[1].plot(restoring["elevation_m"], restoring["delta_gm_m"])
        ax[1].set(xlabel="effective elevation amidships (m)", ylabel="Delta GM (m)", title="GM in waves")
        x = mc["histogram_deg"]
        density = mc["histogram_density_per_deg"]
        # Bars below the floor (empty or nearly so) are left out, not clamped to it: the line
        # breaks there instead of dropping into vertical walls at the floor.
        floor = 1e-6
        keep = np.abs(x) < 30
        shown = np.where(density[keep] >= floor, density[keep], np.nan)
        ax[2].semilogy(x[keep], shown, label="Monte Carlo")
        ax[2].set(xlabel="roll (deg)", ylabel="PDF (1/deg)", title="roll")
        fig.tight_layout()
        path = args.out / "parametric_roll.png"
        fig.savefig(path, dpi=120)
        print(f"figure: {path}")
    print(f"done in {time.time() - started:.1f} s")


if __name__ == "__main__":
    main()
