"""The public face: ``import hoverlta as hl``, its lazy names, and the documented examples."""

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import hoverlta as hl

DOC = Path(__file__).resolve().parents[1] / "docs" / "python-api.md"


def test_every_public_name_resolves_to_its_definition():
    assert sorted(hl.__all__) == sorted([*hl._PUBLIC, "__version__"])
    for name in hl.__all__:
        obj = getattr(hl, name)
        if name != "__version__":
            assert getattr(obj, "__name__", name) == name, name
    assert set(hl.__all__) <= set(dir(hl))
    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        hl.nonexistent  # noqa: B018


def test_import_hoverlta_is_light():
    """``import hoverlta`` loads none of the analysis stack (names load on first use)."""
    code = (
        "import sys, hoverlta; heavy = [m for m in ('numpy', 'scipy', 'matplotlib', 'pint', "
        "'pyarrow', 'control', 'hoverlta.analysis') if m in sys.modules]; print(heavy)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_package_ships_type_information():
    assert (Path(hl.__file__).parent / "py.typed").is_file()


def test_load_and_analyze_as_documented():
    v = hl.load_vehicle("trirotor", payload="10000 lbf")
    a = hl.analyze(v)
    assert isinstance(a, hl.HoverAnalysis) and isinstance(v, hl.Vehicle)
    assert v.payload_mass == pytest.approx(10000 * 4.4482216152605 / 9.80665, rel=1e-9)


def test_exported_models_have_distinct_names():
    a = hl.analyze(hl.load_vehicle("trirotor"))
    names = {
        a.to_control(axis, model).name
        for axis in ("longitudinal", "lateral", "coupled")
        for model in ("paper", "coupled")
    }
    assert len(names) == 6
    assert a.to_control("coupled", "paper").name == "trirotor_paper_8state"
    assert a.to_control("coupled", "coupled").name == "trirotor_coupled_8state"
    with pytest.raises(ValueError, match="axis"):
        a.model_name("vertical")


def test_python_control_export_keeps_the_matrices_and_names():
    ct = pytest.importorskip("control")
    a = hl.analyze(hl.load_vehicle("quadrotor"))
    for axis in ("longitudinal", "lateral", "coupled"):
        for model in ("paper", "coupled"):
            sys_ = a.to_control(axis, model)
            A, B = a.state_space(axis, model)
            np.testing.assert_array_equal(sys_.A, A)
            np.testing.assert_array_equal(sys_.B, B)
            assert list(sys_.input_labels) == a.input_names
            # eigenvalues two ways: python-control's poles and numpy
            np.testing.assert_allclose(
                np.sort_complex(ct.poles(sys_)), np.sort_complex(np.linalg.eigvals(A)),
                atol=1e-12,
            )


def _python_blocks(text: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


@pytest.mark.parametrize("i", range(len(_python_blocks(DOC.read_text()))))
def test_documented_examples_run(i, capsys):
    """Every Python block of docs/python-api.md runs as written (the LQR example asserts a
    stable closed loop)."""
    pytest.importorskip("control")
    exec(compile(_python_blocks(DOC.read_text())[i], f"{DOC.name}[{i}]", "exec"), {})
