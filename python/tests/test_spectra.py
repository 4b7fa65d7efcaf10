"""Spectra, transforms and synthesis through the bindings: closed forms, the CLI's numbers,
MHKiT's where it is installed, seeds and bad input."""

import math

import numpy as np
import pytest

import pararoll


def test_version_is_the_crates():
    assert pararoll.__version__.count(".") == 2


def test_pm_has_its_closed_form_and_hs():
    hs, tp = 4.0, 10.0
    s = pararoll.Spectrum.pierson_moskowitz(hs, tp)
    wp = 2 * math.pi / tp
    w = np.linspace(0.2, 3.0, 50)
    closed = 5 / 16 * hs**2 * wp**4 / w**5 * np.exp(-1.25 * (wp / w) ** 4)
    np.testing.assert_allclose(s.density(w), closed, rtol=1e-12)
    assert s.moments()["hs_m"] == pytest.approx(hs, rel=1e-8)


def test_density_equals_the_cli(cli):
    rows = cli("spectrum", "--kind", "jonswap", "--hs", "4", "--tp", "10", "--gamma", "2.5", "--json")
    w = np.array([r["omega_rad_s"] for r in rows])
    expected = np.array([r["s_m2s_rad"] for r in rows])
    got = pararoll.Spectrum.jonswap(4.0, 10.0, gamma=2.5).density(w)
    assert np.array_equal(got, expected)


def test_hz_convention_keeps_the_variance():
    s = pararoll.Spectrum.jonswap(3.0, 8.0)
    f = np.linspace(0.01, 1.0, 4000)
    sf = s.density_hz(f)
    np.testing.assert_allclose(sf, 2 * np.pi * s.density(2 * np.pi * f), rtol=1e-15)
    back = pararoll.Spectrum.from_hz(f, sf)
    m0 = back.moments()["m0"]
    assert m0 == pytest.approx(s.moments()["m0"], rel=2e-3)


def test_mhkit_agrees_where_installed():
    mhkit = pytest.importorskip("mhkit.wave.resource", reason="MHKiT is not installed (optional)")
    f = np.linspace(0.02, 0.5, 200)
    hs, tp = 3.0, 9.0
    ours_pm = pararoll.Spectrum.pierson_moskowitz(hs, tp).density_hz(f)
    theirs_pm = np.asarray(mhkit.pierson_moskowitz_spectrum(f, tp, hs)).ravel()
    np.testing.assert_allclose(ours_pm, theirs_pm, rtol=1e-6, atol=1e-12)
    ours_j = pararoll.Spectrum.jonswap(hs, tp, gamma=3.3).density_hz(f)
    theirs_j = np.asarray(mhkit.jonswap_spectrum(f, tp, hs, gamma=3.3)).ravel()
    np.testing.assert_allclose(ours_j, theirs_j, rtol=1e-6, atol=1e-12)


def test_encounter_conserves_the_effective_variance():
    e = pararoll.Spectrum.ittc(5.0, 9.99).effective_wave(262.0)
    m0 = e.moments()["m0"]
    assert m0 == pytest.approx(e.variance_m2(), rel=1e-12)
    assert e.encounter(5.0).variance_m2() == pytest.approx(m0, rel=1e-6)


def test_synthesis_is_a_function_of_the_seed_and_has_the_variance():
    s = pararoll.Spectrum.ittc(5.0, 9.99)
    t1, a = s.synthesise(3600.0, 0.5, components=400, seed=3)
    _, b = s.synthesise(3600.0, 0.5, components=400, seed=3)
    _, c = s.synthesise(3600.0, 0.5, components=400, seed=4)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert t1[1] - t1[0] == 0.5 and len(t1) == 7201
    assert a.var() == pytest.approx(s.moments()["m0"], rel=0.1)


@pytest.mark.parametrize(
    "make",
    [
        lambda: pararoll.Spectrum.ittc(-1.0, 9.0),
        lambda: pararoll.Spectrum.pierson_moskowitz(4.0, float("nan")),
        lambda: pararoll.Spectrum.ittc(5.0, 9.99).effective_wave(0.0),
        lambda: pararoll.Spectrum.tabulated(np.array([1.0, 0.5]), np.array([0.1, 0.2])),
        lambda: pararoll.Spectrum.ittc(5.0, 9.99).synthesise(1e12, 1e-3),
    ],
)
def test_bad_input_raises_value_error(make):
    with pytest.raises(ValueError):
        make()
