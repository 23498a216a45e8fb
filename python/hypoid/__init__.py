"""Hypoid gear dynamics from Python: the program's core itself, with no
subprocess and no CSV between.

>>> import hypoid
>>> case = hypoid.load("fig03")
>>> sweep = case.sweep(omega=(0.5, 1.2, 0.01))
>>> arrays = sweep.to_numpy()   # the columns of `hypoid sweep`'s CSV
"""

from ._hypoid import ArrowTable, Case, Table, __version__, figure, load, presets

__all__ = ["ArrowTable", "Case", "Table", "__version__", "figure", "load", "presets"]
