r"""The regime of a solved state in words: plain-text sentences, one function per concern.

Every function returns plain text (``**bold**`` and ``<br>`` line breaks are the only
markup, kept by :func:`app.markup.status_html`; everything else is escaped there). The
sentences of one configuration are its entry's functions in :data:`app.views.VIEWS`
(``status``, ``si_status``, ``no_steady_state``); the notes every configuration shares
(:func:`grains_note`, :func:`phi_note`, :func:`ill_posed_note`) are appended by
:func:`app.solution.solve`.

Examples
--------
>>> import muI_core as core
>>> print(ill_posed_note(core.inclined_plane(21.0, 20.0)))
<br>⚠ 100% of the flowing layer is ill-posed (red band; I < 0.0194 or I > 0.852): ...
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

import muI_core as core

__all__ = [
    "PHI_TOLERANCE",
    "PHI_CONTINUUM_MIN",
    "LAMBDA_CONTINUUM_MIN",
    "Status",
    "fmt",
    "length",
    "grains_note",
    "phi_note",
    "flag_phi",
    "ill_posed_note",
    "plane_shear",
    "plane_shear_si",
    "poiseuille",
    "poiseuille_si",
    "poiseuille_no_steady_state",
    "inclined_plane",
    "inclined_plane_si",
    "inclined_plane_no_steady_state",
]

#: Relative departure of the packing fraction from Phi_max beyond which the
#: paper's constant-Phi assumption (Sect. 2 and Fig. 10) is flagged.
PHI_TOLERANCE = 0.02

#: Packing fraction below which no dense granular packing exists (random loose
#: packing of spheres is ~0.55): the continuum mu(I) model stops applying there.
PHI_CONTINUUM_MIN = 0.5

#: A gap or flowing layer of this many grain diameters or fewer is no continuum.
LAMBDA_CONTINUUM_MIN = 1.0


@dataclasses.dataclass(frozen=True)
class Status:
    """The words of one solved state: the status line and an optional banner message."""

    text: str
    message: str = ""
    severity: str = "info"


def fmt(x: float, digits: int = 3) -> str:
    """Number with ``digits`` significant figures, ``∞`` for infinity."""
    if math.isinf(x):
        return "∞"
    return f"{x:.{digits}g}"


def length(x_m: float) -> str:
    """A length in metres written in a readable unit."""
    if abs(x_m) >= 1.0:
        return f"{x_m:.3g} m"
    if abs(x_m) >= 1e-2:
        return f"{x_m * 100:.3g} cm"
    return f"{x_m * 1000:.3g} mm"


# ------------------------------------------------------------------------- shared notes
def grains_note(Lambda: float, flowing_grains: float | None = None, what: str = "gap") -> str:
    """Flag a gap (layer), or a flowing layer, of a grain diameter or less (no continuum)."""
    if Lambda <= LAMBDA_CONTINUUM_MIN:
        return (f"<br>⚠ The {what} is Λ = {fmt(Lambda)} grain diameter(s): outside the "
                "continuum model, which needs many grains across the flow.")
    if flowing_grains is not None and flowing_grains <= LAMBDA_CONTINUUM_MIN:
        return (f"<br>⚠ The flowing layer is {fmt(flowing_grains)} grain diameter(s) "
                "thick: outside the continuum model, which needs many grains across it.")
    return ""


def flag_phi(phi: np.ndarray, phi_max: float) -> np.ndarray:
    """Φ where it departs from Φmax by more than :data:`PHI_TOLERANCE`, NaN elsewhere."""
    return np.where(np.abs(phi - phi_max) > PHI_TOLERANCE * phi_max, phi, np.nan)


def phi_note(y: np.ndarray, phi: np.ndarray, phi_max: float) -> str:
    """Flag a packing fraction far from Φmax (the paper's constant-Φ assumption)."""
    phi_min = float(np.min(phi))
    if phi_min < PHI_CONTINUUM_MIN:
        # A percentage off Phi_max would mean nothing here: no packing is left.
        return (f"<br>⚠ Φ falls to {phi_min:.3g}, below {PHI_CONTINUUM_MIN:g}: far below "
                "any real packing (random loose packing ≈ 0.55). Outside the continuum "
                "model: the dilatancy law Φ = Φmax − ζI and μ(I) stop applying there.")
    bad = np.isfinite(flag_phi(phi, phi_max))
    if not bad.any():
        return ""
    share = float(np.trapezoid(bad.astype(float), y) / (y[-1] - y[0]))
    worst = float(np.max(np.abs(phi - phi_max)) / phi_max)
    return (f"<br>⚠ Φ departs from Φmax by up to {worst:.1%}, by more than "
            f"{PHI_TOLERANCE:.0%} over {share:.0%} of the gap (red in the Φ plot): the "
            "paper's constant-Φ assumption does not hold there.")


def ill_posed_note(result: core._results.FlowResult, *, reference: bool = False) -> str:
    """How much of the flowing layer is ill-posed (Barker et al. 2015), and what it means.

    '' when nothing flows or the whole flowing layer is well-posed. ``reference=True``: the
    local result is the dashed reference of the nonlocal model, whose plots draw no band
    (the local linear analysis says nothing of the nonlocal equations).
    """
    share = result.ill_posed_fraction
    if share <= 0.0:
        return ""
    window = core.well_posed_range(result.rheology)
    where = ("no I is well-posed with this law" if window.empty else
             f"I < {window.I_min:.3g} or I > {window.I_max:.3g}")
    shown = "< 1%" if share < 0.005 else f"{share:.0%}"
    if reference:
        return (f"<br>⚠ Local μ(I) (dashed): {shown} of its flowing layer is ill-posed "
                f"({where}); there the local profile cannot be trusted (no band is drawn "
                "over the nonlocal profile: that analysis is of the local equations).")
    return (f"<br>⚠ {shown} of the flowing layer is ill-posed (red band; {where}): there μ(I) "
            "amplifies short waves without bound, so do not trust the profile there.")


def _at_rest(text: str, message: str) -> Status:
    """A configuration below its flow threshold: the status and a warning banner."""
    return Status(text, message, "warning")


def _no_steady_state(beyond: str, why: str, lower: str) -> str:
    """The message of a state past the full law's limit μ₂ (the plots keep the last state)."""
    return (f"No steady state: {beyond}. With the full μ(I) law {why}. Lower {lower} or "
            "switch to the linearised law. (The plots show the last steady state.)")


# ----------------------------------------------------------------------- plane shear
def plane_shear(result: core.PlaneShearResult, numbers: dict, rheology) -> Status:
    """Whole gap sheared or localised flow over a static bed (Sect. 4)."""
    Lambda, Lc = numbers["Lambda"], result.Lambda_critical
    if result.regime == "localized":
        text = (f"**Localised flow**: Λ = {fmt(Lambda)} > Λ_critical = {fmt(Lc)}. "
                f"Flowing layer Λ_critical·d = {fmt(result.flowing_thickness)} d thick, "
                f"static bed below y* = {result.y_c:.3f}.")
    elif math.isinf(Lc):
        text = (f"**Whole gap sheared**: ε = 0 (no gravity), Λ_critical = ∞ > Λ = "
                f"{fmt(Lambda)}; uniform shear, u* = y*.")
    else:
        text = (f"**Whole gap sheared**: Λ = {fmt(Lambda)} ≤ Λ_critical = {fmt(Lc)}; "
                "the flow reaches the bottom plate (no static bed).")
    text += f" Shear stress τ/P0 = {result.shear_stress:.4g}."
    text += grains_note(Lambda, result.flowing_thickness if result.regime == "localized"
                        else None)
    return Status(text)


def plane_shear_si(result, si: dict, inputs: dict) -> str:
    """The SI line of plane shear (``muI_core.plane_shear_si`` outputs)."""
    return (f"<br>SI: flowing layer {length(si['flowing_thickness'])}"
            + (f", static below y = {length(si['y_c'])}" if result.y_c > 0 else "")
            + f", top plate U0 = {inputs['U0']:.3g} m/s, τ = {si['shear_stress']:.4g} Pa,"
            f" max shear rate {np.max(si['gamma_dot']):.3g} s⁻¹.")


# ------------------------------------------------------------------------ Poiseuille
def _beta_window(rheology) -> str:
    beta_min, beta_max = core.poiseuille_beta_range(rheology)
    if math.isinf(beta_max):
        return (f"flow window β > √(2μs) = {fmt(beta_min, 4)} "
                "(linearised law: no upper bound)")
    return f"flow window √(2μs) = {fmt(beta_min, 4)} < β < √(2μ₂) = {fmt(beta_max, 4)}"


def poiseuille(result: core.PoiseuilleResult, numbers: dict, rheology) -> Status:
    """Sheared at the walls around a plug, or a static channel (Sect. 5)."""
    beta = numbers["beta"]
    beta_min = core.poiseuille_beta_range(rheology)[0]
    window = _beta_window(rheology)
    if result.regime == "static":
        return _at_rest(
            f"**Static channel**: β = {fmt(beta, 4)} ≤ √(2μs) = {fmt(beta_min, 4)}; the "
            f"pressure gradient cannot overcome the wall friction, nothing flows (u* = 0). "
            f"The {window}.{grains_note(numbers['Lambda'])}",
            f"β = {fmt(beta, 4)} is below the flow threshold √(2μs) = {fmt(beta_min, 4)}: "
            "the channel is static.")
    linear = core.poiseuille(numbers["Lambda"], beta, rheology.with_law("linear"), n=2)
    text = (f"**Sheared at the walls, plug in the centre**: u*_max = {result.u_max:.4g} "
            f"(linearised law: {linear.u_max:.4g}), plug half-width = "
            f"{result.plug_half_width:.3f} H, yield lines at y* = {result.y_c:.3f} and "
            f"{1 - result.y_c:.3f}. The {window}.")
    return Status(text + grains_note(numbers["Lambda"]))


def poiseuille_si(result, si: dict, inputs: dict) -> str:
    """The SI line of Poiseuille flow (``muI_core.poiseuille_si`` outputs)."""
    scale = core.channel_velocity_scale(inputs["K"], inputs["H"], inputs["rho_s"])
    return (f"<br>SI: u_max = {si['u_max']:.3g} m/s, plug width "
            f"{length(si['plug_width'])}, velocity scale √(−K H/ρs) = {scale:.3g} m/s.")


def poiseuille_no_steady_state(err, numbers: dict, rheology) -> str:
    """β at or above √(2μ₂) with the full law."""
    beta_max = core.poiseuille_beta_range(rheology)[1]
    return _no_steady_state(
        f"β = {fmt(numbers['beta'], 4)} ≥ √(2μ₂) = {fmt(beta_max, 4)}",
        "the wall friction cannot exceed μ₂, so this pressure gradient accelerates the grains "
        "without bound", f"β below {fmt(beta_max, 4)}")


# -------------------------------------------------------------------- inclined plane
def _theta_window(rheology) -> str:
    theta_s, theta_2 = core.inclined_plane_theta_range(rheology)
    if rheology.law != "full":
        return f"flow window θ > θs = {fmt(theta_s, 4)}° (linearised law: no upper bound)"
    return f"flow window θs = {fmt(theta_s, 4)}° < θ < θ₂ = {fmt(theta_2, 4)}°"


def inclined_plane(result: core.InclinedPlaneResult, numbers: dict, rheology) -> Status:
    """Bagnold flow, or a layer at rest below θs; compared with Pouliquen's h_stop."""
    theta, Lambda = numbers["theta"], numbers["Lambda"]
    window = _theta_window(rheology)
    if result.regime == "static":
        return _at_rest(
            f"**At rest**: θ = {fmt(theta, 4)}° ≤ θs = {fmt(rheology.theta_s, 4)}° (tan θ ≤ "
            f"μs): friction holds a layer of any depth, u ≡ 0. The {window}."
            f"{grains_note(Lambda, what='layer')}",
            f"θ = {fmt(theta, 4)}° is below the friction angle θs = "
            f"{fmt(rheology.theta_s, 4)}°: the layer is at rest.")
    text = (f"**Flowing layer (Bagnold profile)**: I = {result.I_theta:.3g} at every depth, "
            f"surface velocity u(h)/√(gh) = {result.u_surface:.4g}, "
            f"Froude number Fr = {result.froude:.4g} ∝ h/d. The {window}.")
    rule = core.POULIQUEN_GLASS_BEADS
    if rule.theta_1 < theta < rule.theta_2:
        h_stop = core.pouliquen_h_stop(theta, rule) / rule.d
        if Lambda <= h_stop:
            text += (f"<br>Thinner than Pouliquen's h_stop(θ) = {h_stop:.3g} d: glass beads "
                     "would be at rest here; local μ(I) has no h_stop (see the flow-rule "
                     "view).")
    return Status(text + grains_note(Lambda, what="layer"))


def inclined_plane_si(result, si: dict, inputs: dict) -> str:
    """The SI line of the inclined plane (``muI_core.inclined_plane_si`` outputs)."""
    return (f"<br>SI: surface velocity {si['u_surface']:.3g} m/s, mean {si['u_mean']:.3g} m/s, "
            f"flux {si['flux']:.3g} m²/s per metre of width, layer h = {length(inputs['h'])}, "
            f"basal pressure {si['pressure'][0]:.4g} Pa.")


def inclined_plane_no_steady_state(err, numbers: dict, rheology) -> str:
    """θ at or above θ₂ = atan μ₂ with the full law: the layer accelerates."""
    theta_2 = core.inclined_plane_theta_range(rheology)[1]
    return _no_steady_state(
        f"θ = {fmt(numbers['theta'], 4)}° ≥ θ₂ = atan μ₂ = {fmt(theta_2, 4)}°",
        "friction cannot exceed μ₂ = tan θ₂, so gravity is not balanced: the layer "
        "accelerates down the slope", f"θ below {fmt(theta_2, 4)}°")
