from typing import Any, Optional, Sequence, Union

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
    # --- HA ---
    def branches(
        self,
        param: str = "omega",
        lo: Optional[float] = None,
        hi: Optional[float] = None,
        omega: Optional[float] = None,
        max_step: Optional[float] = None,
        ends_only: bool = False,
        max_points: int = 5000,
        rtol: float = 1e-8,
        max_evals: int = 20_000_000_000,
        progress: bool = False,
    ) -> Table:
        """Every branch through param's range lo..hi: `hypoid continue`'s columns; `.events`
        its --events columns. ValueError naming the keyword; nothing to continue or the
        budget reached: the table (empty, or as traced) and a UserWarning."""
    def boundaries(
        self,
        param: str,
        lo: float,
        hi: float,
        kinds: Sequence[str] = ("fold", "period_doubling", "grazing"),
        max_step: Optional[float] = None,
        max_evals: int = 20_000_000_000,
        progress: bool = False,
    ) -> Table:
        """The ω-branches' events continued in param from lo to hi: `hypoid boundaries`'
        columns; `.events` its --events columns (codim-2 points and curve ends)."""
    # --- end HA ---

class Table:
    @property
    def columns(self) -> list[str]: ...
    def to_numpy(self) -> dict[str, npt.NDArray[Any]]:
        """The columns as read-only numpy arrays."""
    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame (pandas imported here)."""
    def __len__(self) -> int: ...
    def __getitem__(self, name: str) -> npt.NDArray[Any]: ...
