"""Progress of long work on stderr: a tqdm bar on a terminal, plain periodic lines with an ETA elsewhere.

A progress callback is called as ``progress(done, total)`` by the library (grid points of a polar,
variants of a batch, boats of a comparison, certificates of an import); it never changes results.
A polar reports once before it starts (``0``, so the clock and the ETA count from the start) and then
per solved TWS row, in this process or in forked workers (:func:`row_progress`, :func:`row_done`).
On a terminal it drives a ``tqdm`` bar (rate and ETA included); when stderr is a file or a pipe
(CI logs, ``2> log``) it prints one line at the start, then at most one every ``interval`` seconds,
and one at the end, e.g. ``solving: 120/600 points (20%), 0:12 elapsed, ETA 0:48``.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_EXCEPTION, Future, wait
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
    """Progress of :func:`vpp.solve_polar` in points: it reports each finished TWS row (every sail set at
    one TWS, i.e. ``n_twa`` grid points plus the beat and the run of the table), shown here as points,
    with the ETA from the rows done."""
    cb = progress_callback(quiet, label, "points", stream)
    if cb is None:
        return None
    per_row = n_twa + int(beat) + int(run)

    def rows_to_points(done: int, total: int) -> None:
        cb(done * per_row, total * per_row)

    return rows_to_points


#: seconds between two looks at the workers' row count while they solve
POLL_S = 0.25


class RowCounter:
    """Rows solved so far, counted in a shared integer that forked workers inherit; reports to
    ``progress`` from the process that made it (directly for its own rows, by polling for the workers')."""

    def __init__(self, progress: Callable[[int, int], None], total: int):
        self.progress, self.total, self.owner = progress, total, os.getpid()
        fork = "fork" in mp.get_all_start_methods()  # the sweep's workers are forked where they can be
        self.count = (mp.get_context("fork") if fork else mp.get_context()).Value("i", 0)
        self.reported = 0

    def tick(self) -> None:
        with self.count.get_lock():
            self.count.value += 1
        if os.getpid() == self.owner:
            self.report()

    def report(self) -> None:
        done = min(self.count.value, self.total)
        if done != self.reported:
            self.reported = done
            self.progress(done, self.total)

    def wait(self, futures: Sequence[Future]) -> None:
        """Report the workers' rows until every future is done (or one raised)."""
        while True:
            finished, pending = wait(futures, timeout=POLL_S, return_when=FIRST_EXCEPTION)
            self.report()
            if not pending or any(f.exception() is not None for f in finished):
                return

    def finish(self) -> None:
        """Every row is done: report the total and stop listening to :func:`row_done`."""
        global _ACTIVE
        self.count.value = self.total
        self.report()
        if _ACTIVE is self:
            _ACTIVE = None


class _NoRows:
    """The counter of a solve nobody watches."""

    def wait(self, futures: Sequence[Future]) -> None:
        return None

    def finish(self) -> None:
        return None


_ACTIVE: RowCounter | None = None


def row_progress(progress: Callable[[int, int], None] | None, total: int) -> RowCounter | _NoRows:
    """Start counting the ``total`` rows of a polar: report ``progress(0, total)`` now (the clock and the
    ETA count from here), then one call per :func:`row_done` (from this process, or from forked workers
    while :meth:`RowCounter.wait` polls), and the total at :meth:`RowCounter.finish`. The counter is the
    one :func:`row_done` reaches until then (it replaces any left by a solve that raised)."""
    global _ACTIVE
    _ACTIVE = RowCounter(progress, total) if progress is not None else None
    if _ACTIVE is None:
        return _NoRows()
    progress(0, total)
    return _ACTIVE


def row_done() -> None:
    """One TWS row of the polar being solved is done (a no-op when nothing listens)."""
    if _ACTIVE is not None:
        _ACTIVE.tick()
