"""Cost of the YD-41 polar in waves against the calm one, both warm (compiled libraries cached, a first
solve of each done and discarded), for each added-resistance model.

Run: nice -n 10 .venv/bin/python benchmarks/waves_polar_cost.py [--repeats 2]   (prints a Markdown table;
the machine's load average is printed beside it, as the timings depend on it)
"""

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import vpp  # noqa: E402
from vpp.waves.added_resistance import MODELS  # noqa: E402
from vpp.waves.polar_term import Waves  # noqa: E402
from vpp.waves.spectra import SeaState  # noqa: E402

SEA = SeaState(1.0, 4.5)  #: JONSWAP Hs 1 m, Tp 4.5 s, from the wind


def timed(boat, waves, repeats: int) -> tuple[float, str]:
    """(best wall time [s] of ``repeats`` warm solves, "failed / no way" point counts of the last)."""
    vpp.solve_polar(boat, waves=waves)  # warm-up: compiles or loads the cached library, builds the table
    best, failed = float("inf"), ""
    for _ in range(repeats):
        t0 = time.perf_counter()
        p = vpp.solve_polar(boat, waves=waves)
        best = min(best, time.perf_counter() - t0)
        st = p.table["status"]
        failed = f"{int((~st.isin(['ok', 'no_way'])).sum())} / {int((st == 'no_way').sum())}"
    return best, failed


def lines(repeats: int = 2) -> list[str]:
    """The Markdown table of the warm polar times, with the load average before and after."""
    boat = vpp.load_boat(ROOT / "configs" / "yd41.yaml")
    calm, calm_failed = timed(boat, None, repeats)
    out = [f"Load average {os.getloadavg()[0]:.2f} (2 cores) before; best of {repeats} warm polars.", "",
           "| case | warm polar s | failed / no-way points | ratio to calm | target <= 1.5 |", "|---|---|---|---|---|",
           f"| calm | {calm:.1f} | {calm_failed} | 1.00 | – |"]
    for model in MODELS:
        t, failed = timed(boat, Waves(sea=SEA, model=model), repeats)
        out.append(f"| waves, {model} | {t:.1f} | {failed} | {t / calm:.2f} | {'met' if t / calm <= 1.5 else 'missed'} |")
    return out + ["", f"Load average {os.getloadavg()[0]:.2f} after.", ""]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=2)
    print("\n".join(lines(ap.parse_args().repeats)))


if __name__ == "__main__":
    main()
