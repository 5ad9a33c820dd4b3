"""Progress of long work on stderr: a tqdm bar on a terminal, plain periodic lines with an ETA elsewhere.

A progress callback is called as ``progress(done, total)`` by the library (grid points of a polar,
variants of a batch, boats of a comparison, certificates of an import); it never changes results.
On a terminal it drives a ``tqdm`` bar (rate and ETA included); when stderr is a file or a pipe
(CI logs, ``2> log``) it prints one line at the start, then at most one every ``interval`` seconds,
and one at the end, e.g. ``solving: 120/600 points (20%), 0:12 elapsed, ETA 0:48``.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from typing import TextIO

#: seconds between two plain progress lines when stderr is not a terminal
PLAIN_INTERVAL_S = 10.0


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    h, m = divmod(s, 3600)
    return f"{h}:{m // 60:02d}:{m % 60:02d}" if h else f"{m // 60}:{m % 60:02d}"


class PlainProgress:
    """Periodic one-line progress reports with elapsed time and ETA (for logs)."""

    def __init__(self, label: str, unit: str = "items", stream: TextIO | None = None,
                 interval: float = PLAIN_INTERVAL_S, clock: Callable[[], float] = time.monotonic):
        self.label, self.unit, self.stream, self.interval, self.clock = label, unit, stream, interval, clock
        self.start: float | None = None
        self.last: float | None = None

    def line(self, done: int, total: int) -> str:
        elapsed = self.clock() - (self.start or self.clock())
        pct = 100.0 * done / total if total else 100.0
        eta = f", ETA {_clock(elapsed / done * (total - done))}" if 0 < done < total else ""
        return f"{self.label}: {done}/{total} {self.unit} ({pct:.0f}%), {_clock(elapsed)} elapsed{eta}"

    def __call__(self, done: int, total: int) -> None:
        now = self.clock()
        if self.start is None:
            self.start = now
        if self.last is None or done >= total or now - self.last >= self.interval:
            print(self.line(done, total), file=self.stream or sys.stderr, flush=True)
            self.last = now


class BarProgress:
    """A tqdm bar on stderr, closed when ``done`` reaches ``total``."""

    def __init__(self, label: str, unit: str = "items", stream: TextIO | None = None):
        self.label, self.unit, self.stream, self.bar = label, unit, stream, None

    def __call__(self, done: int, total: int) -> None:
        from tqdm import tqdm

        if self.bar is None:
            self.bar = tqdm(total=total, desc=self.label, unit=f" {self.unit}", file=self.stream or sys.stderr,
                            dynamic_ncols=True, leave=True)
        self.bar.update(done - self.bar.n)
        if done >= total:
            self.bar.close()


def _has_tqdm() -> bool:
    try:
        import tqdm  # noqa: F401
    except ImportError:
        return False
    return True


def progress_callback(quiet: bool, label: str, unit: str = "items",
                      stream: TextIO | None = None) -> Callable[[int, int], None] | None:
    """A ``progress(done, total)`` callback for stderr (or ``stream``), or None when ``quiet``."""
    if quiet:
        return None
    out = stream or sys.stderr
    if getattr(out, "isatty", lambda: False)() and _has_tqdm():
        return BarProgress(label, unit, out)
    return PlainProgress(label, unit, out)


def polar_progress(quiet: bool, n_twa: int, label: str = "solving", stream: TextIO | None = None,
                   beat: bool = True, run: bool = True) -> Callable[[int, int], None] | None:
    """Progress of :func:`vpp.solve_polar` in points: it reports finished TWS rows (every sail set at one
    TWS, i.e. ``n_twa`` grid points plus the beat and the run of the table), shown here as points."""
    cb = progress_callback(quiet, label, "points", stream)
    if cb is None:
        return None
    per_row = n_twa + int(beat) + int(run)

    def rows_to_points(done: int, total: int) -> None:
        cb(done * per_row, total * per_row)

    return rows_to_points
