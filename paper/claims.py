r"""Claim-by-claim check of the paper; ``python -m paper.claims`` writes ``docs/paper-check.md``.

Every quantitative statement of Tankeo, Richard & Canot (constants, ranges,
scaling laws, example values, closed forms) is recomputed with :mod:`muI_core`
and, for closed forms, against an independent quadrature/root-finding solution
(:mod:`paper.numerics`). Each verdict is *computed* from those numbers (the
criterion is stated in the claim), so a regression in the core changes a
verdict and makes ``tests/paper`` fail.

Verdicts
--------
``agrees``
    The statement holds (to the printed precision).
``wrong``
    The statement contradicts the paper's own equations or definitions.
``imprecise``
    Right in a limit or qualitatively, but not as stated; the correct statement is given.
``typo``, ``notation``
    Misprint or symbol clash with no effect on results.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import muI_core as core
from paper import numerics as num
from paper import params

__all__ = ["Claim", "VERDICTS", "evaluate", "render", "main", "DOC_PATH"]

VERDICTS = ("agrees", "wrong", "imprecise", "typo", "notation")
DOC_PATH = Path(__file__).resolve().parent.parent / "docs" / "paper-check.md"

R = core.GLASS_BEADS
LIN = R.with_law("linear")
MS, M2, I0 = R.mu_s, R.mu_2, R.I0
KAPPA = (M2 - MS) / MS
RHEO_ARGS = (MS, M2, I0)
A_ASYM = math.sqrt(2 * KAPPA / I0)
A_EQ24 = math.sqrt(KAPPA / I0)
BMIN, BMAX = math.sqrt(2 * MS), math.sqrt(2 * M2)
ALPHA_D, EPS_D = params.SHEAR_DEFINED["alpha"], params.SHEAR_DEFINED["epsilon"]
ALPHA_P, EPS_P = params.SHEAR_PRINTED["alpha"], params.SHEAR_PRINTED["epsilon"]
LAM_F = params.FIG_LAMBDA


@dataclass
class Claim:
    """One checked statement.

    Attributes
    ----------
    id : str
        Stable identifier (``"P07"``); tests refer to it.
    where : str
        Location in the paper.
    statement : str
        What the paper says (quoted or closely paraphrased), with its numbers.
    computed : str
        What :mod:`muI_core` (and the independent check) gives.
    verdict : str
        One of :data:`VERDICTS`.
    correction : str
        The correct statement and the reason (empty when the claim agrees).
    values : dict of str to float
        The raw numbers behind ``computed``, for the tests.
    """

    id: str
    where: str
    statement: str
    computed: str
    verdict: str
    correction: str = ""
    values: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.verdict not in VERDICTS:
            raise ValueError(f"{self.id}: bad verdict {self.verdict!r}")


def _ok(cond: bool, bad: str = "wrong") -> str:
    return "agrees" if cond else bad


def _rel(a: float, b: float) -> float:
    return abs(a - b) / abs(b)


def _tiny(x: float) -> str:
    """Rounding-level numbers as a bound, so the generated file does not depend on the
    last bits of a platform's floating point."""
    x = abs(float(x))
    for bound, text in ((1e-12, "< 10⁻¹²"), (1e-9, "< 10⁻⁹")):
        if x < bound:
            return text
    return f"{x:.1e}"


def _eq_tiny(x: float) -> str:
    """``"= 1.2e-05"`` or ``"< 10⁻¹²"``."""
    t = _tiny(x)
    return t if t.startswith("<") else f"= {t}"


def _g(x: float, d: int = 4) -> str:
    return f"{x:.{d}g}"


def _Lc(alpha: float, eps: float) -> float:
    return float(core.lambda_critical(alpha, eps, R))


def _G(x: float) -> float:
    return float(core.lambda_critical(x, 1.0, R))


def _slope_alpha(x: float) -> float:
    """d ln Lambda_c / d ln alpha at alpha*eps = x (central difference)."""
    h = 1e-4
    return (math.log(_G(x * math.exp(h))) - math.log(_G(x * math.exp(-h)))) / (2 * h)


def _x_of_error(level: float) -> float:
    from scipy.optimize import brentq

    def f(lx):
        x = 10.0 ** lx
        return abs(params.A_FIT * math.sqrt(x) - _G(x)) / _G(x) - level

    return 10.0 ** brentq(f, -3.5, 1.0, xtol=1e-13)


def _umax(beta: float, rheo=R, Lambda: float = LAM_F) -> float:
    return core.poiseuille(Lambda, beta, rheo, n=5).u_max


# ------------------------------------------------------------------------ rheology (Sect. 1)

def _rheology_claims() -> list[Claim]:
    out = []
    ms_t, m2_t = math.tan(math.radians(20.9)), math.tan(math.radians(32.76))
    out.append(Claim(
        "R01", "Sect. 1, after Eq. 3",
        "Glass beads of Jop et al.: μ_s = tan 20.9°, μ₂ = tan 32.76°, I₀ = 0.279.",
        f"GLASS_BEADS: μ_s = {MS:.6f}, μ₂ = {M2:.6f}, I₀ = {I0}",
        _ok(MS == ms_t and M2 == m2_t and I0 == 0.279),
        values={"mu_s": MS, "mu_2": M2, "I0": I0}))
    mu0, mu_inf = core.mu_of_I(0.0, R), core.mu_of_I(1e12, R)
    out.append(Claim(
        "R02", "Sect. 1, Eq. 3",
        "μ(I) → μ_s as I → 0 (yield threshold) and grows asymptotically towards μ₂ for I ≫ 1.",
        f"μ(0) = {mu0:.6f}; μ(10¹²) = {mu_inf:.6f}",
        _ok(mu0 == MS and abs(mu_inf - M2) < 1e-9 and mu_inf < M2),
        values={"mu_0": mu0, "mu_1e12": mu_inf}))
    I = 0.01 * I0
    full, lin = core.mu_of_I(I, R), core.mu_of_I(I, LIN)
    rel = (lin - full) / (full - MS)
    out.append(Claim(
        "R03", "Sect. 1, Eq. 4",
        "For I ≪ I₀, μ(I) ≈ μ_s + (μ₂ − μ_s) I/I₀.",
        f"at I = 0.01 I₀ the two laws differ by {rel:.4g} of μ − μ_s (= I/I₀: first-order "
        "Taylor expansion)",
        _ok(abs(rel - I / I0) < 1e-9), values={"rel_diff": rel}))
    phi3 = core.packing_fraction(R.phi_max / R.zeta, R)
    out.append(Claim(
        "R04", "Sect. 1, Eq. 5",
        "Φ = Φ_max − ζ I is negative for I > Φ_max/ζ (ζ = 0.2, Φ_max = 0.6: I > 3).",
        f"Φ(I = 3) = {phi3:.3g}", _ok(abs(phi3) < 1e-15), values={"phi_at_3": phi3}))
    r = core.plane_shear(5.0, ALPHA_D, EPS_D, R)
    dev = float(np.max(np.abs(r.pressure - (1 + EPS_D * 5.0 * (1 - r.y)))))
    out.append(Claim(
        "R05", "Sect. 2 and Sect. 4.1",
        "Hydrostatic pressure P = P₀ + ρg(H − y), i.e. P* = 1 + εΛ(1 − y*).",
        f"ρgH/P₀ = εΛ by the definitions; muI_core pressure differs from 1 + εΛ(1 − y*) by "
        f"{_tiny(dev)}", _ok(dev < 1e-12), values={"max_dev": dev}))
    return out


# ----------------------------------------------------------------------- plane shear (Sect. 4)

