"""Spectra, transforms and synthesis through the bindings: closed forms, the CLI's numbers,
MHKiT's where it is installed, seeds and bad input."""

import importlib
import importlib.util
import math
import sys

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


def mhkit_wave_resource():
    """``mhkit.wave.resource``, or a skip that says why not: MHKiT absent, or installed without
    the optional dependencies of ``mhkit.wave`` (``pip install "mhkit[wave]"``), with the
    import error."""
    if importlib.util.find_spec("mhkit") is None:
        pytest.skip('mhkit is not installed (optional: pip install "mhkit[wave]")')
    try:
        return importlib.import_module("mhkit.wave.resource")
    except Exception as e:  # noqa: BLE001 - whatever mhkit.wave raises is the reason
        pytest.skip(
            "mhkit is installed but mhkit.wave fails to import (install mhkit[wave]): "
            f"{type(e).__name__}: {e}"
        )


def test_mhkit_agrees_where_installed():
    mhkit = mhkit_wave_resource()
    f = np.linspace(0.02, 0.5, 200)
    hs, tp = 3.0, 9.0
    ours_pm = pararoll.Spectrum.pierson_moskowitz(hs, tp).density_hz(f)
    theirs_pm = np.asarray(mhkit.pierson_moskowitz_spectrum(f, tp, hs)).ravel()
    np.testing.assert_allclose(ours_pm, theirs_pm, rtol=1e-6, atol=1e-12)
    ours_j = pararoll.Spectrum.jonswap(hs, tp, gamma=3.3).density_hz(f)
    theirs_j = np.asarray(mhkit.jonswap_spectrum(f, tp, hs, gamma=3.3)).ravel()
    np.testing.assert_allclose(ours_j, theirs_j, rtol=1e-6, atol=1e-12)
    # MHKiT's own S(f) (a pandas object) goes straight in.
    back = pararoll.Spectrum.from_hz(f, mhkit.jonswap_spectrum(f, tp, hs, gamma=3.3))
    np.testing.assert_allclose(back.density_hz(f[1:-1]), ours_j[1:-1], rtol=1e-6, atol=1e-12)


def _without_real_mhkit(monkeypatch, tmp_path, wave_init):
    for name in [m for m in sys.modules if m == "mhkit" or m.startswith("mhkit.")]:
        monkeypatch.delitem(sys.modules, name)
    package = tmp_path / "mhkit"
    (package / "wave").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "wave" / "__init__.py").write_text(wave_init)
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()


def test_mhkit_skip_names_a_broken_mhkit_wave(monkeypatch, tmp_path):
    _without_real_mhkit(monkeypatch, tmp_path, "import netCDF4_not_here\n")
    with pytest.raises(pytest.skip.Exception) as skipped:
        mhkit_wave_resource()
    reason = str(skipped.value)
    assert "installed but mhkit.wave fails to import (install mhkit[wave])" in reason
    assert "netCDF4_not_here" in reason
    for name in [m for m in sys.modules if m == "mhkit" or m.startswith("mhkit.")]:
        del sys.modules[name]


def test_mhkit_skip_names_a_missing_mhkit(monkeypatch):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "mhkit" else real(name, *a))
    with pytest.raises(pytest.skip.Exception, match=r"mhkit is not installed \(optional: pip install \"mhkit\[wave\]\"\)"):
        mhkit_wave_resource()


def test_jonswap_gamma_differs_from_mhkits_default_by_43_percent_at_hs5_tp10():
    # MHKiT's jonswap_spectrum without gamma: DNV-RP-C205's γ = exp(5.75 − 1.15 Tp/√Hs) for
    # 3.6 < Tp/√Hs ≤ 5 (docs/python.md quotes the figure).
    hs, tp = 5.0, 10.0
    gamma_mhkit = math.exp(5.75 - 1.15 * tp / math.sqrt(hs))
    assert gamma_mhkit == pytest.approx(1.835, abs=1e-3)
    w = np.linspace(0.3, 1.5, 4001)
    ours = pararoll.Spectrum.jonswap(hs, tp).density(w)
    theirs = pararoll.Spectrum.jonswap(hs, tp, gamma=gamma_mhkit).density(w)
    assert ours.max() / theirs.max() == pytest.approx(1.43, abs=0.005)


def test_transforms_refuse_a_wrong_order_or_a_repeat():
    sea = pararoll.Spectrum.ittc(5.0, 9.99)
    right = sea.effective_wave(262.0).encounter(5.0)
    assert right.transforms == ["effective_wave(lpp_m=262, heading_deg=180)", "encounter(speed_m_s=5, heading_deg=180)"]
    with pytest.raises(ValueError, match="already an effective wave.*force=True"):
        sea.effective_wave(262.0).effective_wave(262.0)
    with pytest.raises(ValueError, match="already in encounter frequency.*apply effective_wave first"):
        sea.encounter(5.0).effective_wave(262.0)
    with pytest.raises(ValueError, match="already in encounter frequency"):
        right.encounter(5.0)
    with pytest.raises(ValueError, match="already in encounter frequency"):
        right.effective_wave(262.0)
    # Asked for explicitly, the wrong order is computed, and is not the right answer.
    wrong = sea.encounter(5.0).effective_wave(262.0, force=True)
    assert wrong.transforms[-1] == "effective_wave(lpp_m=262, heading_deg=180)"
    assert abs(wrong.variance_m2() / right.variance_m2() - 1.0) > 0.2
    twice = sea.effective_wave(262.0).effective_wave(262.0, force=True)
    assert twice.variance_m2() < sea.effective_wave(262.0).variance_m2()
    assert sea.transforms == []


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
