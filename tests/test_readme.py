"""The README's headless example runs, and the values quoted in its comments are what it gives."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"


def _example() -> str:
    return re.search(r"## Headless use\n\n```python\n(.*?)```", README.read_text(), re.S).group(1)


def test_headless_example_runs_and_matches_its_comments():
    namespace: dict = {}
    exec(compile(_example(), str(README), "exec"), namespace)  # noqa: S102 - our own README
    r, p, b = namespace["r"], namespace["p"], namespace["b"]
    # numbers quoted in the README's comments (rounded there to 6 digits). This test keeps the
    # README in step with the code; the values themselves are checked against the independent
    # mpmath reference in test_lambda_critical.py, test_plane_shear.py and test_poiseuille.py.
    assert r.regime == "localized"
    assert r.Lambda_critical == pytest.approx(2.19629, abs=5e-6)
    assert r.y_c == pytest.approx(0.890186, abs=5e-7)
    assert r.shear_stress == pytest.approx(0.390250, abs=5e-7)
    assert p.u_max == pytest.approx(0.217705, abs=5e-7)
    assert p.plug_half_width == pytest.approx(0.381863, abs=5e-7)
    assert b.u_max == pytest.approx(0.148844, abs=5e-7)