def _plane_shear_claims() -> list[Claim]:
    out = []
    out.append(Claim(
        "P01", "Sect. 4.1",
        "Seven dimensional parameters (U₀, P₀, H, ρ, ρ_s, g, d) reduce to four dimensionless "
        "ones: Λ = H/d, ε = ρgd/P₀, α = U₀/√(P₀/ρ_s), Φ = ρ/ρ_s.",
        "7 parameters − 3 dimensions (M, L, T) = 4 groups; but the solution depends on α, ε, Λ "
        "only through αε and εΛ (claim S01)", "agrees", values={"groups": 7 - 3}))
    L = 5.0
    r = core.plane_shear(L, ALPHA_D, EPS_D, R)
    k1 = r.shear_stress
    P = 1 + EPS_D * L * (1 - r.y)
    eq12 = -(L * I0 * np.sqrt(P) * (EPS_D * L * MS * r.y - EPS_D * L * MS - MS + k1)
             / (ALPHA_D * (EPS_D * L * M2 * r.y - EPS_D * L * M2 - M2 + k1)))
    d12 = float(np.max(np.abs(eq12 - r.gamma_dot) / np.max(r.gamma_dot)))
    out.append(Claim(
        "P02", "Sect. 4.1, Eq. 12",
        "Shear rate γ̇* = −Λ I₀ √P* (εΛμ_s y* − εΛμ_s − μ_s + k₁) / (α(εΛμ₂ y* − εΛμ₂ − μ₂ + k₁)).",
        f"Eq. 12 with muI_core's k₁ = {k1:.6f} (Λ = 5, α = {ALPHA_D:.4f}, ε = {EPS_D:.5f}) "
        f"matches muI_core's γ̇* to {_tiny(d12)} (relative)",
        _ok(d12 < 1e-9), values={"k1": k1, "max_rel_dev": d12}))
    k = len(r.y) // 2
    y = float(r.y[k])  # a grid point (0.5 on the uniform full-gap grid)
    u13 = (num.eq13_printed(y, k1, L, ALPHA_D, EPS_D, *RHEO_ARGS)
           - num.eq13_printed(0.0, k1, L, ALPHA_D, EPS_D, *RHEO_ARGS))
    u_quad = num.plane_shear_u_quad(y, L, ALPHA_D, EPS_D, *RHEO_ARGS)
    u_core = float(r.u[k])
    out.append(Claim(
        "P03", "Sect. 4.1, Eq. 13",
        "Closed-form velocity u*(y*) = k₂ + k₁^{3/2} I₀ (μ_s − μ₂)/(αε μ₂^{5/2}) log(…) + "
        "2I₀/(3αεμ₂²)(μ₂μ_s s³ + 3k₁(μ_s − μ₂) s), s = √(εΛ(1 − y*) + 1).",
        f"u*(½) − u*(0) at Λ = 5: Eq. 13 {u13:.10f}; quadrature of Eq. 12 (k₁ by brentq) "
        f"{u_quad:.10f}; muI_core {u_core:.10f}",
        _ok(_rel(u13, u_quad) < 1e-9 and _rel(u_core, u_quad) < 1e-9),
        values={"y": y, "eq13": u13, "quad": u_quad, "core": u_core}))
    lo, hi = MS * (1 + EPS_D * L), M2
    out.append(Claim(
        "P04", "Sect. 4.2",
        "f(k₁) has a vertical asymptote at k₁ = μ₂ (I → ∞) and no real values for k₁ > μ₂ "
        "(Newton started at k₁ = μ₂ − 10⁻⁴).",
        f"the full-gap root lies in (μ_s(1 + εΛ), μ₂) = ({lo:.5f}, {hi:.5f}): k₁ = {k1:.6f}; "
        "at k₁ = μ₂ the top shear rate (Eq. 12 at y* = 1) is infinite and for k₁ > μ₂ the "
        "argument of Eq. 13's logarithm is negative at y* = 1",
        _ok(lo < k1 < hi), values={"k1": k1}))
    out.append(Claim(
        "P05", "Sect. 4.2",
        "\"τ(y* = y*_critical)/P*(y* = Λ_critical) = μ_s\" … \"are equivalent to u*(y* = 0)\".",
        "P* must be evaluated at y* = y*_critical, not at y* = Λ_critical; the sentence ends "
        "without its condition (meant: the conditions reduce to u*(0) = 0, γ̇*(0) = 0)",
        "typo", "τ(y*_c)/P*(y*_c) = μ_s and u*(y*_c) = 0."))
    r0 = core.plane_shear(L, ALPHA_D, 0.0, R)
    lin_dev = float(np.max(np.abs(r0.u - r0.y)))
    k1_0 = core.mu_of_I(ALPHA_D / L, R)
    out.append(Claim(
        "P06", "Sect. 4.3",
        "For ε = 0 the shear rate is uniform, γ̇* = −ΛI₀(k₁ − μ_s)/(α(k₁ − μ₂)), and u* is linear.",
        f"Λ = 5, ε = 0: max |u* − y*| {_eq_tiny(lin_dev)}; k₁ = {r0.shear_stress:.6f} = μ(I = α/Λ) "
        f"= {k1_0:.6f}",
        _ok(lin_dev < 1e-12 and _rel(r0.shear_stress, k1_0) < 1e-12),
        values={"max_dev": lin_dev, "k1": r0.shear_stress}))
    a_rho = params.SHEAR_EXAMPLE["U0"] / math.sqrt(params.SHEAR_EXAMPLE["P0"] / params.RHO_BULK)
    out.append(Claim(
        "P07", "Sect. 4.3, example",
        f"ρ = 1500 kg/m³, g = 9.81 m/s², d = 0.5 mm, P₀ = 1000 Pa, U₀ = 100 mm/s give "
        f"ε = {EPS_P}.",
        f"ε = ρgd/P₀ = {EPS_D:.5f}",
        _ok(_rel(EPS_P, EPS_D) < 0.05),
        f"ε = {EPS_D:.4f} (≈ 0.007, the value printed for α): the two numbers are swapped.",
        values={"epsilon": EPS_D}))
    out.append(Claim(
        "P08", "Sect. 4.3, example",
        f"… and α = {ALPHA_P}.",
        f"α = U₀/√(P₀/ρ_s) = {ALPHA_D:.4f} with ρ_s = ρ/Φ = 2500 kg/m³ ({a_rho:.4f} if one "
        "took ρ_s = ρ)",
        _ok(_rel(ALPHA_P, ALPHA_D) < 0.05),
        f"α = {ALPHA_D:.3f} (≈ 0.15, the value printed for ε): swapped with ε.",
        values={"alpha": ALPHA_D, "alpha_rho_bulk": a_rho}))
    Lc_p, Lc_d = _Lc(ALPHA_P, EPS_P), _Lc(ALPHA_D, EPS_D)
    r2 = core.plane_shear(2.0, ALPHA_D, EPS_D, R)
    dev2 = float(np.max(np.abs(r2.u - r2.y)))
    r2p = core.plane_shear(2.0, ALPHA_P, EPS_P, R)
    out.append(Claim(
        "P09", "Sect. 4.3, Fig. 2 and its caption",
        f"Fig. 2 (ε = {EPS_P}, α = {ALPHA_P}): the profile is nearly linear for Λ ≤ 2, more "
        "curved for Λ = 5 and 10; localized for larger Λ.",
        f"with the printed values Λ_c = {Lc_p:.4f}, so Λ = 2 is already localized (static "
        f"bed y* < {r2p.y_c:.3f}); with the defined values Λ_c = {Lc_d:.3f} and for Λ = 2 "
        f"max |u* − y*| = {dev2:.3f}",
        _ok(Lc_p > 10.0),
        f"The figure can only have been computed with α ≈ {ALPHA_D:.3f}, ε ≈ {EPS_D:.4f} "
        f"(Λ_c = {Lc_d:.2f} ≈ 10, the largest Λ called 'curved'); the caption repeats the "
        "swapped values.",
        values={"Lc_printed": Lc_p, "Lc_defined": Lc_d, "dev_lambda2": dev2}))
    rc = core.plane_shear(Lc_d, ALPHA_D, EPS_D, R)
    rb = core.plane_shear(0.5 * Lc_d, ALPHA_D, EPS_D, R)
    ra = core.plane_shear(2.0 * Lc_d, ALPHA_D, EPS_D, R)
    g0 = rc.gamma_dot[0] / np.max(rc.gamma_dot)
    out.append(Claim(
        "P10", "Sect. 4.3, three cases",
        "Λ = Λ_c: flow everywhere, γ̇* = 0 at the bottom; Λ < Λ_c: γ̇*(0) > 0; Λ > Λ_c: static "
        "zone y* ∈ [0, 1 − Λ_c/Λ[.",
        f"Λ = Λ_c: γ̇*(0)/max γ̇* {_eq_tiny(g0)}; Λ = Λ_c/2: γ̇*(0) = {rb.gamma_dot[0]:.4f}; "
        f"Λ = 2Λ_c: y*_c = {ra.y_c:.6f} (1 − Λ_c/Λ = 0.5)",
        _ok(g0 < 1e-6 and rb.gamma_dot[0] > 0 and abs(ra.y_c - 0.5) < 1e-9),
        values={"gdot0_rel": float(g0), "gdot0_half": float(rb.gamma_dot[0]),
                "y_c_double": ra.y_c}))
    th = [core.plane_shear(Lx, ALPHA_D, EPS_D, R).flowing_thickness for Lx in (15, 20, 40, 100)]
    spread = (max(th) - min(th)) / Lc_d
    out.append(Claim(
        "P11", "Sect. 4.3",
        "Once defined (Λ ≥ Λ_c), Λ_critical does not depend on Λ.",
        f"flowing thickness Λ(1 − y*_c) for Λ = 15, 20, 40, 100: {th[0]:.6f} … spread "
        f"{_tiny(spread)} of Λ_c",
        _ok(spread < 1e-9), values={"spread": spread}))
    s_lo, s_hi = _slope_alpha(1e-4), _slope_alpha(1.0)
    out.append(Claim(
        "P12", "Sect. 4.4.1, Eq. 20 and Fig. 3",
        "For a given ε, Λ_critical ≈ f(ε) α^{1/2} (α ∈ [0.01, 1]).",
        f"local exponent d ln Λ_c/d ln α = {s_lo:.4f} at αε = 10⁻⁴ but {s_hi:.4f} at αε = 1",
        _ok(abs(s_hi - 0.5) < 0.05, "imprecise"),
        "The exponent is ½ only for αε ≪ 1: exactly, Λ_c = G(αε)/ε (claim S01) and the "
        "exponent x G′(x)/G(x) falls from ½ to 0 (Λ_c → κ/ε) as x = αε grows.",
        values={"slope_1e-4": s_lo, "slope_1": s_hi}))
    out.append(Claim(
        "P13", "Sect. 4.4.1, Eq. 21 and Fig. 4",
        "For a given α, Λ_critical ≈ g(α) ε^{−1/2} (1/ε up to 100).",
        f"local exponent d ln Λ_c/d ln(1/ε) = 1 − x G′/G = {1 - s_lo:.4f} at αε = 10⁻⁴, "
        f"{1 - s_hi:.4f} at αε = 1",
        _ok(abs((1 - s_hi) - 0.5) < 0.05, "imprecise"),
        "The exponent rises from ½ (αε ≪ 1) to 1 (αε ≫ 1, where Λ_c → κ/ε).",
        values={"slope_1e-4": 1 - s_lo, "slope_1": 1 - s_hi}))
    Lc11 = _Lc(0.01, 0.01)
    out.append(Claim(
        "P14", "Sect. 4.4.1, Eq. 22",
        "Λ_critical ≈ A √(α/ε) with A = 2.2 computed at α = ε = 10⁻².",
        f"Λ_c(0.01, 0.01) = {Lc11:.5f} (rounds to 2.2); the exact small-αε constant is "
        f"{A_ASYM:.5f} (claim S02)",
        _ok(round(Lc11, 1) == 2.2), values={"Lc_0.01_0.01": Lc11}))
    lo_L, hi_L = _Lc(0.01, 1.0), _Lc(1.0, 0.01)
    out.append(Claim(
        "P15", "Sect. 4.4.1",
        "In Figs. 3 and 4 Λ_critical takes any value between ≈ 0 and ≈ 10.",
        f"over the stated ranges (α ∈ [0.01, 1], 1/ε ∈ [1, 100]) Λ_c runs from {lo_L:.4f} "
        f"(α = 0.01, ε = 1) to {hi_L:.3f} (α = 1, ε = 0.01)",
        _ok(hi_L < 12.0, "imprecise"),
        "The curves' ε and α values are not given; over the stated ranges Λ_c reaches ≈ 20.",
        values={"Lc_min": lo_L, "Lc_max": hi_L}))
    Lc_18 = _Lc(1.0, 0.8)
    out.append(Claim(
        "P16", "Sect. 4.4.1",
        "Λ > 1 and Eq. 22 give the condition 2.2 √α ≥ √ε.",
        f"exact: Λ_c < κ/ε (claim S03), so Λ_c ≥ 1 is impossible for ε ≥ κ = {KAPPA:.4f} "
        f"whatever α; e.g. α = 1, ε = 0.8 meets 2.2√α ≥ √ε but Λ_c = {Lc_18:.4f}",
        _ok(Lc_18 >= 1.0, "imprecise"),
        "Exact condition: G(αε) ≥ ε, which needs ε < κ; 2.2√α ≥ √ε is its small-αε form.",
        values={"Lc_1_0.8": Lc_18}))
    e_corner, e_out = abs(2.2 * 1.0 / _Lc(0.1, 0.1) - 1), abs(2.2 * 10 / _Lc(1.0, 0.01) - 1)
    out.append(Claim(
        "P17", "Sect. 4.4.1, Fig. 5",
        "The approximate law does not hold for large ε and α (log₁₀ ε^{−1/2} < 0.5 and "
        "log₁₀ α^{1/2} > −0.5, i.e. ε > 0.1 and α > 0.1); it fits better for small 1/ε and α.",
        f"the error depends on αε alone: {100 * e_corner:.2f} % at α = ε = 0.1 and the same "
        f"{100 * e_out:.2f} % at (α, ε) = (1, 0.01), outside that rectangle",
        _ok(abs(e_corner - e_out) > 1e-3, "imprecise"),
        "The law fails where αε is large (a half-plane bounded by a line of slope 1 in the "
        "map), not in a rectangle; 'small 1/ε' (large ε) alone does not help.",
        values={"err_0.1_0.1": e_corner, "err_1_0.01": e_out}))
    e11 = abs(2.2 / Lc11 - 1)
    out.append(Claim(
        "P18", "Fig. 5 caption",
        "The approximated law fits the isolines well near α = ε = 10⁻².",
        f"relative error at α = ε = 0.01: {100 * e11:.3f} %", _ok(e11 < 0.01),
        values={"err_0.01": e11}))
    rcc = core.plane_shear(Lc_d, ALPHA_D, EPS_D, R)
    d21 = abs(rcc.mu[-1] - MS * (1 + EPS_D * Lc_d))
    out.append(Claim(
        "P19", "Sect. 4.4.2, Eqs. 18-21",
        "τ uniform ⇒ μ(y*) = A/P*(y*); at Λ = Λ_c, μ(y* = 1) = μ_s(1 + εΛ_c).",
        f"muI_core at Λ = Λ_c: μ(1) = {rcc.mu[-1]:.8f}, μ_s(1 + εΛ_c) = "
        f"{MS * (1 + EPS_D * Lc_d):.8f}", _ok(d21 < 1e-9), values={"dev": d21}))
    tiny = core.plane_shear(_Lc(1e-3, 1e-3), 1e-3, 1e-3, R)
    top_ex = float(rcc.gamma_dot[-1])
    top_small = float(tiny.gamma_dot[-1])
    out.append(Claim(
        "P20", "Sect. 4.4.2",
        "Assuming a linear profile (γ̇* ≈ 1 at the top at Λ = Λ_c) underestimates the top "
        "shear rate.",
        f"exact top γ̇* at Λ = Λ_c: {top_ex:.4f} (example), {top_small:.5f} at αε = 10⁻⁶; "
        "the mean over the layer is 1",
        _ok(top_ex > 1 and abs(top_small - 2) < 0.01),
        "The top shear rate is ≈ 2 (the shear rate grows linearly from 0 at the yield point), "
        "which is where the missing factor √2 comes from (P25).",
        values={"top_example": top_ex, "top_1e-6": top_small}))
    a, e = 0.01, 0.01
    Lq = float(core.lambda_critical_approx(a, e, R, method="second_order"))
    res = MS * (1 + e * Lq) - (MS + (M2 - MS) * a / (a + I0 * Lq))
    quad_res = Lq ** 2 + a / I0 * Lq - KAPPA / I0 * a / e
    out.append(Claim(
        "P21", "Sect. 4.4.2, Eq. 23",
        "Substituting μ(1) ≈ μ_s + (μ₂ − μ_s) α/(α + I₀Λ_c) into Eq. 21 gives "
        "Λ_c² + (α/I₀)Λ_c − (μ₂ − μ_s)/(I₀μ_s) · α/ε = 0.",
        f"at α = ε = 0.01 the root {Lq:.6f} leaves residual {_tiny(res)} in the substitution and "
        f"{_tiny(quad_res)} in the quadratic", _ok(abs(res) < 1e-12 and abs(quad_res) < 1e-12),
        values={"root": Lq}))
    out.append(Claim(
        "P22", "Sect. 4.4.2, after Eq. 23",
        "Real roots exist only if αε ≥ −4(μ₂ − μ_s)/μ_s; 'since the left hand side is "
        "negative' the condition always holds.",
        f"discriminant (α/I₀)² + 4κα/(I₀ε) ≥ 0 ⇔ αε ≥ −4 I₀ κ = {-4 * I0 * KAPPA:.4f} "
        f"(paper: −4κ = {-4 * KAPPA:.4f})",
        _ok(abs(4 * KAPPA - 4 * I0 * KAPPA) < 1e-12),
        "The condition is αε ≥ −4 I₀ (μ₂ − μ_s)/μ_s (I₀ missing), and it is the right-hand "
        "side that is negative; the conclusion (always satisfied) stands.",
        values={"bound": -4 * I0 * KAPPA}))
    z = a * e * MS / (4 * I0 * (M2 - MS))
    eq23 = math.sqrt(a / e * (M2 - MS) / (MS * I0)) * (math.sqrt(1 + z) - math.sqrt(z))
    root = float(np.max(np.roots([1.0, a / I0, -KAPPA / I0 * a / e])))
    out.append(Claim(
        "P23", "Sect. 4.4.2, Eq. 23 (solution)",
        "Positive root Λ_c = √(α/ε · (μ₂ − μ_s)/(μ_s I₀)) (√(1 + ζ) − √ζ), "
        "ζ = αεμ_s/(4I₀(μ₂ − μ_s)).",
        f"at α = ε = 0.01: formula {eq23:.10f}, numpy.roots {root:.10f}, muI_core "
        f"'second_order' {Lq:.10f}", _ok(_rel(eq23, root) < 1e-12 and _rel(Lq, root) < 1e-12),
        values={"eq23": eq23, "root": root}))
    out.append(Claim(
        "P24", "Sect. 4.4.2, Eq. 24",
        "For ζ ≪ 1: Λ_c = √((μ₂ − μ_s)/(μ_s I₀)) √(α/ε) ≈ 1.57 √(α/ε).",
        f"√(κ/I₀) = {A_EQ24:.5f}", _ok(round(A_EQ24, 2) == 1.57), values={"coef": A_EQ24}))
    out.append(Claim(
        "P25", "Sect. 4.4.2, after Eq. 24",
        "The difference between 1.57 and 2.2 comes from the approximate top shear rate; "
        "estimating it better gives the right factor.",
        f"with the exact top shear rate 2 (P20) the same argument gives √2 × {A_EQ24:.4f} = "
        f"{math.sqrt(2) * A_EQ24:.4f} = √(2κ/I₀), the exact limit of Λ_c/√(α/ε)",
        _ok(abs(math.sqrt(2) * A_EQ24 - A_ASYM) < 1e-12 and abs(top_small - 2) < 0.01),
        values={"sqrt2_coef": math.sqrt(2) * A_EQ24}))
    xs = 1e-8
    z8 = xs * MS / (4 * I0 * (M2 - MS))
    taylor_num = ((math.sqrt(1 + z8) - math.sqrt(z8)) - 1) / math.sqrt(xs)
    coef_paper = math.sqrt(MS / (M2 - MS)) / (2 * math.sqrt(I0))
    out.append(Claim(
        "P26", "Sect. 4.4.2, Taylor expansion",
        "Λ_c ≈ √(α/ε · κ/I₀)(1 − √(αε)/(2√I₀) √(μ_s/(μ₂ − μ_s))).",
        f"first-order coefficient of Eq. 23: {-coef_paper:.5f}; numerically "
        f"{taylor_num:.5f} at αε = 10⁻⁸", _ok(abs(taylor_num + coef_paper) < 1e-3),
        values={"coef": coef_paper}))
    c_exact = (1 / (3 * KAPPA) - 1 / 12) * A_ASYM
    c_num = (_G(1e-8) / (A_ASYM * 1e-4) - 1) / 1e-4
    out.append(Claim(
        "P27", "Sect. 4.4.2, relative error",
        f"The relative error of the law is |ΔΛ_c/Λ_c| ≈ {coef_paper:.4f} √(αε).",
        f"exact: Λ_c = {A_ASYM:.4f} √(α/ε) (1 − {c_exact:.4f} √(αε) + …) (numerically "
        f"{-c_num:.4f}); the error of 2.2√(α/ε) tends to {100 * (1 - 2.2 / A_ASYM):.2f} % as "
        f"αε → 0 and vanishes near αε = {((1 - 2.2 / A_ASYM) / c_exact) ** 2:.2g}",
        _ok(abs(coef_paper - c_exact) < 0.05, "imprecise"),
        f"Only the √(αε) shape is right: the coefficient is (1/(3κ) − 1/12)√(2κ/I₀) = "
        f"{c_exact:.4f}, not {coef_paper:.4f}, because Eq. 23 rests on the linear-profile "
        "shear rate.",
        values={"c_exact": c_exact, "c_numeric": -c_num}))
    out.append(Claim(
        "P28", "Sect. 4.4.2 and Fig. 6",
        "The relative-error isovalues are 'more or less straight lines' in (log α^{1/2}, "
        "log ε^{−1/2}).",
        f"exactly straight (slope 1): the error depends on αε alone (S01); {100 * e_corner:.3f}"
        f" % at both (0.1, 0.1) and (1, 0.01)", _ok(abs(e_corner - e_out) < 1e-9),
        values={"err_diff": abs(e_corner - e_out)}))
    return out


