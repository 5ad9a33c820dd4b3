"""Instructions executed inside the compiled NLP libraries on a YD-41 solve, by function (callgrind).

    valgrind --tool=callgrind --callgrind-out-file=/tmp/cg.out .venv/bin/python benchmarks/library_instructions.py
    .venv/bin/python benchmarks/library_instructions.py --summarize /tmp/cg.out

The first command builds the YD-41's libraries into ``$VPP_CACHE_DIR`` where missing
(``VPP_COMPILE=always``), then solves 5 TWS x 16 TWA with every sail set on one process, under
callgrind (about a minute). The second sums ``callgrind_annotate``'s self cost per function of the
libraries, with CasADi's generated functions (``f<N>``) taken together. Instruction counts are the
same from run to run whatever else the machine is doing, which wall times on this machine are not.
"""

from __future__ import annotations

import argparse
import collections
import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def solve() -> None:
    os.environ.setdefault("VPP_COMPILE", "always")
    import vpp

    boat = vpp.load_boat(ROOT / "configs" / "yd41.yaml")
    vpp.solve_polar(boat, tws=[8], twa=[60], jobs=1)  # build (or load) the libraries first
    p = vpp.solve_polar(boat, tws=list(range(4, 21, 4)), twa=list(range(30, 181, 10)), jobs=1)
    print(f"{p.meta['solver']['solves']} solves, {p.n_failed} failed points")


def summarize(path: Path) -> None:
    out = subprocess.run(["callgrind_annotate", str(path)], capture_output=True, text=True, check=True).stdout
    cost: collections.Counter = collections.Counter()
    for line in out.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\(.*?\)\s+\S*:(\S+)\s+\[(\S*vpp_nlp_\w+\.so)\]", line)
        if m:
            name = re.sub(r"^vpp_nlp_[0-9a-f]+_", "", m.group(2))
            name = re.sub(r"\.(constprop|part|isra).*", "", name)
            cost["f<N> (generated code)" if re.fullmatch(r"f\d+", name) else name] += int(m.group(1).replace(",", ""))
    total = sum(cost.values())
    if not total:
        sys.exit(f"{path}: no function of a vpp_nlp_*.so library in callgrind_annotate's output")
    for name, n in cost.most_common(12):
        print(f"{n / 1e6:9.1f} M  {100 * n / total:5.1f} %  {name}")
    print(f"{total / 1e6:9.1f} M  in the libraries")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--summarize", type=Path, help="a callgrind output file to summarise instead of solving")
    a = ap.parse_args()
    summarize(a.summarize) if a.summarize else solve()
