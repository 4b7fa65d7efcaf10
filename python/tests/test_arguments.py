"""Array-like arguments, the errors that name them, NaN/inf/negative sizes refused as the
TOML and the CLI refuse them, and the work budgets checked before any work (issue #24, item 6).
pandas and xarray are optional: their cases skip without them."""

import math
import pathlib
import time

import numpy as np
import pytest

import pararoll

W = [0.3, 0.6, 0.9, 1.2]


@pytest.fixture(scope="module")
def sea():
    return pararoll.Spectrum.ittc(5.0, 9.99)


@pytest.fixture(scope="module")
def box(tmp_path_factory):
    rows = ["x_m,z_m,half_breadth_m"]
    for i in range(11):
        rows += [f"{10.0 * i},0,10", f"{10.0 * i},10,10"]
    path = tmp_path_factory.mktemp("hull") / "box.csv"
    path.write_text("\n".join(rows) + "\n")
    return pararoll.LoadedHull(offsets=path, lpp_m=100.0, draught_m=4.0, kg_m=6.0)


@pytest.mark.parametrize(
    "given",
    [
        W,
        tuple(W),
        np.array(W, dtype=np.float32),
        np.array(W)[::-1][::-1],
        np.array(W).reshape(-1, 1),
    ],
    ids=["list", "tuple", "float32", "view", "column"],
)
def test_array_likes_give_the_ndarray_result(sea, given):
    as_float64 = np.asarray(given, dtype=np.float64).ravel()
    assert np.array_equal(sea.density(given), sea.density(as_float64))
    np.testing.assert_allclose(sea.density(given), sea.density(np.array(W)), rtol=1e-5)


def test_ints_and_scalars_are_accepted(sea):
    assert np.array_equal(sea.density([1, 2]), sea.density(np.array([1.0, 2.0])))
    one = sea.density(1)
    assert one.shape == (1,) and one[0] == sea.density(np.array([1.0]))[0]
    assert sea.density(np.float32(0.5)).shape == (1,)


def test_pandas_series_index_and_one_column_frame():
    pd = pytest.importorskip("pandas")
    s = pararoll.Spectrum.jonswap(3.0, 8.0)
    f = np.linspace(0.02, 0.5, 50)
    expected = s.density_hz(f)
    assert np.array_equal(s.density_hz(pd.Index(f)), expected)
    assert np.array_equal(s.density_hz(pd.Series(f)), expected)
    # MHKiT's shape: S(f) as a one-column DataFrame indexed by frequency.
    frame = pd.DataFrame({"S": expected}, index=pd.Index(f, name="Frequency"))
    back = pararoll.Spectrum.from_hz(frame.index, frame)
    np.testing.assert_allclose(back.density_hz(f[1:-1]), expected[1:-1], rtol=1e-12)
    with pytest.raises(ValueError, match=r"s_m2_per_hz: expected a 1-D array of finite floats, got shape \(50, 2\)"):
        pararoll.Spectrum.from_hz(frame.index, pd.concat([frame, frame], axis=1))


def test_xarray_data_array():
    xr = pytest.importorskip("xarray")
    s = pararoll.Spectrum.ittc(5.0, 9.99)
    w = xr.DataArray(np.array(W), dims="omega")
    assert np.array_equal(s.density(w), s.density(np.array(W)))


def test_shape_errors_name_the_argument(sea):
    with pytest.raises(ValueError, match=r"^omega_rad_s: expected a 1-D array of finite floats, got shape \(2, 3\)$"):
        sea.density(np.ones((2, 3)))
    with pytest.raises(ValueError, match=r"^f_hz: .*could not convert string to float"):
        sea.density_hz(["a"])
    with pytest.raises(ValueError, match=r"^alpha: "):
        pararoll.Filter(np.ones((2, 2, 2)), 1.0)
    with pytest.raises(ValueError, match=r"^gamma: 4 values: allowed 5"):
        pararoll.RollShip(lpp_m=262.0, gm_m=2.0, roll_period_s=25.0, beta1_per_s=0.0,
                          beta3_s_per_rad2=0.0, gamma=[1, 0, 0, 0], rho=[0.5])


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), [0.5, float("-inf")]])
def test_non_finite_arrays_are_refused(sea, bad):
    with pytest.raises(ValueError, match=r"omega_rad_s(\[1\])? = (NaN|inf|-inf): expected finite floats"):
        sea.density(bad)


def test_gz_refuses_heels_out_of_range_and_negative_waves(box):
    with pytest.raises(ValueError, match=r"heel_deg\[0\] = 1e308: allowed \[-180, 180\] degrees"):
        box.gz_curve(1e308)
    with pytest.raises(ValueError, match="heel_deg"):
        box.gz_curve([float("nan")])
    with pytest.raises(ValueError, match="wave_height_m = -1.0"):
        box.gz_curve([5.0], wave_length_m=100.0, wave_height_m=-1.0)
    with pytest.raises(ValueError, match="wave_height_m = -2.0"):
        box.gm_in_wave(100.0, -2.0, [0.0])
    with pytest.raises(ValueError, match="wave_length_m = NaN"):
        box.gm_in_wave(float("nan"), 2.0, [0.0])
    with pytest.raises(ValueError, match="wave_length_m = 0.0"):
        box.delta_gm_curve([1.0], 0.0)
    # Scalars and lists work for the hull too.
    assert box.gz_curve(0)[0] == pytest.approx(0.0, abs=1e-12)
    assert box.gm_in_wave(100.0, 1.0, [0, 50]).shape == (2,)