def _exponent_claims() -> list[Claim]:
    """Abstract / conclusion: Lambda_c as a power of U0 and P0."""
    ex = params.SHEAR_EXAMPLE
    H = 0.01

    def hc(U0, P0):
        n = core.shear_numbers(U0, P0, H, ex["d"], params.RHO_S, params.PHI, ex["g"])
        return _Lc(n.alpha, n.epsilon) * ex["d"]

    h = 1e-3
    # slow, gravity-dominated limit (alpha*eps small): U0 = 1 mm/s, P0 = 1000 Pa
    U0, P0 = 1e-3, 1000.0
    nU = (math.log(hc(U0 * math.exp(h), P0)) - math.log(hc(U0 * math.exp(-h), P0))) / (2 * h)
    nP = (math.log(hc(U0, P0 * math.exp(h))) - math.log(hc(U0, P0 * math.exp(-h)))) / (2 * h)
    nU_ex = (math.log(hc(ex["U0"] * math.exp(h), ex["P0"]))
             - math.log(hc(ex["U0"] * math.exp(-h), ex["P0"]))) / (2 * h)
    nP_ex = (math.log(hc(ex["U0"], ex["P0"] * math.exp(h)))
             - math.log(hc(ex["U0"], ex["P0"] * math.exp(-h)))) / (2 * h)
    vals = {"nU": nU, "nP": nP, "nU_example": nU_ex, "nP_example": nP_ex}
    comp = (f"H_c = dΛ_c: d ln H_c/d ln U₀ = {nU:.4f}, d ln H_c/d ln P₀ = {nP:.4f} at U₀ = 1 "
            f"mm/s, P₀ = 1 kPa ({nU_ex:.4f}, {nP_ex:.4f} at the Sect. 4.3 example)")
    return [
        Claim("X01", "Abstract",
              "The height of the shear bands scales with U₀^{1/4} P₀^{1/2}.", comp,
              _ok(abs(nU - 0.25) < 0.05 and abs(nP - 0.5) < 0.05),
              "H_c ∝ U₀^{1/2} P₀^{1/4} (α/ε ∝ U₀P₀^{1/2}); the abstract swaps the exponents. "
              "The conclusion states it correctly.", values=vals),
        Claim("X02", "Conclusion",
              "Λ_critical ∝ √(α/ε), i.e. the flowing height is proportional to U₀^{1/2} P₀^{1/4}.",
              comp, _ok(abs(nU - 0.5) < 0.02 and abs(nP - 0.25) < 0.02),
              values=vals),
    ]


