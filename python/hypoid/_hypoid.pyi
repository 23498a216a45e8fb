from typing import Any, Optional, Union

import numpy.typing as npt

__version__: str

def presets() -> list[str]:
    """The presets shipped in the program, by name."""

def load(name_or_path: str) -> Case:
    """A preset by name or a RON file's path; ValueError as the CLI words it."""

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
    # --- hb ---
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
    ) -> Table:
        """Both sweeps at each value of y ("rk=0.25:2:0.05") over x = omega's (from, to, step): `hypoid map`'s rows."""
    # --- end hb ---

class Table:
    @property
    def columns(self) -> list[str]: ...
    def to_numpy(self) -> dict[str, npt.NDArray[Any]]:
        """The columns as read-only numpy arrays."""
    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame (pandas imported here)."""
    def __len__(self) -> int: ...
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
