"""Filter, hull, roll ensemble, closure, risk and assess through the bindings, against the
CLI and against closed forms."""

import math
import pathlib

import numpy as np
import pytest

import pararoll

SHIP = dict(
    lpp_m=262.0,
    gm_m=1.965,
    roll_period_s=25.1,
    beta1_per_s=3.64e-3,
    beta3_s_per_rad2=4.25,
    gamma=[1.0, 0.961, -1.625, 0.367, 0.0202],
    rho=[0.610, 0.031, -0.0030, -0.00013],
)


@pytest.fixture(scope="module")
def p2_filter():
    e = pararoll.Spectrum.ittc(5.0, 9.99).effective_wave(262.0).encounter(0.0)
    return pararoll.fit_filter(e)


def test_filter_fit_equals_the_cli(cli, p2_filter):
    out = cli("filter", "fit", "--kind", "ittc", "--hs", "5", "--t01", "9.99",
              "--effective-wave-length", "262", "--speed", "0")
    assert p2_filter.alpha == out["alpha"]
    assert p2_filter.k == out["k"]
    poles = sorted((p.real, p.imag) for p in p2_filter.poles)
    assert poles == sorted((p["re"], p["im"]) for p in out["poles"])


def test_filter_variance_matches_the_spectrum(p2_filter):
    e = pararoll.Spectrum.ittc(5.0, 9.99).effective_wave(262.0)
    assert p2_filter.stationary_variance_m2() == pytest.approx(e.moments()["m0"], rel=0.05)
    assert all(p.real < 0 for p in p2_filter.poles)


def test_box_barge_has_the_textbook_gm(tmp_path):
    rows = ["x_m,z_m,half_breadth_m"]
    for i in range(11):
        rows += [f"{10.0 * i},0,10", f"{10.0 * i},10,10"]
    path = tmp_path / "box.csv"
    path.write_text("\n".join(rows) + "\n")
    hull = pararoll.LoadedHull(offsets=path, lpp_m=100.0, draught_m=4.0, kg_m=6.0)
    p = hull.particulars()
    assert p["gm_m"] == pytest.approx(2.0 + 400.0 / 48.0 - 6.0, abs=1e-9)
    gz = hull.gz_curve(np.array([0.0, 5.0]))
    assert gz[0] == pytest.approx(0.0, abs=1e-12)
    assert gz[1] == pytest.approx(p["gm_m"] * math.sin(math.radians(5.0)), rel=0.02)


C11_FROM_DTC = pararoll.DTC.scaled_to(262.0, 40.0, 11.5)


@pytest.fixture(scope="module")
def c11_hull(root):
    # The C11-class hull: the DTC stretched to the C11's dimensions, then transformed to its Cb.
    stretched = pararoll.LoadedHull.from_preset(C11_FROM_DTC, root / "data/dtc/DTC-scaled.stl.gz", gm_m=1.965)
    hull, _ = stretched.transformed(0.562, gm_m=1.965)
    return hull


def test_dtc_crest_amidships_lowers_gm(c11_hull):
    assert c11_hull.kind == "mesh"
    dgm = c11_hull.delta_gm_curve(np.array([-2.0, 2.0]), 262.0)
    assert dgm[0] < 0 < dgm[1], dgm