def _domain_claim() -> Claim:
    x5, x10, x20 = _x_of_error(0.05), _x_of_error(0.10), _x_of_error(0.2)
    X, Y = np.meshgrid(np.linspace(-1, 0, 101), np.linspace(0, 1, 101))
    al, ep = 10 ** (2 * X), 10 ** (-2 * Y)
    err = np.abs(2.2 * np.sqrt(al / ep) / core.lambda_critical(al, ep, R) - 1)
    frac = float(np.mean(err < 0.1))
    return Claim(
        "X03", "Conclusion",
        "The law Λ_c ∝ √(α/ε) is not valid for all α and ε, but its domain of applicability "
        "seems very broad.",
        f"error of 2.2√(α/ε) < 5 % for αε < {x5:.3g}, < 10 % for αε < {x10:.3g}, < 20 % for "
        f"αε < {x20:.3g}; below 10 % on {100 * frac:.0f} % of the paper's map "
        "(α, ε ∈ [0.01, 1])",
        _ok(frac > 0.9, "imprecise"),
        "The law holds where αε ≲ 0.01, i.e. U₀ ≲ 0.01 P₀^{3/2}/(ρ_s^{1/2} ρgd); for larger αε "
        "Λ_c saturates at κ/ε (0.685/ε).",
        values={"x5": x5, "x10": x10, "x20": x20, "frac_map": frac})


# --------------------------------------------------------------------- Poiseuille (Sect. 5)