def test_hull_curves_are_capped_before_any_work(box):
    assert pararoll.MAX_HULL_POINTS == 10_000
    t = time.perf_counter()
    with pytest.raises(ValueError, match=r"heel_deg: 1000000 values: allowed at most 10000"):
        box.gz_curve(np.zeros(1_000_000))
    with pytest.raises(ValueError, match=r"crest_x_m: 10001 values: allowed at most 10000"):
        box.gm_in_wave(100.0, 1.0, np.zeros(10_001))
    with pytest.raises(ValueError, match=r"elevation_m: 10001 values"):
        box.delta_gm_curve(np.zeros(10_001), 100.0)
    assert time.perf_counter() - t < 1.0


def test_other_arrays_are_capped(sea):
    big = np.broadcast_to(1.0, (pararoll.MAX_POINTS + 1,))
    with pytest.raises(ValueError, match=rf"omega_rad_s: {pararoll.MAX_POINTS + 1} values: allowed at most {pararoll.MAX_POINTS}"):
        sea.density(big)
    with pytest.raises(ValueError, match="components = 0"):
        sea.synthesise(10.0, 1.0, components=0)
    with pytest.raises(ValueError, match="samples × components"):
        sea.synthesise(1e5, 1e-2, components=1_000_000)


def test_scalars_refused_as_the_toml_refuses_them():
    with pytest.raises(ValueError, match="hs_m"):
        pararoll.Spectrum.jonswap(-3.0, 10.0)
    with pytest.raises(ValueError, match="speed_m_s"):
        pararoll.Spectrum.ittc(5.0, 9.99).encounter(float("nan"))
    with pytest.raises(ValueError, match="threshold = NaN"):
        pararoll.fit_extremes(np.arange(20.0), "gpd", float("nan"))
    with pytest.raises(ValueError, match=r"x\[0\] = NaN"):
        pararoll.fit_roll_pdf([0, 0.01, 0, 3e-4, 0, 1.5e-5], 1, [float("nan")])


def test_mesh_scale_takes_one_factor_or_three(root):
    mesh = root / "data/dtc/DTC-scaled.stl.gz"
    one = pararoll.LoadedHull(mesh=mesh, mesh_scale=59.407, lpp_m=355.0, draught_m=14.5, gm_m=5.0)
    three = pararoll.LoadedHull(mesh=mesh, mesh_scale=[59.407] * 3, lpp_m=355.0, draught_m=14.5, gm_m=5.0)
    assert one.particulars() == three.particulars()
    with pytest.raises(ValueError, match="mesh_scale: 2 values"):
        pararoll.LoadedHull(mesh=mesh, mesh_scale=[1.0, 2.0], lpp_m=355.0, draught_m=14.5, gm_m=5.0)
    with pytest.raises(ValueError, match="mesh_origin_m: 4 values"):
        pararoll.LoadedHull(mesh=mesh, mesh_origin_m=[0, 0, 0, 99], lpp_m=355.0, draught_m=14.5, gm_m=5.0)


def test_rate_from_counts_of_a_huge_count_returns_promptly():
    t = time.perf_counter()
    r = pararoll.rate_from_counts(2**64 - 1, 1.0)
    assert time.perf_counter() - t < 1.0
    assert r["lower_per_h"] < r["rate_per_h"] < r["upper_per_h"]
    assert r["events"] == 2**64 - 1
    with pytest.raises(OverflowError):
        pararoll.rate_from_counts(2**64, 1.0)


def test_waiting_times_take_array_likes():
    w = pararoll.rate_from_waiting_times((2.0, 3.0, 5.0), np.array([1, 0, 1]))
    assert w["rate_per_h"] == pytest.approx(0.2)
    with pytest.raises(ValueError, match="events: expected a 1-D array of booleans"):
        pararoll.rate_from_waiting_times([2.0, 3.0], [0.5, 1.0])
    with pytest.raises(ValueError, match="durations_h has 2 values and events 1"):
        pararoll.rate_from_waiting_times([2.0, 3.0], True)


def test_unreadable_path_is_still_os_error():
    with pytest.raises(OSError):
        pararoll.LoadedHull(offsets=pathlib.Path("/nonexistent.csv"), lpp_m=100.0, draught_m=4.0, kg_m=6.0)


def test_nan_defaults_are_not_accepted_anywhere_a_size_is_expected():
    nan = float("nan")
    ship = dict(lpp_m=262.0, gm_m=1.965, roll_period_s=25.1, beta1_per_s=3.64e-3, beta3_s_per_rad2=4.25,
                gamma=[0.922, 2.717, -4.768, 2.326, -0.390], rho=[0.507, 0.037])
    for key in ("lpp_m", "gm_m", "roll_period_s", "beta1_per_s"):
        with pytest.raises(ValueError, match=key):
            pararoll.RollShip(**{**ship, key: nan})
    with pytest.raises(ValueError, match=r"rho\[1\] = NaN"):
        pararoll.RollShip(**{**ship, "rho": [0.5, nan]})
    assert math.isfinite(pararoll.RollShip(**ship).omega0_rad_s)
