import os
from typing import Any, Optional, Union

import numpy.typing as npt

__version__: str

def presets() -> list[str]:
    """The presets shipped in the program, by name."""

def load(name_or_path: str) -> Case:
    """A preset by name or a RON file's path; ValueError as the CLI words it."""

# --- hc ---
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
    orders: float = 6.0,
    omega: Optional[tuple[float, float, float]] = None,
    size: tuple[int, int] = (800, 560),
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
) -> None:
    """`hypoid figure`'s figure written to `output` (svg, png, pdf) atomically,
    byte for byte the CLI's; a paper figure (`"fig05"`) or `case` (a Case or
    a preset's name); ValueError naming the keywords for a refused request."""
# --- end hc ---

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
    ) -> Table:
        """Both sweeps (or "up" / "down") over (from, to, step): `hypoid sweep`'s columns."""
    def trace(self, omega: float, periods: int = 3, samples: int = 200) -> Table:
        """The steady state's time history at omega: `hypoid trace`'s columns t, p, v, f."""
    def waterfall(
        self,
        omega: Optional[tuple[float, float, float]] = None,
        direction: str = "both",
        signal: str = "f",
        orders: float = 6.0,
    ) -> Table:
        """Every mesh order's amplitude at every point: `hypoid waterfall`'s columns."""

class Table:
    @property
    def columns(self) -> list[str]: ...
    def to_numpy(self) -> dict[str, npt.NDArray[Any]]:
        """The columns as read-only numpy arrays."""
    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame (pandas imported here)."""
    def __len__(self) -> int: ...
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