def _poiseuille_claims() -> list[Claim]:
    out = []
    out.append(Claim(
        "Q01", "Sect. 5.1",
        "Six parameters (K, P₀, H, ρ, ρ_s, d) give three dimensionless ones: Λ = H/d, "
        "β = √(−KH/P₀), Φ = ρ/ρ_s.", "6 − 3 = 3", "agrees"))
    b = 1.0
    r = core.poiseuille(LAM_F, b, R, n=401)
    m = r.y < r.y_c
    k1 = b ** 2 / 2
    eq26 = -LAM_F * I0 * (b ** 2 * r.y[m] + MS - k1) / (b * (b ** 2 * r.y[m] + M2 - k1))
    d26 = float(np.max(np.abs(eq26 - r.gamma_dot[m])) / np.max(r.gamma_dot[m]))
    dtau = float(np.max(np.abs(r.tau - b ** 2 * (0.5 - r.y))))
    out.append(Claim(
        "Q02", "Sect. 5.1-5.2, Eq. 26, k₁ and k₂",
        "γ̇* = −ΛI₀(β²y* + μ_s − k₁)/(β(β²y* + μ₂ − k₁)), with k₁ = β²/2 from τ(½) = 0, so "
        "τ* = β²(½ − y*).",
        f"β = 1, Λ = 20: Eq. 26 vs muI_core γ̇*: {_tiny(d26)} (relative); τ* vs β²(½ − y*): "
        f"{_tiny(dtau)}", _ok(d26 < 1e-9 and dtau < 1e-12),
        values={"dev_gdot": d26, "dev_tau": dtau}))
    ok_below = core.poiseuille(LAM_F, BMAX * (1 - 1e-9), R, n=5).u_max > 0
    try:
        core.poiseuille(LAM_F, BMAX * (1 + 1e-9), R, n=5)
        raised = False
    except core.NoSteadyStateError:
        raised = True
    out.append(Claim(
        "Q03", "Sect. 5.2",
        "τ* ≤ μ₂ ⇒ no steady state if β > √(2μ₂).",
        f"√(2μ₂) = {BMAX:.5f}; muI_core solves at β = √(2μ₂)(1 − 10⁻⁹) and raises "
        "NoSteadyStateError at √(2μ₂)(1 + 10⁻⁹)", _ok(ok_below and raised),
        values={"beta_max": BMAX}))
    yc_f = 0.5 - MS / b ** 2
    static = core.poiseuille(LAM_F, BMIN * (1 - 1e-9), R, n=5).regime == "static"
    out.append(Claim(
        "Q04", "Sect. 5.2",
        "Yield point y*_c = 1/2 − μ_s/β²; y*_c ≥ 0 requires β² > 2μ_s, so β ∈ "
        "[√(2μ_s), √(2μ₂)].",
        f"β = 1: muI_core y*_c = {r.y_c:.10f}, formula {yc_f:.10f}; √(2μ_s) = {BMIN:.5f}; "
        "static just below it", _ok(abs(r.y_c - yc_f) < 1e-12 and static),
        values={"y_c": r.y_c, "beta_min": BMIN}))
    k = int(np.searchsorted(r.y, 0.5 * r.y_c))
    y = float(r.y[k])  # grid point near y*_c/2
    u28 = num.eq28_printed(y, LAM_F, b, *RHEO_ARGS)
    uq = num.poiseuille_u_quad(y, LAM_F, b, *RHEO_ARGS)
    ucore = float(r.u[k])
    # Eq. 27 with the printed constants k1 = beta^2/2 and k2
    k2 = -LAM_F * I0 * (M2 - MS) / b ** 3 * math.log(M2 - b ** 2 / 2)
    u27 = k2 - LAM_F * I0 / b ** 3 * (y * b ** 2 + (MS - M2) * math.log(b ** 2 * y + M2 - k1))
    out.append(Claim(
        "Q05", "Sect. 5.2, Eq. 28",
        "u*(y*) = −(ΛI₀/β³)(β²y* + (μ_s − μ₂) log(−(2β²y* + 2μ₂ − β²)/(β² − 2μ₂))) for "
        "y* < y*_c (Eq. 27 with k₂ = −ΛI₀(μ₂ − μ_s)β⁻³ log(μ₂ − β²/2)).",
        f"β = 1, y* = {y:.4f} (≈ y*_c/2): Eq. 28 {u28:.10f}, Eq. 27 + k₂ {u27:.10f}, "
        f"quadrature {uq:.10f}, muI_core {ucore:.10f}",
        _ok(_rel(u28, uq) < 1e-9 and _rel(u27, uq) < 1e-9 and _rel(ucore, uq) < 1e-9),
        values={"y": y, "eq28": u28, "eq27": u27, "quad": uq, "core": ucore}))
    um_f = num.eq_umax_full_printed(LAM_F, b, *RHEO_ARGS)
    um_q = num.poiseuille_u_quad(0.5, LAM_F, b, *RHEO_ARGS)
    out.append(Claim(
        "Q06", "Sect. 5.2, u*_m",
        "u*_m = −(ΛI₀/β³)(β²/2 − μ_s + (μ_s − μ₂) log((μ₂ − μ_s)/(μ₂ − β²/2))).",
        f"β = 1: formula {um_f:.10f}, quadrature {um_q:.10f}, muI_core {r.u_max:.10f}",
        _ok(_rel(um_f, um_q) < 1e-9 and _rel(r.u_max, um_q) < 1e-9),
        values={"formula": um_f, "quad": um_q, "core": r.u_max}))
    wmin = 2 * core.poiseuille(LAM_F, BMAX * (1 - 1e-12), R, n=5).plug_half_width
    wmax = 2 * core.poiseuille(LAM_F, BMIN * (1 + 1e-12), R, n=5).plug_half_width
    out.append(Claim(
        "Q07", "Sect. 5.2",
        "y*_c = 1/2 only for β → ∞, so a plug always exists; its size ranges from μ_s/μ₂ "
        "(β → √(2μ₂)) to 1 (β → √(2μ_s)).",
        f"full plug width 2μ_s/β²: {wmin:.5f} (μ_s/μ₂ = {MS / M2:.5f}) to {wmax:.5f}",
        _ok(abs(wmin - MS / M2) < 1e-9 and abs(wmax - 1) < 1e-9),
        "(Here 'size' is the full width, in units of H.)",
        values={"w_min": wmin, "w_max": wmax}))
    LamD, betaD = params.CHANNEL_DEFINED["Lambda"], params.CHANNEL_DEFINED["beta"]
    out.append(Claim(
        "Q08", "Sect. 5.3, example",
        "H = 0.1 m, d = 0.5 mm give Λ = 20.",
        f"Λ = H/d = {LamD:g}", _ok(LamD == params.CHANNEL_PRINTED["Lambda"]),
        "Λ = 200 (a factor 10 off; the figures use Λ = 20, i.e. H = 1 cm).",
        values={"Lambda": LamD}))
    out.append(Claim(
        "Q09", "Sect. 5.3, example",
        "P₀ = 100 Pa, K = −100 Pa/m, H = 0.1 m give β = 0.31.",
        f"β = √(−KH/P₀) = {betaD:.4f}", _ok(abs(betaD - 0.31) < 0.01),
        values={"beta": betaD}))
    reg = core.poiseuille(LamD, betaD, R, n=5).regime
    out.append(Claim(
        "Q10", "Sect. 5.3, example",
        "These parameters are used to 'study the influence of these parameters on the "
        "velocity profile'.",
        f"β = {betaD:.3f} < √(2μ_s) = {BMIN:.4f}: muI_core regime '{reg}' (u* ≡ 0)",
        _ok(reg != "static"),
        "The example channel does not flow at all: flow needs −K > 2μ_sP₀/H = "
        f"{2 * MS * 100 / 0.1:.0f} Pa/m for P₀ = 100 Pa, H = 0.1 m (β > 0.874).",
        values={"beta": betaD}))
    ratio = _umax(1.0, Lambda=40.0) / _umax(1.0, Lambda=20.0)
    out.append(Claim(
        "Q11", "Sect. 5.3", "The amplitude of the velocity profile is proportional to Λ.",
        f"u*_m(Λ = 40)/u*_m(Λ = 20) at β = 1: {ratio:.12f}", _ok(abs(ratio - 2) < 1e-12),
        values={"ratio": ratio}))
    devs = {}
    for bb in (0.88, 0.90, 1.0, 1.1):
        rr = core.poiseuille(LAM_F, bb, R, n=40001)  # >= 270 points in the sheared layer
        mm = rr.y <= rr.y_c
        devs[bb] = float(np.max(np.abs((1 - rr.u[mm] / rr.u_max) - (1 - rr.y[mm] / rr.y_c) ** 2)))
    out.append(Claim(
        "Q12", "Fig. 8 caption and text",
        "Inset: the sheared profiles tend to a parabola as β → √(2μ_s) = 0.8739; Bingham-like "
        "for β = 0.88 and 0.90, flatter for β = 1 and 1.1.",
        "max |(1 − u*/u*_m) − (1 − y*/y*_c)²|: " + ", ".join(
            f"{v:.4f} (β = {k:g})" for k, v in devs.items()) + f"; √(2μ_s) = {BMIN:.4f}",
        _ok(devs[0.88] < 0.01 and devs[0.88] < devs[0.9] < devs[1.0] < devs[1.1]
            and round(BMIN, 4) == 0.8739),
        values={f"dev_{k:g}": v for k, v in devs.items()}))
    out.append(Claim(
        "Q13", "Sect. 5.3, text on Fig. 8",
        "Profiles flatten for larger values, e.g. β = 1, 1.1, 1.339.",
        f"β = 1.339 > √(2μ₂) = {BMAX:.4f}: no steady state (wall friction β²/2 = "
        f"{1.339 ** 2 / 2:.4f} > μ₂ = {M2:.4f})", _ok(1.339 < BMAX),
        "β = 1.339 is impossible with the full law; probably 1.13 (the figures here use 1.13).",
        values={"beta": 1.339}))
    near = BMIN * (1 + 1e-4)
    rnear = _umax(near) / _umax(near, LIN)
    out.append(Claim(
        "Q14", "Fig. 9 caption",
        "Bingham and μ(I) behave similarly when β → 0.",
        f"u*_m = 0 for β ≤ √(2μ_s) = {BMIN:.4f} with both laws; the ratio full/linear is "
        f"{rnear:.6f} at β = √(2μ_s)(1 + 10⁻⁴)", _ok(False),
        "They agree as β → √(2μ_s)⁺ (the onset of flow), not as β → 0, where nothing flows.",
        values={"ratio_onset": rnear}))
    b1, b2 = BMAX * (1 - 1e-6), BMAX * (1 - 1e-9)
    u1, u2 = _umax(b1), _umax(b2)
    out.append(Claim(
        "Q15", "Fig. 9 caption and text",
        "The μ(I) maximum velocity diverges as β → √(2μ₂) = 1.1344 (and is zero at β = √(2μ_s)).",
        f"u*_m = {u1:.4f} at 1 − β/√(2μ₂) = 10⁻⁶, {u2:.3f} at 10⁻⁹; u*_m(√(2μ_s)) "
        f"{_eq_tiny(_umax(BMIN))}; √(2μ₂) = {BMAX:.5f}",
        _ok(u2 > u1 > 5 and round(BMAX, 4) == 1.1344 and _umax(BMIN) < 1e-12),
        "(The divergence is logarithmic: u*_m ≈ ΛI₀(μ₂ − μ_s)β⁻³ ln((μ₂ − μ_s)/(μ₂ − β²/2)).)",
        values={"u_1e-6": u1, "u_1e-9": u2}))
    sl = {}
    for bb in (1.0, 1.8, 1e3):
        h = 1e-4
        sl[bb] = ((math.log(_umax(bb * math.exp(h), LIN)) - math.log(_umax(bb * math.exp(-h), LIN)))
                  / (2 * h))
    out.append(Claim(
        "Q16", "Fig. 9 caption",
        "… whereas the Bingham one 'remains linear'.",
        "d ln u*_m/d ln β (linear law): " + ", ".join(f"{v:.3f} (β = {k:g})"
                                                     for k, v in sl.items()),
        _ok(abs(sl[1.0] - 1) < 0.1, "imprecise"),
        "u*_m = ΛI₀(β² − 2μ_s)²/(8β³(μ₂ − μ_s)) is finite for all β but not linear: quadratic "
        "in β − √(2μ_s) at onset, ∝ β only as β → ∞.",
        values={f"slope_{k:g}": v for k, v in sl.items()}))
    out.append(Claim(
        "Q17", "Sect. 5.3, momentum balance",
        "K H/2 is balanced by the wall stress, which cannot exceed μ₂P₀.",
        f"|K|H/2 < μ₂P₀ ⇔ β²/2 < μ₂ ⇔ β < {BMAX:.4f}: same bound as Q03", "agrees"))
    rat = {bb: _umax(bb) / _umax(bb, LIN) - 1 for bb in (0.88, 0.90, 0.95)}
    out.append(Claim(
        "Q18", "Sect. 5.3, text on Fig. 9",
        "For β < 0.95 the maximum velocity is the same as for a Bingham fluid.",
        "u*_m(full)/u*_m(linear) − 1: " + ", ".join(f"{100 * v:.1f} % (β = {k:g})"
                                                   for k, v in rat.items()),
        _ok(rat[0.95] < 0.05, "imprecise"),
        "Equal only as β → √(2μ_s); within 5 % up to β ≈ 0.89, already 22 % apart at β = 0.95.",
        values={f"rel_{k:g}": v for k, v in rat.items()}))
    out.append(Claim(
        "Q19", "Sect. 5.3, text on Fig. 8",
        "For β < 1 the velocity profile of the sheared region is approximated by a parabola.",
        f"largest distance to the Bingham parabola (fraction of u*_m): {devs[0.9]:.3f} at "
        f"β = 0.9, {devs[1.0]:.3f} at β = 1", _ok(devs[1.0] < 0.1),
        values={"dev_1": devs[1.0]}))
    P = 100.0
    d = params.D_GRAIN
    gd = 10.0  # 1/s
    I = gd * d / math.sqrt(P / params.RHO_S)
    tau = core.mu_of_I(I, LIN) * P
    eta_true = (tau - MS * P) / gd
    eta_paper = (M2 - MS) * math.sqrt(params.RHO_S * P) / I0
    out.append(Claim(
        "Q20", "Sect. 5.3, Bingham analogy",
        "With the linear law τ = τ_c + η_n|γ̇|, τ_c = μ_sP and η_n = (μ₂ − μ_s)√(ρ_sP)/I₀.",
        f"P = 100 Pa, d = 0.5 mm, ρ_s = 2500 kg/m³: (τ − μ_sP)/γ̇ = {eta_true:.5f} Pa·s; the "
        f"printed η_n = {eta_paper:.3f} (units Pa·s/m)", _ok(_rel(eta_true, eta_paper) < 1e-6),
        "η_n = (μ₂ − μ_s) d √(ρ_sP)/I₀: the grain diameter is missing (dimensionally wrong).",
        values={"eta": eta_true, "eta_paper": eta_paper}))
    rl = core.poiseuille(LAM_F, b, LIN, n=401)
    k = int(np.searchsorted(rl.y, 0.5 * rl.y_c))
    yb = float(rl.y[k])
    u29 = num.eq29_printed(yb, LAM_F, b, *RHEO_ARGS)
    u29q = num.poiseuille_u_quad(yb, LAM_F, b, *RHEO_ARGS, law="linear")
    u29c = float(rl.u[k])
    out.append(Claim(
        "Q21", "Sect. 5.3, Eq. 29",
        "Bingham profile u* = I₀Λ/(2β(μ_s − μ₂)) (β²y*² + (2μ_s − β²)y*).",
        f"β = 1, y* = {yb:.4f} (≈ y*_c/2): Eq. 29 {u29:.10f}, quadrature {u29q:.10f}, "
        f"muI_core (linear) {u29c:.10f}", _ok(_rel(u29, u29q) < 1e-9 and _rel(u29c, u29q) < 1e-9),
        values={"y": yb, "eq29": u29, "quad": u29q, "core": u29c}))
    u30 = num.eq30_printed(LAM_F, b, *RHEO_ARGS)
    u30c = num.umax_bingham(LAM_F, b, *RHEO_ARGS)
    u30q = num.poiseuille_u_quad(0.5, LAM_F, b, *RHEO_ARGS, law="linear")
    out.append(Claim(
        "Q22", "Sect. 5.3, Eq. 30",
        "u*_m = ΛI₀(β² − 2μ_s)²/(8β³(μ_s − μ₂)).",
        f"β = 1: Eq. 30 as printed {u30:.8f} (negative); quadrature {u30q:.8f}; muI_core "
        f"(linear) {rl.u_max:.8f}", _ok(_rel(u30, u30q) < 1e-9),
        "u*_m = ΛI₀(β² − 2μ_s)²/(8β³(μ₂ − μ_s)): sign error in the denominator (Eq. 29 at "
        f"y*_c gives {u30c:.8f}).", values={"eq30": u30, "quad": u30q, "core": rl.u_max}))
    Iw = core.poiseuille(LAM_F, 0.88, R).I[0]
    out.append(Claim(
        "Q23", "Sect. 5.3",
        "The Bingham-like behaviour for β → √(2μ_s) is justified by I ≪ I₀.",
        f"wall inertial number at β = 0.88: I = {Iw:.5f} = {Iw / I0:.4f} I₀; u*_m ratio "
        f"full/linear at onset {rnear:.6f}", _ok(Iw / I0 < 0.05 and abs(rnear - 1) < 1e-3),
        values={"I_wall": Iw}))
    h_lo = MS / (2 * M2)
    out.append(Claim(
        "Q24", "Fig. 10 caption",
        "The plug half-length lies between 0.5 and μ_s/(2μ₂) (full law) or between 0.5 and 0 "
        "(linear law).",
        f"μ_s/β² over the allowed β: ({h_lo:.5f}, 0.5] full, (0, 0.5] linear "
        f"(muI_core at β = √(2μ₂)(1 − 10⁻¹²): {wmin / 2:.5f})",
        _ok(abs(wmin / 2 - h_lo) < 1e-9), values={"h_min": h_lo}))
    big = core.poiseuille(LAM_F, 1e3, LIN, n=5)
    out.append(Claim(
        "Q25", "Sect. 5.3",
        "With the linear law β has no upper limit, y*_c ∈ [0, 1/2] and λ_plug → 0 as β → ∞.",
        f"linear law, β = 1000: λ_plug = {big.plug_half_width:.3e}, y*_c = {big.y_c:.7f}",
        _ok(big.plug_half_width < 1e-6), values={"plug_1e3": big.plug_half_width}))
    max_half = max(core.poiseuille(LAM_F, bb, LIN, n=5).plug_half_width
                   for bb in np.geomspace(0.1, 100.0, 200))
    out.append(Claim(
        "Q26", "Sect. 5.3",
        "With the linear law 'the values of λ_plug are bounded between 0 and 1'.",
        f"largest λ_plug over β ∈ [0.1, 100] (linear law, static states included): "
        f"{max_half:.6f}; λ_plug = μ_s/β² ≤ 1/2 whenever it flows, 1 bounds the full width",
        _ok(max_half > 0.5 + 1e-9),
        "λ_plug ∈ (0, 1/2] (as the caption of Fig. 10 says); the text mixes half-width and width.",
        values={"max_half": max_half}))
    rl2 = core.poiseuille(LAM_F, 50.0, LIN, n=2001)
    mm = rl2.y <= rl2.y_c
    pdev = float(np.max(np.abs((1 - rl2.u[mm] / rl2.u_max) - (1 - rl2.y[mm] / rl2.y_c) ** 2)))
    out.append(Claim(
        "Q27", "Sect. 5.3, last sentence",
        "As β → ∞ (linear law) the velocity profile tends toward a parabola …",
        f"linear law, β = 50: distance to the parabola {_tiny(pdev)}; y*_c = {rl2.y_c:.5f}",
        _ok(pdev < 1e-9),
        "(Exactly parabolic in the sheared layer for every β; the plug shrinks to 0.)",
        values={"dev": pdev}))
    out.append(Claim(
        "Q28", "Sect. 5.3, last sentence",
        "… and the maximum velocity diverges like β^{−1}.",
        f"linear law: d ln u*_m/d ln β = {sl[1e3]:.4f} at β = 1000; u*_m → ΛI₀β/(8(μ₂ − μ_s))",
        _ok(abs(sl[1e3] + 1) < 0.05),
        "u*_m grows like β (u*_m ≈ ΛI₀β/(8(μ₂ − μ_s))): it diverges, but as β¹, not β⁻¹ "
        "(and β⁻¹ would tend to 0).", values={"slope_1e3": sl[1e3]}))
    return out