def test_the_dtc_preset_is_the_hull_crates(root):
    dtc = pararoll.DTC
    assert (dtc.name, dtc.mesh_axes, dtc.mesh_scale, dtc.mesh_origin_m) == ("DTC", "x,y,z", (59.407,) * 3, (0.0,) * 3)
    assert (dtc.lpp_m, dtc.beam_m, dtc.draught_m, dtc.ap_x_m) == (355.0, 51.0, 14.5, 0.0)
    hull = pararoll.LoadedHull.from_preset(dtc, root / "data/dtc/DTC-scaled.stl.gz", gm_m=5.0)
    p = hull.particulars()
    assert p["lpp_m"] == 355.0 and p["draught_m"] == 14.5
    assert p["volume_m3"] == pytest.approx(dtc.volume_m3, rel=0.005)
    assert p["cb"] == pytest.approx(dtc.cb, abs=0.002)
    by_hand = pararoll.LoadedHull(mesh=root / "data/dtc/DTC-scaled.stl.gz", lpp_m=355.0, draught_m=14.5,
                                  gm_m=5.0, **dtc.mesh_kwargs())
    assert by_hand.particulars() == p
    # The sister hull of the reproduction: the per-axis scale it used to spell out.
    np.testing.assert_allclose(C11_FROM_DTC.mesh_scale,
                               [43.84403943661971, 46.59372549019607, 47.115896551724134], rtol=1e-14)


def test_roll_ship_from_hull_is_what_assess_fits(c11_hull, root):
    ship = pararoll.RollShip.from_hull(c11_hull, 25.1, 3.64e-3, 4.25)
    fit = c11_hull.restoring_fit()
    assert ship.gamma == fit["gamma"] and ship.rho == fit["rho"] and ship.gm_m == fit["gm_m"]
    assert (ship.lpp_m, ship.roll_period_s, ship.beta1_per_s, ship.beta3_s_per_rad2) == (262.0, 25.1, 3.64e-3, 4.25)
    np.testing.assert_allclose(ship.gamma, SHIP["gamma"], atol=0.03)
    config = {
        "ship": dict(mesh=str(root / "data/dtc/DTC-scaled.stl.gz"), mesh_scale=list(C11_FROM_DTC.mesh_scale),
                     lpp_m=262.0, draught_m=11.5, gm_m=1.965, lackenby_cb=0.562, roll_period_s=25.1,
                     beta1=3.64e-3, beta3=4.25),
        "sea_states": [dict(kind="ittc", hs=5.0, t01=9.99)],
        "analysis": dict(realisations=1, duration_s=60.0, closure=2, thresholds_deg=[10.0]),
    }
    theirs = pararoll.assess(config)["ship"]
    assert theirs["gamma"] == ship.gamma and theirs["rho"] == ship.rho and theirs["gm_m"] == ship.gm_m
    with pytest.raises(ValueError, match="roll_period_s"):
        pararoll.RollShip.from_hull(c11_hull, float("nan"), 3.64e-3, 4.25)


def test_bad_hull_input_raises():
    with pytest.raises(OSError):
        pararoll.LoadedHull(offsets=pathlib.Path("/nonexistent.csv"), lpp_m=100.0, draught_m=4.0, kg_m=6.0)
    with pytest.raises(ValueError):
        pararoll.LoadedHull(lpp_m=100.0, draught_m=4.0, kg_m=6.0)


def test_roll_ensemble_is_a_function_of_the_seed(p2_filter):
    ship = pararoll.RollShip(**SHIP)
    a = pararoll.roll_ensemble(ship, p2_filter, realisations=4, duration_s=300.0, seed=5, thresholds_deg=[5.0])
    b = pararoll.roll_ensemble(ship, p2_filter, realisations=4, duration_s=300.0, seed=5, thresholds_deg=[5.0])
    c = pararoll.roll_ensemble(ship, p2_filter, realisations=4, duration_s=300.0, seed=6, thresholds_deg=[5.0])
    assert np.array_equal(a["raw_roll_moments"], b["raw_roll_moments"])
    assert not np.array_equal(a["raw_roll_moments"], c["raw_roll_moments"])
    width = a["histogram_deg"][1] - a["histogram_deg"][0]
    assert a["histogram_density_per_deg"].sum() * width == pytest.approx(1.0, abs=1e-9)
    assert a["exposure_h"] == pytest.approx(4 * 300.0 / 3600.0)


