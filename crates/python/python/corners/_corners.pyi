"""Type stubs of the native module corners._corners (see corners/__init__.py)."""

from os import PathLike
from typing import Any, Dict, List, Optional, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
SYMPY_ROOT_HELPER: str

class SpecError(Exception):
    """A spec, an expression or a parameter value was rejected (the CLI's message)."""

    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    width: Optional[int]
    source_line: Optional[str]
    caret: Optional[str]

class RegionError(Exception):
    """The unsafe region could not be generated or evaluated (the CLI's message)."""

Value = Union[int, float, str, Any]  # Any: a SymPy expression

class Spec:
    """A parsed `.corners` spec."""

    @property
    def params(self) -> List[str]:
        """The parameter names still free, in declaration order."""
    @property
    def file(self) -> str:
        """The file name the spec was read from."""
    @property
    def source(self) -> str:
        """The source text the spec was parsed from."""
    def region(self, **values: Value) -> Formula:
        """The unsafe region with the given parameters set."""

class Formula:
    """A generated unsafe region `unsafe(xo, yo)`."""

    @property
    def params(self) -> List[str]:
        """The parameters still free, in declaration order."""
    @property
    def assumptions(self) -> List[Tuple[str, List[str]]]:
        """The declared assumptions of the free parameters, as SymPy source."""
    @property
    def stats(self) -> Dict[str, int]:
        """Sizes of the region, as `corners region --stats` prints them."""
    @property
    def window(self) -> Tuple[float, float, float, float]:
        """A window `(xmin, xmax, ymin, ymax)` around the region."""
    @property
    def file(self) -> str:
        """The file the formula comes from."""
    @overload
    def is_unsafe(self, xo: float, yo: float, *, conservative: bool = ..., threads: Optional[int] = ..., **params: float) -> bool: ...
    @overload
    def is_unsafe(self, xo: npt.NDArray[np.float64], yo: npt.NDArray[np.float64], *, conservative: bool = ..., threads: Optional[int] = ..., **params: float) -> npt.NDArray[np.bool_]: ...
    def text(self) -> str:
        """The formula in the spec language's syntax."""
    def latex(self, standalone: bool = ...) -> str:
        """LaTeX: a display-math body, or a complete document."""
    def mathematica(self) -> str:
        """A Wolfram Language module with a RegionPlot line."""
    def rust(self, fn_name: str = ...) -> str:
        """A self-contained Rust module with `is_unsafe`."""
    def sympy(self) -> str:
        """SymPy source of the formula."""
    def json(self) -> str:
        """The serde form (`corners region --format json`)."""
    def program(self) -> str:
        """The compiled register program (`--format program`)."""
    def to_sympy(self, symbols: Optional[Dict[str, Any]] = ...) -> Any:
        """The formula as a SymPy Boolean."""
    def plot(self, ax: Any = ..., window: Optional[Tuple[float, float, float, float]] = ...) -> Any:
        """Draw the region on a matplotlib axis; returns the axis."""
    def figure_data(self, window: Optional[Tuple[float, float, float, float]] = ...) -> Dict[str, Any]:
        """What `plot` draws, in data coordinates."""

def load(path: Union[str, PathLike[str]]) -> Union[Spec, Formula]:
    """Read a spec (`.corners`) or a generated formula (`.json`)."""

def parse(text: str, file: str = ...) -> Spec:
    """Parse spec text into a Spec."""

def formula_from_state(state: str) -> Formula:
    """Rebuild a pickled Formula (internal)."""

Vector = Any  # a sequence of two numbers
Polygon = Any  # a sequence of vectors, counterclockwise

def quad_min_le_d(a: float, b: float, c: float, bound: float) -> bool: ...
def quad_min_box_le_d(a: float, b: float, c: float, d: float, e: float, f: float, bound: float) -> bool: ...
def near_edge(pi: Vector, pj: Vector, s: Vector, buff: float) -> bool: ...
def definitely_outside(poly: Polygon, s: Vector, buff: float) -> bool: ...
def definitely_inside(poly: Polygon, s: Vector, buff: float) -> bool: ...
def segments_close(c: Vector, d: Vector, e: Vector, f: Vector, buff: float) -> bool: ...
def detect_same_2d(t: float, s: Vector, v: Vector, poly: Polygon, vel: Vector, buff: float) -> bool: ...
def edge_detect(t: float, s: Vector, v: Vector, pi: Vector, pj: Vector, vi: Vector, vj: Vector, f: float) -> bool: ...
def detect_diff_2d(t: float, s: Vector, v: Vector, poly: Polygon, vels: Polygon, f: float, buff: float) -> bool: ...
def well_formed(poly: Polygon, buff: float, kappa: float) -> bool: ...
def detect_3d(t: float, s: Vector, v: Vector, sz: float, vz: float, poly: Polygon, vels: Polygon, pmin: float, pmax: float, vsp: float, buff: float, f: float) -> bool: ...
def detect_exit_3d(t: float, s: Vector, v: Vector, sz: float, vz: float, poly: Polygon, vels: Polygon, pmin: float, pmax: float, vsp: float, buff: float, f: float) -> bool: ...
def conflict_intervals(t: float, s: Vector, v: Vector, sz: float, vz: float, poly: Polygon, vels: Polygon, pmin: float, pmax: float, vsp: float, buff: float, f: float) -> List[Tuple[float, float]]: ...