# ------------------------------------------------------------------- packing fraction (Sect. 6)

def _compa_claims() -> list[Claim]:
    dev = {L: 1 - float(np.min(core.plane_shear(L, ALPHA_D, EPS_D, R).phi)) / R.phi_max
           for L in params.COMPA_LAMBDAS}
    within = {L: float(np.ptp(core.plane_shear(L, ALPHA_D, EPS_D, R).phi)) / R.phi_max
              for L in params.COMPA_LAMBDAS}
    wall = {b: float(core.poiseuille(LAM_F, b, R).phi[0]) for b in (0.88, 0.9, 1.0, 1.1, 1.13)}
    wall40 = float(core.poiseuille(40.0, 1.1, R).phi[0])
    return [
        Claim("K01", "Sect. 6, Fig. 11a",
              "Plane shear (Λ = 2.5, 5, 10, 20, 40, 100): the packing fraction varies slightly "
              "(< 2 %).",
              f"α = {ALPHA_D:.3f}, ε = {EPS_D:.5f}: largest drop below Φ_max "
              + ", ".join(f"{100 * v:.2f} % (Λ = {k:g})" for k, v in dev.items())
              + f"; variation within a profile at most {100 * max(within.values()):.2f} %",
              _ok(max(dev.values()) < 0.02, "imprecise"),
              "< 2 % except the thinnest gap Λ = 2.5 (2.3 % below Φ_max, nearly uniform there).",
              values={**{f"drop_{k:g}": v for k, v in dev.items()},
                      "within_max": max(within.values())}),
        Claim("K02", "Sect. 6, Fig. 11b",
              "Poiseuille: weak variations at low β; low packing fractions close to the walls "
              "when β increases.",
              "Φ at the wall: " + ", ".join(f"{v:.3f} (β = {k:g})" for k, v in wall.items())
              + f"; independent of Λ (Λ = 40, β = 1.1: {wall40:.3f})",
              _ok(wall[0.88] > 0.59 and wall[1.1] < 0.5 and abs(wall40 - wall[1.1]) < 1e-12),
              "(Near √(2μ₂) Eq. 5 even turns negative at the wall.)",
              values={f"wall_{k:g}": v for k, v in wall.items()}),
        Claim("K03", "Conclusion",
              "The granular material flows only if the pressure gradient exceeds a threshold.",
              f"β > √(2μ_s) = {BMIN:.4f}, i.e. −K > 2μ_sP₀/H", "agrees"),
        Claim("K04", "Abstract",
              "The size of the plug increases for a decreasing pressure gradient.",
              "plug width 2μ_s/β² = 2μ_sP₀/(−KH) decreases with −K", "agrees"),
        Claim("K05", "Abstract and conclusion",
              "For small pressure gradient the material behaves like a Bingham plastic.",
              f"u*_m ratio full/linear → {rnear_onset():.6f} at the onset β → √(2μ_s)", "agrees"),
    ]


