"""The text of the page's "equations" panel: the model and what each number means."""

EQUATIONS_MARKDOWN = """\
**Model** (Tankeo, Richard & Canot, *Granular Matter* 15, 881 (2013)): steady, fully developed
dense granular flow obeying the local μ(I) rheology.

* Friction: μ = |τ|/P depends on the inertial number I = |γ̇| d / √(P/ρs):
  full law μ(I) = μs + (μ₂ − μs) / (I₀/I + 1) (Eq. 3, bounded by μ₂);
  linearised law μ(I) = μs + (μ₂ − μs) I/I₀ (Eq. 4, Bingham-like, unbounded).
  Where |τ| ≤ μs P the material is static (yield criterion).
* Dilatancy: Φ = Φmax − ζ I (Eq. 5). The solutions assume constant Φ; points where Φ departs
  from Φmax by more than 2 % are shown in red.

**Plane shear with gravity** (Sect. 4): grains between a fixed bottom plate (y* = 0) and a top
plate (y* = 1) moving at U0 under pressure P0. Hydrostatic pressure P* = 1 + εΛ(1 − y*),
uniform shear stress τ/P0 = k₁, so μ(y*) = k₁/P*(y*) grows upward.

| number | definition | meaning |
|---|---|---|
| Λ | H/d | gap height in grain diameters |
| α | U0 / √(P0/ρs) | plate velocity over the velocity scale set by the pressure |
| ε | ρ g d / P0 = Φ ρs g d / P0 | weight of one grain layer over the top pressure |
| Λ_critical | Λ(1 − y_c) | thickness of the flowing layer in grain diameters, independent of Λ |
| y_c | | bottom of the flowing layer (static bed below) |

If Λ ≤ Λ_critical the whole gap is sheared; if Λ > Λ_critical the flow is localised in a layer
Λ_critical·d thick under the moving plate. The paper's fit is Λ_critical ≈ 2.2 √(α/ε) (Eq. 22);
the exact small-αε limit is √(2(μ₂ − μs)/(μs I₀)) √(α/ε) ≈ 2.216 √(α/ε) for glass beads.

**Poiseuille channel** (Sect. 5, no gravity): grains between two fixed walls pushed by a pressure
gradient K < 0. τ* = β²(1/2 − y*), velocity scale √(−K H/ρs).

| number | definition | meaning |
|---|---|---|
| β | √(−K H / P0) | pressure gradient over the confining pressure |
| √(2μs) | | flow threshold: below it the channel is static |
| √(2μ₂) | | full law only: no steady state at or above it |
| y_c | 1/2 − μs/β² | yield line; the plug occupies y_c < y* < 1 − y_c |
| plug half-width | μs/β² (units of H) | in (μs/(2μ₂), 1/2] for the full law |
| u*_max | Eq. 28 (full), Eq. 30 with its sign corrected (linearised) | plug velocity |

**Physical units**: in SI mode the numbers follow from U0 [m/s], P0 [Pa], H [m], d [m],
ρs [kg/m³], Φ, g [m/s²] (plane shear) or K [Pa/m] (channel); Λ = H/d is shared.
"""
