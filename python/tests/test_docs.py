"""help() reads right: numpydoc Parameters/Returns sections on every public function, method
and class, real defaults in the signatures (no Ellipsis), and a repr for every class."""

import inspect

import numpy as np
import pytest

import pararoll

CLASSES = [pararoll.Spectrum, pararoll.Filter, pararoll.LoadedHull, pararoll.MeshPreset, pararoll.RollShip]
FUNCTIONS = [getattr(pararoll, n) for n in pararoll.__all__ if inspect.isbuiltin(getattr(pararoll, n))]


def _methods(cls):
    for name, member in vars(cls).items():
        if name.startswith("_"):
            continue
        member = getattr(cls, name)
        if callable(member):
            yield f"{cls.__name__}.{name}", member


CALLABLES = [(f.__name__, f) for f in FUNCTIONS] + [m for c in CLASSES for m in _methods(c)]


def test_every_public_function_is_listed():
    assert len(FUNCTIONS) == 10
    assert {c.__name__ for c in CLASSES} <= set(pararoll.__all__)


@pytest.mark.parametrize("name, obj", CALLABLES, ids=[n for n, _ in CALLABLES])
def test_numpydoc_sections_and_real_defaults(name, obj):
    doc = inspect.getdoc(obj) or ""
    sig = inspect.signature(obj)
    params = [p for p in sig.parameters if p not in ("self", "cls")]
    if params:
        assert "Parameters\n----------" in doc, name
        for p in params:
            assert f"{p} :" in doc, f"{name}: parameter {p} undocumented"
    assert "Returns\n-------" in doc, name
    for p in sig.parameters.values():
        assert p.default is not Ellipsis, f"{name}: {p.name} shows ... as its default"
    assert "..." not in str(sig), (name, str(sig))


@pytest.mark.parametrize("cls", [c for c in CLASSES if c is not pararoll.Spectrum and c is not pararoll.MeshPreset])
def test_constructors_document_their_parameters(cls):
    doc = inspect.getdoc(cls)
    sig = inspect.signature(cls)
    assert "Parameters\n----------" in doc
    for p in sig.parameters:
        assert f"{p} :" in doc, f"{cls.__name__}: {p} undocumented"
    assert all(p.default is not Ellipsis for p in sig.parameters.values())


def test_help_has_no_ellipsis_defaults():
    import pydoc

    for obj in [*CLASSES, *FUNCTIONS]:
        text = pydoc.render_doc(obj, renderer=pydoc.plaintext)
        assert "=..." not in text and "Ellipsis" not in text, obj


def test_every_class_has_a_repr(tmp_path):
    spectrum = pararoll.Spectrum.ittc(5.0, 9.99).effective_wave(262.0)
    filt = pararoll.Filter([1.0, 2.0], 1.0)
    rows = ["x_m,z_m,half_breadth_m"] + [f"{10.0 * i},{z},10" for i in range(11) for z in (0, 10)]
    (tmp_path / "box.csv").write_text("\n".join(rows) + "\n")
    hull = pararoll.LoadedHull(offsets=tmp_path / "box.csv", lpp_m=100.0, draught_m=4.0, kg_m=6.0)
    ship = pararoll.RollShip(lpp_m=262.0, gm_m=2.0, roll_period_s=25.0, beta1_per_s=0.0,
                             beta3_s_per_rad2=0.0, gamma=np.array([1.0, 0, 0, 0, 0]), rho=[0.5])
    for obj, starts in [
        (spectrum, "Spectrum(effective wave of ITTC"),
        (filt, "Filter(alpha=[1.0, 2.0]"),
        (hull, 'LoadedHull(kind="sections"'),
        (pararoll.DTC, 'MeshPreset(name="DTC"'),
        (ship, "RollShip(lpp_m=262"),
    ]:
        assert repr(obj).startswith(starts), repr(obj)
        assert "object at 0x" not in repr(obj)
    assert "box.csv" in repr(hull) and "gm_m=" in repr(hull)