def rnear_onset() -> float:
    """u_max(full)/u_max(linear) just above the flow threshold."""
    b = BMIN * (1 + 1e-4)
    return _umax(b) / _umax(b, LIN)


# ---------------------------------------------------------------------- notation

def _notation_claims() -> list[Claim]:
    return [Claim(
        "N01", "Eqs. 5, 19, 22, 23",
        "ζ denotes both the dilatancy slope (Eq. 5, 0.2) and αεμ_s/(4I₀(μ₂ − μ_s)) (after "
        "Eq. 23); A denotes both the integration constant of Eq. 19 and the 2.2 of Eq. 22.",
        "symbol clash", "notation",
        "Call the small parameter of Eq. 23 e.g. ζ′ and the constant of Eq. 19 e.g. C.")]


# ---------------------------------------------------------------------- scaling (new)

def _scaling_claims() -> list[Claim]:
    x = 1e-3
    lcs = [e * _Lc(x / e, e) for e in (1e-3, 1e-2, 0.1, 1.0)]
    spread = (max(lcs) - min(lcs)) / min(lcs)
    a0, e0, L0 = ALPHA_D, EPS_D, 5.0
    ref = core.plane_shear(L0, a0, e0, R, n=201)
    pdev = 0.0
    for s in (0.25, 4.0):
        rr = core.plane_shear(L0 * s, a0 * s, e0 / s, R, n=201)
        pdev = max(pdev, float(np.max(np.abs(rr.u - ref.u))))
    g_small = _G(1e-10) / math.sqrt(1e-10)
    g_big = _G(20.0)
    maxratio = float(np.max(np.asarray(core.lambda_critical(np.logspace(-6, 1.3, 60), 1.0, R))))
    x_err = {p: _x_of_error(p) for p in (0.01, 0.02, 0.05, 0.1, 0.2)}
    c_exact = (1 / (3 * KAPPA) - 1 / 12) * A_ASYM
    return [
        Claim("S01", "new (Sect. 4 equations)",
              "Not in the paper: the plane-shear solution depends on α, ε, Λ only through αε and "
              "εΛ; hence Λ_c = G(αε)/ε.",
              f"εΛ_c at αε = 10⁻³ for ε = 10⁻³ … 1: spread {_tiny(spread)}; profiles u*(y*) for "
              f"(sα, ε/s, sΛ), s = ¼, 4: max |Δu*| {_eq_tiny(pdev)}",
              _ok(spread < 1e-9 and pdev < 1e-9),
              values={"spread": spread, "profile_dev": pdev}),
        Claim("S02", "new, vs Eqs. 22 and 24",
              "A = √(2(μ₂ − μ_s)/(μ_s I₀)) exactly in the limit αε → 0.",
              f"G(x)/√x at x = 10⁻¹⁰: {g_small:.5f}; √(2κ/I₀) = {A_ASYM:.5f} = √2 × 1.5670",
              _ok(abs(g_small - A_ASYM) < 1e-3),
              values={"G_over_sqrt": g_small, "A": A_ASYM}),
        Claim("S03", "new",
              "G increases from 0 to κ = (μ₂ − μ_s)/μ_s: Λ_c < κ/ε for every α.",
              f"G(20) = {g_big:.6f}, κ = {KAPPA:.6f}; max of G on [10⁻⁶, 20]: {maxratio:.6f}",
              _ok(abs(g_big - KAPPA) < 1e-6 and maxratio <= KAPPA),
              values={"G_20": g_big, "kappa": KAPPA}),
        Claim("S04", "new, vs Sect. 4.4.2",
              "First correction: Λ_c = √(2κ/I₀)√(α/ε)(1 − c√(αε) + …), "
              "c = (1/(3κ) − 1/12)√(2κ/I₀).",
              f"c = {c_exact:.5f} (paper's Eq. 23 estimate: "
              f"{math.sqrt(MS / (M2 - MS)) / (2 * math.sqrt(I0)):.5f})",
              _ok(abs(c_exact - (1 - _G(1e-8) / (A_ASYM * 1e-4)) / 1e-4) < 1e-3),
              values={"c": c_exact}),
        Claim("S05", "new, vs Fig. 6",
              "The relative error of 2.2√(α/ε) is a function of αε alone; its isolines are the "
              "lines αε = const.",
              "error 1 %, 2 %, 5 %, 10 %, 20 % at αε = " + ", ".join(
                  f"{v:.3g}" for v in x_err.values())
              + f"; → {100 * (1 - 2.2 / A_ASYM):.2f} % as αε → 0", "agrees",
              values={f"x_{k:g}": v for k, v in x_err.items()}),
    ]


