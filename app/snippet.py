r""""Copy as Python": the :mod:`muI_core` code that reproduces the explorer's current state.

:func:`python_snippet` writes a self-contained script: the rheology with all its fields,
the configuration's solver of the page's model (``Configuration.solver(kind)``: local
μ(I), or the nonlocal NGF solver with its amplitude ``A`` and ``form``) called with every
dimensionless number by keyword (``repr`` of each float, so the values round-trip
exactly; in the nonlocal model after the local reference ``local``, which the page solves
first), the grid size ``n`` the page uses, and
``print`` lines for the regime and every scalar the result carries. Everything comes from
the configuration's entry in :data:`muI_core.CONFIGURATIONS` (its solver and its numbers),
so a new configuration needs nothing here. In SI mode the script also lists the SI inputs
the page converted to these numbers. No Panel here; :mod:`app.snippet_panel` shows the text.

Examples
--------
>>> from app.state import ExplorerState
>>> code = python_snippet(ExplorerState())
>>> print(code.splitlines()[1])
from muI_core import Rheology, plane_shear
>>> namespace = {}
>>> exec(code, namespace)  # doctest: +ELLIPSIS
regime: localized
shear_stress = ...
"""

from __future__ import annotations

import dataclasses

import muI_core as core
from app.state import PROFILE_POINTS, ExplorerState

__all__ = ["python_snippet", "headline_scalars"]


def headline_scalars(result) -> tuple[str, ...]:
    """Names of the float fields of a result that are outputs (not its input numbers)."""
    inputs = {"Lambda", "alpha", "epsilon", "beta", "theta", "A"}
    return tuple(f.name for f in dataclasses.fields(result)
                 if f.name not in inputs and isinstance(getattr(result, f.name), float))


def _rheology_line(state: ExplorerState) -> str:
    r = state.rheology
    return (f"rheology = Rheology(mu_s={r.mu_s!r}, mu_2={r.mu_2!r}, I0={r.I0!r}, "
            f"phi_max={r.phi_max!r}, zeta={r.zeta!r}, law={r.law!r})")


def python_snippet(state: ExplorerState) -> str:
    """The muI_core script that reproduces ``state`` and prints what its result holds.

    Parameters
    ----------
    state : ExplorerState
        Any state the explorer can be in (an invalid rheology or a state without a
        steady solution gives a script that prints the library's error).

    Returns
    -------
    str
        Python source; it needs only ``muI_core``.
    """
    entry = core.CONFIGURATIONS[state.configuration]
    kind = state.model if entry.solver(state.model) is not None else "local"
    solver = entry.solver(kind).__name__
    numbers = ", ".join(f"{q.name}={getattr(state.numbers, q.name)!r}"
                        for q in entry.inputs(kind))
    if kind == "nonlocal":
        numbers += f", form={state.form!r}"
    body = [_rheology_line(state)]
    if state.units == "si":
        si = ", ".join(f"{q.name} = {getattr(state.si, q.name)!r} {q.unit.strip('[-]')}".rstrip()
                       for q in entry.si_quantities if hasattr(state.si, q.name))
        body.append(f"# SI inputs of the page: {si}; the numbers below are what they give.")
    names = ["Rheology", solver]
    if kind != "local":
        # the page solves the local model first: its profile is the dashed reference
        local = entry.solve.__name__
        own = ", ".join(f"{q.name}={getattr(state.numbers, q.name)!r}" for q in entry.numbers)
        body.append(f"local = {local}({own}, rheology=rheology, n={PROFILE_POINTS})"
                    "  # the reference")
        names.insert(1, local)
    body.append(f"r = {solver}({numbers}, rheology=rheology, n={PROFILE_POINTS})")
    body.append('print(f"regime: {r.regime}")')
    solution = state.solve()
    result = solution.result if kind == "local" else solution.nonlocal_result
    if result is not None:
        body += [f'print(f"{name} = {{r.{name}:.10g}}")' for name in headline_scalars(result)]
    if result is None:
        # No steady state here (or an invalid rheology): the script prints the library's error.
        names.insert(0, "MuIError")
        body = ["try:", *("    " + line for line in body), "except MuIError as err:",
                '    print(f"no result: {err}")']
    head = ["# The μ(I) explorer's current state, reproduced with muI_core (numpy and scipy only).",
            f"from muI_core import {', '.join(names)}", ""]
    return "\n".join([*head, *body]) + "\n"
