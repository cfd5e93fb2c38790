"""muI_core: exact steady solutions of the mu(I) rheology of dense granular flows.

Plane shear with gravity, pressure-driven (Poiseuille) flow, the critical
height of the sheared layer, packing fraction and the Bingham (linearised)
comparison, after Tankeo, Richard & Canot, Granular Matter 15, 881 (2013);
the inclined plane (Bagnold profile) and where mu(I) is ill-posed (Barker et
al. 2015); beside them the nonlocal granular fluidity model (creep, size effects,
h_stop) and start-up and stopping in time. numpy and scipy only.

>>> from muI_core import plane_shear, poiseuille, lambda_critical
>>> plane_shear(Lambda=20.0, alpha=0.01, epsilon=0.01).regime
'localized'
"""

# Each public module's ``__all__`` is the one list of what it exports; the package re-exports
# them, grouped by concern, and of critical_height only the names imported below. The modules
# are bound as ``_name`` since the package's ``plane_shear`` (etc.) is the function.
from . import configurations as _configurations
from . import errors as _errors
from . import flow_rules as _flow_rules
from . import inclined_plane as _inclined_plane
from . import nonlocal_fluidity as _nonlocal_fluidity
from . import plane_shear as _plane_shear
from . import poiseuille as _poiseuille
from . import rheology as _rheology
from . import transient as _transient
from . import units as _units
from . import well_posedness as _well_posedness
from .configurations import *  # noqa: F403
from .critical_height import LAMBDA_CRITICAL_FIT_A, lambda_critical, lambda_critical_approx
from .errors import *  # noqa: F403
from .flow_rules import *  # noqa: F403
from .inclined_plane import *  # noqa: F403
from .nonlocal_fluidity import *  # noqa: F403
from .plane_shear import *  # noqa: F403
from .poiseuille import *  # noqa: F403
from .rheology import *  # noqa: F403
from .transient import *  # noqa: F403
from .units import *  # noqa: F403
from .well_posedness import *  # noqa: F403

__version__ = "0.1.0"

__all__ = [
    *_rheology.__all__,
    *_errors.__all__,
    # local steady configurations and their registry
    *_configurations.__all__,
    *_plane_shear.__all__,
    *_poiseuille.__all__,
    *_inclined_plane.__all__,
    "LAMBDA_CRITICAL_FIT_A",
    "lambda_critical",
    "lambda_critical_approx",
    *_units.__all__,
    *_flow_rules.__all__,
    *_well_posedness.__all__,
    *_nonlocal_fluidity.__all__,
    *_transient.__all__,
]
