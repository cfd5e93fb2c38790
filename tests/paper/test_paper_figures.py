"""The figure command writes every figure as non-trivial HTML (and PNG in Chromium)."""

from __future__ import annotations

import struct
from pathlib import Path

import pytest
from bokeh.model import Model

from paper import figures

NAMES = [s.name for s in figures.FIGURES]
# every figure of the paper's results (Figs. 2-6, 8-11) plus the new scaling figure
EXPECTED = {"plane_shear_profiles", "lambda_c_vs_alpha", "lambda_c_vs_inv_epsilon",
            "lambda_c_map", "relative_error_map", "poiseuille_profiles", "poiseuille_umax",
            "plug_half_width", "packing_fraction", "scaling_collapse"}


@pytest.fixture(scope="module")
def html_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("figures")
    assert figures.main(["--out", str(out), "--no-png"]) == 0
    return out


def test_all_paper_figures_present():
    assert set(NAMES) == EXPECTED


@pytest.mark.parametrize("name", NAMES)
def test_html_written(html_dir, name):
    html = (html_dir / f"{name}.html").read_text(encoding="utf-8")
    assert len(html) > 500_000  # BokehJS is inlined: works offline
    assert "cdn.bokeh.org" not in html
    assert '"name":"Figure"' in html
    spec = next(s for s in figures.FIGURES if s.name == name)
    assert spec.paper_ref in html


def test_index(html_dir):
    index = (html_dir / "index.html").read_text(encoding="utf-8")
    for name in NAMES:
        assert f"{name}.html" in index


def test_build_all_returns_fresh_models():
    a = figures.build_all()
    b = figures.build_all(caption=False)
    assert list(a) == NAMES and list(b) == NAMES
    for name in NAMES:
        assert isinstance(a[name], Model) and isinstance(b[name], Model)
        assert a[name] is not b[name]


def test_unknown_figure_rejected(tmp_path):
    with pytest.raises(ValueError, match="unknown figure"):
        figures.write_all(tmp_path, png=False, only=["nope"])


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


@pytest.mark.browser
def test_png_rendered(html_dir):
    from PIL import Image

    from paper._render import render_pngs

    pngs = render_pngs([html_dir / f"{n}.html" for n in NAMES])
    assert [p.stem for p in pngs] == NAMES
    for p in pngs:
        w, h = _png_size(p)
        assert w >= 400 and h >= 300, (p.name, w, h)
        assert p.stat().st_size > 20_000, p.name
        with Image.open(p) as im:
            colours = im.convert("RGB").resize((200, 150)).getcolors(maxcolors=100_000)
        assert colours is not None and len(colours) > 50, p.name  # not a blank page
