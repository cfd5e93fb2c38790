r"""The nonlocal (NGF) solution in words: one sentence function per configuration.

Each function is the ``nonlocal_status`` of its entry in :data:`app.views.VIEWS`:
``status(nonlocal_result, local_result, numbers, rheology) -> app.status.Status``, whose
text is appended to the local status by :func:`app.solution.solve` (plain text, ``**bold**``
and ``<br>`` only, escaped by :func:`app.markup.status_html`). The numbers come from the
core results: the creep length (:attr:`muI_core.NonlocalPlaneShearResult.creep_length`),
the flow threshold :math:`\beta_c(\Lambda)` (:func:`muI_core.nonlocal_flow_threshold`) and
:math:`h_{stop}(\theta)` (:func:`muI_core.h_stop`); the model is that of Henann & Kamrin
(2013, doi:10.1073/pnas.1219153110) and Kamrin & Henann (2015, doi:10.1039/c4sm01838a).

Examples
--------
>>> import muI_core as core
>>> nr = core.nonlocal_plane_shear(20.0, 0.158, 0.00736)
>>> r = core.plane_shear(20.0, 0.158, 0.00736)
>>> "creep length ℓ = 3.46 d" in plane_shear(nr, r, {"Lambda": 20.0}, core.GLASS_BEADS).text
True

In SI mode the view's ``nonlocal_si_status`` (:func:`plane_shear_si`, ...) adds the lengths
in millimetres (from the entry's ``to_si``, i.e. :func:`muI_core.nonlocal_plane_shear_si`,
and the state's grain diameter ``d``):

>>> si = core.nonlocal_plane_shear_si(nr, U0=0.1, H=0.01, P0=1e3)
>>> plane_shear_si(nr, si, {"d": 0.5e-3})
'<br>SI (NGF): creep length ℓ = 1.73 mm (d = 0.5 mm).'
"""

from __future__ import annotations

import math

import muI_core as core
from app.status import Status, fmt

__all__ = ["model_line", "generic", "plane_shear", "poiseuille", "inclined_plane",
           "plane_shear_si", "poiseuille_si", "inclined_plane_si", "no_si"]


def model_line(result, rheology: core.Rheology) -> tuple[str, str]:
    """The head of every nonlocal status (the model, its form and A) and the note on its law."""
    b = (rheology.mu_2 - rheology.mu_s) / rheology.I0
    text = f"<br>**Nonlocal (NGF, {result.form}, A = {fmt(result.A)})**: "
    law = ("" if rheology.law == "linear" else
           f" NGF uses the linearised law μs + b I (b = {fmt(b, 4)}): compare with Law = "
           "linearised.")
    return text, law


def generic(result, local, numbers: dict, rheology) -> Status:
    """Any configuration: its regime (the default of ``ConfigurationView.nonlocal_status``)."""
    head, law = model_line(result, rheology)
    return Status(f"{head}{result.regime}.{law}")


def plane_shear(result: core.NonlocalPlaneShearResult, local, numbers: dict,
                rheology) -> Status:
    """The creeping bed below the local yield point and its e-folding length in grains."""
    head, law = model_line(result, rheology)
    text = f"{head}τ/P0 = {result.shear_stress:.4g} (local {local.shear_stress:.4g}). "
    if result.regime == "localized" and result.creep_length > 0.0:
        text += (f"The bed below y_c = {result.y_c:.3f} creeps (not static): u decays by a "
                 f"factor e every creep length ℓ = {fmt(result.creep_length)} d, to "
                 f"u* = {fmt(result.u[1], 2)} next to the fixed plate (log view).")
    elif result.regime == "localized":
        text += f"μ < μs below y_c = {result.y_c:.3f}, too thin a bed to measure a creep length."
    else:
        text += "μ > μs across the whole gap: no creeping bed."
    return Status(text + law)


