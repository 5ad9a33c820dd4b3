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

The two numbers are a numerical rule, not physics, chosen on the all-sets polars of the four
``configs/`` boats and the first 60 boats of the seeded ORC 400 sample, and checked on the whole
sample (``benchmarks/set_skipping.py``, ``benchmarks/orc_accuracy.py``). A set's deficit at a fixed
TWA shrinks by up to ~0.02 per knot of TWS on the 60 boats. A first choice of 0.015 per kn plus 0.02
missed one point of the 36,000 of the ORC sample: a gennaker 7.2 % slower than the spinnaker at
4 kn, TWA 110, and 1.6 % faster at 6 kn (a swing of 0.044 per kn in the lightest air), skipped
there. 0.02 per kn plus 0.04 solves it, and would have missed nothing on the 60 boats, for 12 %
fewer solves instead of 15 %. ``solve_polar(every_set=True)`` (``vpp polar --every-set``) solves
every set at every point, e.g. for each set's full curve.
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping

from vpp.util.units import KNOT

#: a set is skipped where it lost by more than this share of the winner's speed (VMG), plus ...
DEFICIT_MARGIN = 0.04
#: ... this share per m/s of TWS between the row it lost in and this one (0.02 per knot)
DEFICIT_RATE = 0.02 / KNOT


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

    >>> sorted(skipped({("A5", "run"): 0.19, ("A2", "run"): 0.0, ("upwind", "run"): 0.07}, 2 * KNOT))
    [('A5', 'run')]
    """
    limit = DEFICIT_MARGIN + DEFICIT_RATE * abs(tws_step)
    return {k for k, d in previous.items() if d > limit}
