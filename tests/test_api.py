"""The package's exports: each public module's ``__all__`` re-exported once, every name bound."""

from __future__ import annotations

import importlib

import pytest

import muI_core

MODULES = ["configurations", "errors", "flow_rules", "inclined_plane", "nonlocal_fluidity",
           "plane_shear", "poiseuille", "rheology", "transient", "units", "well_posedness"]


def test_every_export_is_listed_once_and_bound():
    assert len(muI_core.__all__) == len(set(muI_core.__all__))
    for name in muI_core.__all__:
        assert hasattr(muI_core, name), name


@pytest.mark.parametrize("module", MODULES)
def test_a_public_module_is_re_exported_whole(module):
    names = importlib.import_module(f"muI_core.{module}").__all__
    assert set(names) <= set(muI_core.__all__)


def test_critical_height_exports_its_solvers_and_the_fitted_constant():
    assert {"lambda_critical", "lambda_critical_approx", "LAMBDA_CRITICAL_FIT_A"} <= set(
        muI_core.__all__)
