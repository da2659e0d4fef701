"""corners: provably complete unsafe regions for convex vehicles, at Rust speed.

The active-corners method (Khetarpal, Tang & Jeannin) turns a vehicle polygon moving along a
piecewise trajectory into a quantifier-free formula ``unsafe(xo, yo)`` that holds exactly where
an obstacle would be touched; NASA's detectors decide point-versus-moving-polygon conflicts.

    >>> import corners
    >>> spec = corners.load("examples/uav.corners")         # or corners.parse(text)
    >>> f = spec.region()                                   # a Formula (set parameters as keywords)
    >>> f.is_unsafe(0.0, 10.0)                              # floats -> bool
    True

- ``corners.load(path)`` / ``corners.parse(text)``: a :class:`Spec` (``.corners``) or, for a
  ``.json`` formula, its :class:`Formula`.
- ``Spec.region(**values)``: generate the region, parameters set to numbers or expression strings.
- ``Formula.is_unsafe(xo, yo, **params)``: floats or NumPy float64 arrays (GIL released, batches
  over all cores); the verdicts of ``corners check``.
- ``Formula.to_sympy()``, ``.latex()``, ``.mathematica()``, ``.rust()``, ``.sympy()``, ``.json()``,
  ``.stats``, ``.plot(ax=None)``.
- ``corners.from_sympy(trajectory, vehicle, domain=None, obstacle=None)``: a :class:`Spec` from
  SymPy objects (``Piecewise`` trajectories, ``Interval`` domains, ``Polygon`` vehicles).
- ``corners.detect``: the NASA detectors of ``corners call``.
- Errors: :class:`SpecError` (with ``line``, ``column``, ``caret``), :class:`RegionError`,
  ``ValueError`` for bad detector input.
"""

from . import detect
from ._corners import (
    SYMPY_ROOT_HELPER,
    Formula,
    RegionError,
    Spec,
    SpecError,
    __version__,
    load,
    parse,
)
from ._sympy import from_sympy, lambdify_modules, spec_text

__all__ = [
    "Formula",
    "RegionError",
    "Spec",
    "SpecError",
    "SYMPY_ROOT_HELPER",
    "__version__",
    "detect",
    "from_sympy",
    "lambdify_modules",
    "load",
    "parse",
    "spec_text",
]