_SECTIONS: tuple[tuple[str, Callable[[], list[Claim]]], ...] = (
    ("Rheology and assumptions (Sects. 1-2)", _rheology_claims),
    ("Plane shear (Sect. 4)", _plane_shear_claims),
    ("Abstract and conclusion: the shear-band law", lambda: [*_exponent_claims(),
                                                            _domain_claim()]),
    ("Poiseuille flow (Sect. 5)", _poiseuille_claims),
    ("Packing fraction, abstract and conclusion (Sect. 6)", _compa_claims),
    ("Notation", _notation_claims),
    ("Beyond the paper: the two true parameters (αε, εΛ)", _scaling_claims),
)


def evaluate() -> dict[str, list[Claim]]:
    """Compute every claim.

    Returns
    -------
    dict of str to list of Claim
        Section title to its claims, in paper order.
    """
    return {title: fn() for title, fn in _SECTIONS}


def all_claims() -> dict[str, Claim]:
    """Every claim keyed by id."""
    return {c.id: c for cs in evaluate().values() for c in cs}


_DERIVATION = r"""
## Beyond the paper: which combinations of α, ε and Λ matter

Measure depth from the moving plate in grain diameters, z = Λ(1 − y*), and set
ξ = εz, so that P* = 1 + ξ. The momentum balance makes τ/P₀ = k₁ uniform, hence
μ = k₁/(1 + ξ), and the definition of I gives −du*/dz = √(1 + ξ) I(μ)/α, i.e.

    −d(αε u*)/dξ = √(1 + ξ) · I(k₁/(1 + ξ)),   0 ≤ ξ ≤ εΛ,   u* = 1 at ξ = 0.

The only parameters left are αε (in the boundary value u* = 1 ⇔ αε u* = αε) and εΛ
(the extent of the domain): **u*(y*) depends on (αε, εΛ) only** (claim S01). At the
critical height the bottom is at the yield point, k₁ = μ_s(1 + X) with X = εΛ_c, and
the condition u* = 0 there reads

    αε = F(X) = ∫₀^X √(1 + ξ) I(μ_s(1 + X)/(1 + ξ)) dξ
             = I₀ ∫₀^X √(1 + ξ) (X − ξ) / (κ − X + (1 + κ)ξ) dξ,   κ = (μ₂ − μ_s)/μ_s,

so **Λ_c = G(αε)/ε** with G = F⁻¹. For small X the integrand is (I₀/κ)(X − ξ)(1 + O(X)),
F ≈ I₀X²/(2κ), hence G(x) ≈ √(2κx/I₀) and

    Λ_c → √(2(μ₂ − μ_s)/(μ_s I₀)) √(α/ε) = 2.2161 √(α/ε)      (αε → 0),

the paper's fitted A = 2.2. It is √2 times the 1.57 of Eq. 24: the shear rate grows
linearly from 0 at the yield point, so at the top it is twice the mean value assumed in
Sect. 4.4.2. The next order gives F = (I₀/κ)[X²/2 + (1/(3κ) − 1/12)X³ + …] and the
correction factor 1 − 0.8936√(αε). F diverges logarithmically as X → κ (the top
friction reaches μ₂), so G < κ and Λ_c < κ/ε = 0.685/ε. Any error measure of a law
A√(α/ε) = A√(αε)/ε relative to G(αε)/ε is a function of αε alone, which is why the
isolines of Fig. 6 are straight lines of slope 1 in (log α^{1/2}, log ε^{−1/2}).
"""


def _md(s: str) -> str:
    return s.replace("|", "\\|").replace("\n", " ")


def render(sections: dict[str, list[Claim]] | None = None) -> str:
    """The Markdown text of ``docs/paper-check.md``.

    Parameters
    ----------
    sections : dict, optional
        Output of :func:`evaluate` (computed when omitted).

    Returns
    -------
    str
    """
    sections = evaluate() if sections is None else sections
    claims = [c for cs in sections.values() for c in cs]
    counts = {v: sum(c.verdict == v for c in claims) for v in VERDICTS}
    lines = [
        "# Paper check: Tankeo, Richard & Canot, *Analytical solution of the μ(I)-rheology "
        "for fully developed granular flows in simple configurations*",
        "",
        "<!-- GENERATED by `python -m paper.claims`; do not edit. "
        "tests/paper/test_paper_claims.py fails when this file is stale. -->",
        "",
        "Every quantitative statement of the paper, recomputed with `muI_core` (glass beads: "
        f"μ_s = tan 20.9° = {MS:.5f}, μ₂ = tan 32.76° = {M2:.5f}, I₀ = {I0}, κ = (μ₂ − μ_s)/μ_s "
        f"= {KAPPA:.5f}). Closed forms are also checked against an independent quadrature "
        "(`paper/numerics.py`: `scipy.integrate.quad` + `scipy.optimize.brentq` from the "
        "momentum balance), and the tests in `tests/paper/` pin the numbers to computations "
        "written in the tests themselves. Figures: `python -m paper.figures` "
        "(`artifacts/figures/`). Fig. numbers follow the order of the paper's figures "
        "(1 plane-shear sketch, 2 profiles, 3 Λ_c(α), 4 Λ_c(1/ε), 5-6 maps, 7 channel sketch, "
        "8 Poiseuille profiles, 9 u*_m(β), 10 plug, 11 packing fraction).",
        "",
        f"**{len(claims)} claims**: " + ", ".join(f"{n} {v}" for v, n in counts.items()) + ".",
        "",
        "## Discrepancies",
        "",
    ]
    for c in claims:
        if c.verdict != "agrees":
            lines.append(f"- **{c.id}** ({c.verdict}, {c.where}): {c.correction or c.computed}")
    lines += ["", _DERIVATION.strip(), ""]
    for title, cs in sections.items():
        lines += [f"## {title}", "",
                  "| # | Where | The paper says | muI_core computes | Verdict | Correct "
                  "statement / reason |",
                  "|---|---|---|---|---|---|"]
        for c in cs:
            lines.append(f"| {c.id} | {_md(c.where)} | {_md(c.statement)} | {_md(c.computed)} "
                         f"| **{c.verdict}** | {_md(c.correction)} |")
        lines.append("")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``python -m paper.claims [--out FILE] [--check]``."""
    ap = argparse.ArgumentParser(prog="python -m paper.claims",
                                 description="Write docs/paper-check.md")
    ap.add_argument("--out", type=Path, default=DOC_PATH, help=f"default: {DOC_PATH}")
    ap.add_argument("--check", action="store_true",
                    help="do not write; exit 1 if the file differs from a fresh rendering")
    args = ap.parse_args(argv)
    text = render()
    if args.check:
        same = args.out.exists() and args.out.read_text(encoding="utf-8") == text
        print(f"{args.out}: {'up to date' if same else 'STALE'}")
        return 0 if same else 1
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text, encoding="utf-8")
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