def test_superposition_ensemble_is_a_function_of_the_seed_with_roll_ensembles_keys(p2_filter):
    ship = pararoll.RollShip(**SHIP)
    wave = pararoll.Spectrum.ittc(5.0, 9.99).effective_wave(262.0).encounter(0.0)
    run = lambda seed: pararoll.roll_superposition_ensemble(
        ship, wave, components=200, realisations=5, duration_s=300.0, seed=seed, thresholds_deg=[5.0])
    a, b, c = run(5), run(5), run(6)
    assert np.array_equal(a["raw_roll_moments"], b["raw_roll_moments"])
    assert not np.array_equal(a["raw_roll_moments"], c["raw_roll_moments"])
    sde = pararoll.roll_ensemble(ship, p2_filter, realisations=2, duration_s=60.0)
    assert set(a) == set(sde)
    width = a["histogram_deg"][1] - a["histogram_deg"][0]
    assert a["histogram_density_per_deg"].sum() * width == pytest.approx(1.0, abs=1e-9)
    assert a["exposure_h"] == pytest.approx(5 * 300.0 / 3600.0)
    assert len(a["max_abs_roll_deg"]) == 5
    with pytest.raises(ValueError, match="component"):
        pararoll.roll_superposition_ensemble(ship, wave, components=0)
    with pytest.raises(ValueError, match="dt_s"):
        pararoll.roll_superposition_ensemble(ship, wave, dt_s=-1.0)


def test_roll_ensemble_refuses_work_beyond_its_budget(p2_filter):
    ship = pararoll.RollShip(**SHIP)
    with pytest.raises(ValueError, match="path-steps"):
        pararoll.roll_ensemble(ship, p2_filter, realisations=1000, duration_s=1e9)


def test_closure_sees_parametric_roll(p2_filter):
    ship = pararoll.RollShip(**SHIP)
    k3 = pararoll.closure_steady_state(ship, p2_filter, 3)
    assert k3["stable_root"] and k3["e_x1_sq_rad2"] > 1e-3
    assert k3["equations"] == 164
    assert k3["moments"]["E[X1^2]"] == k3["e_x1_sq_rad2"]


def test_risk_closed_forms():
    assert pararoll.probability_of_exceedance(0.01, 100.0) == pytest.approx(1 - math.exp(-1.0))
    r = pararoll.rate_from_counts(0, 10.0)
    assert r["lower_per_h"] == 0.0
    assert r["upper_per_h"] == pytest.approx(-math.log(0.025) / 10.0, rel=1e-9)
    w = pararoll.rate_from_waiting_times(np.array([2.0, 3.0, 5.0]), [True, False, True])
    assert w["rate_per_h"] == pytest.approx(2.0 / 10.0)
    with pytest.raises(ValueError):
        pararoll.probability_of_exceedance(-1.0, 1.0)
    with pytest.raises(ValueError):
        pararoll.fit_extremes(np.ones(5))


def test_gaussian_moments_fit_a_gaussian_pdf():
    s2 = 0.01
    raw = [0.0, s2, 0.0, 3 * s2**2, 0.0, 15 * s2**3]
    fit = pararoll.fit_roll_pdf(raw, family=1, x=np.array([0.1]))
    gaussian_tail = math.erfc(0.1 / math.sqrt(2 * s2))
    assert fit["exceedance"][0] == pytest.approx(gaussian_tail, rel=0.05)


SMALL_ASSESSMENT = """
[ship]
lpp_m = 262.0
gm_m = 1.965
gamma = [1.0, 0.961, -1.625, 0.367, 0.0202]
rho = [0.610, 0.031, -0.0030, -0.00013]
roll_period_s = 25.1
beta1 = 3.64e-3
beta3 = 4.25

[[sea_states]]
kind = "ittc"
hs = 5.0
t01 = 9.99

[analysis]
closure = 3
realisations = 2
duration_s = 300.0
thresholds_deg = [5.0, 10.0]
seed = 3
"""


