import os
from typing import Any, Optional, Sequence, Union, final

import numpy.typing as npt

__version__: str
__all__ = ["ArrowTable", "Case", "Table", "__version__", "figure", "load", "presets"]

def presets() -> list[str]:
    """The presets shipped in the program, by name."""

def load(name_or_path: str) -> Case:
    """A preset by name or a RON file's path; ValueError as the CLI words it."""

def figure(
    output: Union[str, "os.PathLike[str]"],
    figure: Optional[str] = None,
    *,
    case: Union[Case, str, None] = None,
    branches: bool = False,
    trace: Optional[float] = None,
    orbits: bool = False,
    map: Optional[str] = None,
    basins: Optional[float] = None,
    stability: bool = False,
    waterfall: bool = False,
    direction: str = "up",
    signal: str = "f",
    orders: float = ...,  # 6
    omega: Optional[tuple[float, float, float]] = None,
    size: tuple[int, int] = ...,  # (800, 560)
    metric: Optional[str] = None,
    units: Optional[str] = None,
    dpi: Optional[int] = None,
    font_size: Optional[float] = None,
    legend: Optional[str] = None,
    data: Union[str, "os.PathLike[str]", None] = None,
    format: Optional[str] = None,
    p: Optional[tuple[float, float, float]] = None,
    v: Optional[tuple[float, float, float]] = None,
    samples: Optional[int] = None,
    seed: int = 1,
    follow_periods: int = 120,
    threads: Optional[int] = None,
    progress: bool = False,
    **settings: Union[float, str],
) -> None:
    """`hypoid figure`'s figure written to `output` (svg, png, pdf) atomically,
    byte for byte the CLI's; a paper figure (`"fig05"`) or `case` (a Case or
    a preset's name); ValueError naming the keywords for a refused request."""

@final
class Case:
    @property
    def name(self) -> str: ...
    @property
    def title(self) -> str: ...
    @property
    def params(self) -> dict[str, Union[float, str]]:
        """`model` and every numeric parameter by name."""
    def with_(self, **changes: Union[float, str]) -> Case:
        """A copy with parameters changed; ValueError for a bad one."""
    def sweep(
        self,
        omega: Optional[tuple[float, float, float]] = None,
        direction: str = "both",
        method: str = "shoot",
        progress: bool = False,
        units: str = "model",
        **settings: Union[float, str],
    ) -> Table:
        """Both sweeps (or "up" / "down") over (from, to, step): `hypoid sweep`'s columns.

        `settings`: the CLI's solver flags by name (rtol, settle, settle_first,
        settle_tol, max_periods, shoot_max_periods, transient_max_periods,
        measure, max_evals, down_start)."""
    def trace(
        self,
        omega: float,
        periods: int = 3,
        samples: int = 200,
        progress: bool = False,
        units: str = "model",
        **settings: Union[float, str],
    ) -> Table:
        """The steady state's time history at omega: `hypoid trace`'s columns t, p, v, f."""
    def waterfall(
        self,
        omega: Optional[tuple[float, float, float]] = None,
        direction: str = "both",
        signal: str = "f",
        orders: float = 6.0,
        progress: bool = False,
        units: str = "model",
        **settings: Union[float, str],
    ) -> Table:
        """Every mesh order's amplitude at every point: `hypoid waterfall`'s columns."""
    # the basin commands and the map
    def attractors(
        self,
        omega: float,
        p: Optional[tuple[float, float, float]] = None,
        v: Optional[tuple[float, float, float]] = None,
        samples: Optional[int] = None,
        seed: int = 1,
        follow_periods: int = 120,
        threads: Optional[int] = None,
        progress: bool = False,
    ) -> Table:
        """Every attractor at omega in a box (p, v: (from, to, step); None: around the known motions): `hypoid attractors`'s rows."""
    def basins(
        self,
        omega: float,
        p: Optional[tuple[float, float, float]] = None,
        v: Optional[tuple[float, float, float]] = None,
        follow_periods: int = 120,
        threads: Optional[int] = None,
        progress: bool = False,
    ) -> Table:
        """Each node of the grid of initial states and its attractor: `hypoid basins`'s cells; `.attractors` the attractors."""
    def stability(
        self,
        omega: Optional[tuple[float, float, float]] = None,
        p: Optional[tuple[float, float, float]] = None,
        v: Optional[tuple[float, float, float]] = None,
        samples: int = 1000,
        seed: int = 1,
        follow_periods: int = 120,
        threads: Optional[int] = None,
        progress: bool = False,
    ) -> Table:
        """Each attractor's share of the same random states at every omega: `hypoid stability`'s rows."""
    def map(
        self,
        y: Union[str, tuple[str, float, float, float]],
        x: Optional[tuple[float, float, float]] = None,
        threads: Optional[int] = None,
        progress: bool = False,
        units: str = "model",
        **settings: Union[float, str],
    ) -> Table:
        """Both sweeps at each value of y ("rk=0.25:2:0.05") over x = omega's (from, to, step): `hypoid map`'s rows."""
    # continuation
    def branches(
        self,
        param: str = "omega",
        lo: Optional[float] = None,
        hi: Optional[float] = None,
        omega: Optional[float] = None,
        max_step: Optional[float] = None,
        ends_only: bool = False,
        max_points: int = ...,  # 5000, the CLI's
        rtol: float = ...,  # 1e-8
        max_evals: int = ...,  # 2e10
        progress: bool = False,
        units: str = "model",
    ) -> Table:
        """Every branch through param's range lo..hi: `hypoid continue`'s columns; `.events`
        its --events columns. ValueError naming the keyword; nothing to continue or the
        budget reached: the table (empty, or as traced) and a UserWarning."""
    def boundaries(
        self,
        param: str,
        lo: float,
        hi: float,
        kinds: Sequence[str] = ...,  # fold, period_doubling, grazing
        max_step: Optional[float] = None,
        max_evals: int = ...,  # 2e10
        progress: bool = False,
    ) -> Table:
        """The ω-branches' events continued in param from lo to hi: `hypoid boundaries`'
        columns; `.events` its --events columns (codim-2 points and curve ends)."""

@final
class Table:
    @property
    def columns(self) -> list[str]: ...
    @property
    def meta(self) -> Optional[dict[str, Any]]:
        """What made it, as the CLI's JSON `meta`."""
    @property
    def parts(self) -> dict[str, Table]:
        """The tables that come with it (a continuation's events, say)."""
    def to_numpy(self) -> dict[str, npt.NDArray[Any]]:
        """The columns as read-only numpy arrays."""
    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame (pandas imported here)."""
    def to_polars(self) -> Any:
        """The columns as a polars DataFrame (polars imported here)."""
    def to_arrow(self) -> ArrowTable:
        """The columns in Arrow's layout, with the Arrow PyCapsule protocol."""
    def __arrow_c_stream__(self, requested_schema: Optional[object] = None) -> object: ...
    def __getattr__(self, name: str) -> Table:
        """A part by name: `table.events`."""
    def __len__(self) -> int: ...
    def __getitem__(self, name: str, /) -> npt.NDArray[Any]: ...

@final
class ArrowTable:
    """A table's columns for any Arrow reader: pyarrow.table(x), polars.DataFrame(x)."""
    def __arrow_c_schema__(self) -> object: ...
    def __arrow_c_array__(
        self, requested_schema: Optional[object] = None
    ) -> tuple[object, object]: ...
    def __arrow_c_stream__(self, requested_schema: Optional[object] = None) -> object: ...
    def __len__(self) -> int: ...
