"""The progress bar of a long call (``progress=True``): tqdm's where tqdm
is installed (in Jupyter, its notebook widget), else a line on standard
error that redraws itself. The extension calls ``update`` about every 50 ms
and ``close`` once, with the counts done so far and in all."""

from __future__ import annotations

import sys
import time
from typing import Any


class Bar:
    def __init__(self, what: str) -> None:
        self._what = what
        self._bar: Any = None
        self._start = time.monotonic()
        self._width = 0
        try:
            from tqdm.auto import tqdm  # type: ignore[import-untyped, unused-ignore]
        except ImportError:
            return
        self._bar = tqdm(desc=what, total=None, leave=False)

    def update(self, done: int, total: int) -> None:
        if self._bar is not None:
            if total and self._bar.total != total:
                self._bar.total = total
            self._bar.n = done
            self._bar.refresh()
            return
        elapsed = time.monotonic() - self._start
        of = f"/{total}" if total else ""
        line = f"{self._what}: {done}{of}, {elapsed:.1f} s"
        pad = max(0, self._width - len(line))
        self._width = len(line)
        sys.stderr.write("\r" + line + " " * pad)
        sys.stderr.flush()

    def close(self, done: int, total: int) -> None:
        if self._bar is not None:
            self.update(done, total)
            self._bar.close()
            return
        if self._width:
            # the line is cleared: a finished call leaves no bar behind
            sys.stderr.write("\r" + " " * self._width + "\r")
            sys.stderr.flush()
