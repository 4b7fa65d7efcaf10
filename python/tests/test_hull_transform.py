"""Lackenby's form transformation through the bindings: LoadedHull.transformed and
MeshPreset.transformed_to reach their target Cb, and an unreachable Cb is a ValueError naming
``cb``."""

import pytest

import pararoll


@pytest.fixture(scope="module")
def c11_offsets(root):
    return pararoll.LoadedHull(offsets=root / "examples/c11_class_offsets.csv", lpp_m=262.0, draught_m=11.5, gm_m=1.965)


def test_transformed_reaches_the_target_cb_and_keeps_the_lcb(c11_offsets):
    hull, info = c11_offsets.transformed(0.60)
    p, before = hull.particulars(), c11_offsets.particulars()
    assert info["after"]["cb"] == pytest.approx(0.60, abs=1e-6)
    assert p["cb"] == pytest.approx(0.60, abs=1e-6)
    assert info["before"]["cb"] == pytest.approx(before["cb"], abs=1e-12)
    assert p["lcb_from_ap_m"] == pytest.approx(before["lcb_from_ap_m"], abs=1e-6)
    assert p["volume_m3"] / before["volume_m3"] == pytest.approx(0.60 / before["cb"], rel=1e-6)
    # Same draught, perpendiculars and KG; sections move along x only.
    assert (p["draught_m"], p["lpp_m"], hull.kind) == (11.5, 262.0, "sections")
    assert p["kg_m"] == pytest.approx(c11_offsets.particulars()["kg_m"], abs=1e-12)
    assert set(info["shift"]) == {"amidships_x_m", "aft", "fore"}
    assert info["shift"]["amidships_x_m"] == 131.0
    assert "Lackenby" in repr(hull)


def test_transformed_takes_an_lcb_and_a_gm(c11_offsets):
    hull, info = c11_offsets.transformed(0.62, lcb_from_ap_m=125.0, gm_m=2.5)
    p = hull.particulars()
    assert p["cb"] == pytest.approx(0.62, abs=1e-6)
    assert p["lcb_from_ap_m"] == pytest.approx(125.0, abs=1e-5)
    assert p["gm_m"] == pytest.approx(2.5, abs=1e-9)
    with pytest.raises(ValueError, match="kg_m, gm_m"):
        c11_offsets.transformed(0.62, kg_m=14.0, gm_m=2.5)


def test_an_unreachable_cb_is_a_value_error_naming_cb(c11_offsets):
    with pytest.raises(ValueError, match=r"`cb` = 0\.2 does not fit the hull: allowed \["):
        c11_offsets.transformed(0.2)
    with pytest.raises(ValueError, match="`cb`"):
        c11_offsets.transformed(1.5)
    with pytest.raises(ValueError, match="lcb_from_ap_m"):
        c11_offsets.transformed(0.6, lcb_from_ap_m=10.0)


def test_dtc_transformed_to_the_c11(root):
    mesh = root / "data/dtc/DTC-scaled.stl.gz"
    hull, shift = pararoll.DTC.transformed_to(mesh, 262.0, 40.0, 11.5, 0.562, 1.965)
    p = hull.particulars()
    assert hull.kind == "mesh"
    assert p["cb"] == pytest.approx(0.562, abs=1e-6)
    assert (p["lpp_m"], p["draught_m"]) == (262.0, 11.5)
    # Stretched by the published beam, 51 m; the mesh's waterline beam is 50.9998 m.
    assert p["beam_m"] == pytest.approx(40.0, rel=1e-5)
    assert p["gm_m"] == pytest.approx(1.965, abs=1e-9)
    # Both bodies finer (the DTC's Cb is 0.661), amidships of the DTC at 177.5 m.
    assert shift["amidships_x_m"] == 177.5
    assert shift["aft"]["b"] < 0 and shift["fore"]["b"] < 0
    with pytest.raises(ValueError, match="`cb`"):
        pararoll.DTC.transformed_to(mesh, 262.0, 40.0, 11.5, 0.2, 1.965)