def poiseuille(result: core.NonlocalPoiseuilleResult, local, numbers: dict,
               rheology) -> Status:
    """The creeping plug, or a channel that NGF holds at rest: β against β_c(Λ)."""
    head, law = model_line(result, rheology)
    beta, beta_c = numbers["beta"], result.flow_threshold
    beta_local = math.sqrt(2.0 * rheology.mu_s)
    threshold = (f"flow threshold β_c(Λ = {fmt(numbers['Lambda'])}) = {fmt(beta_c, 4)}, local "
                 f"√(2μs) = {fmt(beta_local, 4)}")
    if result.regime == "static":
        words = (f"β = {fmt(beta, 4)} ≤ β_c = {fmt(beta_c, 4)}: the NGF channel is static "
                 f"(u ≡ 0)" + (", although local μ(I) flows" if local.regime != "static"
                               else ""))
        return Status(f"{head}{words}; {threshold} (β view).{law}", words + ".", "warning")
    creep = result.regions()["creep"]
    text = f"{head}u*_max = {result.u_max:.4g} (local {local.u_max:.4g}); "
    if creep.any():
        text += (f"the plug creeps (no rigid plug): |du*/dy*| ≤ "
                 f"{fmt(float(abs(result.gamma_dot[creep]).max()), 2)} there (log view); ")
    return Status(f"{text}{threshold} (β view).{law}")


def inclined_plane(result: core.NonlocalInclineResult, local, numbers: dict,
                   rheology) -> Status:
    """h_stop(θ) of NGF beside Pouliquen's, and whether this layer flows."""
    head, law = model_line(result, rheology)
    theta, Lambda, hs = numbers["theta"], numbers["Lambda"], result.h_stop
    rule = core.POULIQUEN_GLASS_BEADS
    measured = (f", Pouliquen's measured {fmt(core.pouliquen_h_stop(theta, rule) / rule.d)} d"
                if rule.theta_1 < theta < rule.theta_2 else "")
    if math.isinf(hs):
        where = f"θ ≤ θs: no layer flows (h_stop = ∞{measured})"
    else:
        where = f"h_stop(θ) = {fmt(hs)} d{measured}"
    if result.regime == "static":
        words = (f"the layer, Λ = {fmt(Lambda)} d, is at rest: {where}"
                 + (", although local μ(I) lets it flow" if local.regime == "flowing" else ""))
        return Status(f"{head}{words} (flow-rule view).{law}", words[0].upper() + words[1:]
                      + ".", "warning")
    ratio = f", h/h_stop = {fmt(Lambda / hs)}" if hs > 0.0 else ""
    return Status(f"{head}flowing, Fr = {result.froude:.4g} (local {local.froude:.4g}); "
                  f"{where}{ratio} (flow-rule view).{law}")


# ---------------------------------------------------------------------------------- SI mode
def _mm(x_m: float) -> str:
    return f"{fmt(x_m * 1e3)} mm"


def plane_shear_si(result, si: dict, inputs: dict) -> str:
    """The creep length ℓ [mm] of the nonlocal plane shear (``si``: its ``to_si``), or ""."""
    if not si["creep_length"] > 0.0:
        return ""
    return f"<br>SI (NGF): creep length ℓ = {_mm(si['creep_length'])} (d = {_mm(inputs['d'])})."


def poiseuille_si(result, si: dict, inputs: dict) -> str:
    """The channel's threshold gradient |K| [Pa/m] beside the state's K."""
    return (f"<br>SI (NGF): the channel flows for |K| > {fmt(-si['K_threshold'], 4)} Pa/m "
            f"(here {fmt(-inputs['K'], 4)} Pa/m).")


def inclined_plane_si(result, si: dict, inputs: dict) -> str:
    """h_stop [mm] = h_stop/d [-] times the grain diameter d [m], or "" where none exists."""
    if math.isinf(result.h_stop):
        return ""
    return (f"<br>SI (NGF): h_stop = {_mm(result.h_stop * inputs['d'])} for d = "
            f"{_mm(inputs['d'])} (layer h = {_mm(inputs['h'])}).")


def no_si(result, si: dict, inputs: dict) -> str:
    """No SI sentence: the default ``nonlocal_si_status`` of :class:`app.views.ConfigurationView`.

    Each ``*_si`` above is ``nonlocal_si_status(nonlocal_result, si_outputs, si_inputs) ->
    str`` (``<br>SI (NGF): ...``): ``si_outputs`` is the entry's ``to_si`` of the result,
    ``si_inputs`` the state's SI inputs.
    """
    return ""
