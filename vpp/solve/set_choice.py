"""Which sail sets a TWS row need not solve: the ones that lost there by a wide margin one TWS before.

A polar reports the fastest sail set per point (the best VMG at beat and run), and most of the solves of
a three-set boat go to sets that lose: on the YD-41's default grid 189 of 299 grid solves. Which set
wins changes slowly with TWS at a fixed TWA (the crossovers move by a few degrees per knot), so the
deficit a set had at the previous TWS bounds the one it has now.

A set is left out at a point (``key``: the grid TWA [rad], or "beat" / "run") when, at the TWS row just
before (solved, not itself skipped), it was slower than the point's fastest set by more than
``DEFICIT_MARGIN + DEFICIT_RATE * (TWS step)`` of that speed (VMG at beat and run). The row's solver
then still solves it wherever no other set converged at that point, so a skipped set never turns a
point into a failure.

The two numbers are a numerical rule, not physics. They were chosen on the full all-sets polars of
the four ``configs/`` boats and 60 ORC certificates (``benchmarks/set_skipping.py``): how fast a
set's deficit at a fixed TWA shrinks per knot of TWS (up to ~0.018 per kn, spinnakers in light air
where a spinnaker's margin over the jib grows quickly) sets the rate, with a margin for the step.
With the rule, no skipped set would have been the fastest by more than 0.005 kn on those boats,
and 15 % of the solves are saved. ``solve_polar(every_set=True)`` (``vpp polar --every-set``) solves
every set at every point, e.g. for each set's full curve.
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping

from vpp.util.units import KNOT

#: a set is skipped where it lost by more than this share of the winner's speed (VMG), plus ...
DEFICIT_MARGIN = 0.02
#: ... this share per m/s of TWS between the row it lost in and this one (0.015 per knot)
DEFICIT_RATE = 0.015 / KNOT


def deficits(scores: Mapping[str, Mapping[Hashable, float]]) -> dict[tuple[str, Hashable], float]:
    """Per (sail set, point key): how much slower the set was than the fastest set at that point, as a
    share of the fastest's score. ``scores``: per set, the converged points' speed [m/s] (grid) or
    VMG [m/s] (beat, run) by key; a point without a positive best score is left out."""
    best: dict[Hashable, float] = {}
    for by_key in scores.values():
        for k, v in by_key.items():
            best[k] = max(best.get(k, v), v)
    return {(s, k): (best[k] - v) / best[k] for s, by_key in scores.items() for k, v in by_key.items()
            if best[k] > 0.0}


def skipped(previous: Mapping[tuple[str, Hashable], float], tws_step: float) -> set[tuple[str, Hashable]]:
    """The (sail set, key) pairs not to solve at this TWS: those whose deficit at the previous row
    (:func:`deficits`), ``tws_step`` [m/s] before, exceeds :data:`DEFICIT_MARGIN` +
    :data:`DEFICIT_RATE` x ``tws_step``.

    >>> sorted(skipped({("A5", "run"): 0.19, ("A2", "run"): 0.0, ("upwind", "run"): 0.04}, 2 * KNOT))
    [('A5', 'run')]
    """
    limit = DEFICIT_MARGIN + DEFICIT_RATE * abs(tws_step)
    return {k for k, d in previous.items() if d > limit}