def test_assess_equals_the_cli(cli, tmp_path):
    config = tmp_path / "small.toml"
    config.write_text(SMALL_ASSESSMENT)
    ours = pararoll.assess(SMALL_ASSESSMENT)
    theirs = cli("assess", "--config", str(config))
    for r in (ours, theirs):
        for timing in ("elapsed_s", "monte_carlo_s"):
            r.pop(timing)
    assert ours == theirs
    assert ours["sea_states"][0]["closure"]["stable_root"]


def test_assess_from_a_dict_and_bad_fields(root):
    config = {
        "ship": dict(lpp_m=262.0, gm_m=1.965, roll_period_s=25.1, beta1=3.64e-3, beta3=4.25,
                     gamma=SHIP["gamma"], rho=SHIP["rho"]),
        "sea_states": [dict(kind="ittc", hs=5.0, t01=9.99)],
        "analysis": dict(realisations=2, duration_s=120.0, closure=2, thresholds_deg=[10.0]),
    }
    result = pararoll.assess(config)
    assert result["sea_states"][0]["closure"]["order"] == 2
    config["sea_states"][0]["hs"] = -1.0
    with pytest.raises(ValueError, match=r"sea_states\[0\]\.hs"):
        pararoll.assess(config)
    with pytest.raises(TypeError, match="config: allowed TOML text"):
        pararoll.assess(42)


def _small_config():
    return {
        "ship": dict(lpp_m=262.0, gm_m=1.965, roll_period_s=25.1, beta1=3.64e-3, beta3=4.25,
                     gamma=SHIP["gamma"], rho=SHIP["rho"]),
        "sea_states": [dict(kind="ittc", hs=5.0, t01=9.99) for _ in range(3)],
        "analysis": dict(realisations=2, duration_s=120.0, closure=2, thresholds_deg=[10.0]),
    }


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda c: c["sea_states"][2].update(hs="x"), r"^invalid assessment: sea_states\[2\]\.hs: invalid type: string \"x\", expected f64$"),
        (lambda c: c["sea_states"][2].update(hs=float("nan")), r"^sea_states\[2\]\.hs = NaN: allowed finite numbers only$"),
        (lambda c: c["sea_states"][2].update(hs=-1.0), r"^sea_states\[2\]\.hs = -1: allowed"),
        (lambda c: c["sea_states"][1].update(foo=1.0), r"^invalid assessment: sea_states\[1\]\.foo: unknown field `foo`"),
        (lambda c: c["ship"].pop("roll_period_s"), r"^invalid assessment: ship: missing field `roll_period_s`$"),
        (lambda c: c["analysis"].update(closure=2.5), r"^invalid assessment: analysis\.closure: invalid type: floating point `2\.5`"),
        (lambda c: c["ship"].update(gamma="abc"), r"^invalid assessment: ship\.gamma: invalid type: string"),
        (lambda c: c.update(bogus={}), r"^invalid assessment: bogus: unknown field `bogus`"),
    ],
    ids=["type", "nan", "range", "unknown", "missing", "int", "sequence", "table"],
)
def test_assess_dict_errors_name_the_key_path(change, message):
    config = _small_config()
    change(config)
    with pytest.raises(ValueError, match=message) as error:
        pararoll.assess(config)
    assert "line 1" not in str(error.value) and "column" not in str(error.value)


def test_assess_dict_takes_numpy_values_and_refuses_others():
    config = _small_config()
    config["sea_states"] = config["sea_states"][:1]
    config["ship"]["rho"] = np.array(SHIP["rho"])
    config["analysis"]["thresholds_deg"] = (np.float32(10.0),)
    config["analysis"]["realisations"] = np.int64(2)
    assert pararoll.assess(config)["ship"]["rho"] == SHIP["rho"]
    config["ship"]["rho"] = object()
    with pytest.raises(TypeError, match=r"^ship\.rho: a value of type object is not allowed"):
        pararoll.assess(config)
    config["ship"]["rho"] = None
    with pytest.raises(ValueError, match=r"^ship\.rho: None is not a value"):
        pararoll.assess(config)
