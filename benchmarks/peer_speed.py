"""Side by side with the peer: Python-VPP (PyPI ``python-vpp``) and ``vpp`` on the peer's YD-41 grid.

The peer's ``runVPP.py`` case (YD-41 with main, J1, A2 and A5; 9 TWS 4-20 kn x 31 TWA 30-180 deg) is
run in a virtual environment of its own (``--peer-venv``, default ``benchmarks/out/peer_venv``, created
with ``pip install python-vpp`` when absent), and ``vpp polar configs/yd41.yaml`` on the same grid
(all default outputs, the optimum beat and run included), in one run. Reported:

* whole process: shell wall time of each program from start to exit (the peer's ``runVPP.py``: solve,
  ``results.json`` and its two plots; ``vpp polar``: solve, CSV, table, JSON and PNG), ``vpp`` once on
  CasADi's virtual machine (``VPP_COMPILE=never``) and once compiled (libraries cached beforehand; the
  run that compiles them is reported separately as the first run);
* solve only: the peer's ``VPP.run()`` and ``vpp.solve_polar`` (one process), timed inside each; for
  compiled vpp twice, a first call that imports vpp.solve and pandas on the clock, and one with those
  imported before it starts (the peer's script imports its package before its clock starts);
* the ratios and ``os.getloadavg()`` before and after (the figures mean little on a busy machine).

Both programs start from compiled bytecode: pip compiled the peer's package when it installed it, and
vpp's sources are compiled here first (``compileall``), as an installed package's would be. An editable
install run with ``PYTHONDONTWRITEBYTECODE`` set never writes them, and would compile vpp's sources
at every start (0.04-0.07 s of a run on this machine).

Skips with a message (exit 0) when the peer cannot be installed.

Run:  .venv/bin/python benchmarks/peer_speed.py [--repeat N] [--peer-venv DIR] [--cache DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "out"
TWS_KN = "4:20:2"  # the peer's np.arange(4, 22, 2)
TWA_DEG = "30:180:5"  # the peer's np.linspace(30, 180, 31)

#: the peer's runVPP.py (marinlauber/Python-VPP) for the installed package, timing VPP.run() inside
PEER_SCRIPT = """
import json, sys, time
import numpy as np
from python_vpp import VPP, Jib, Keel, Kite, Main, Rudder, Yacht

YD41 = Yacht(Name="YD41", Lwl=11.90, Vol=6.05, Bwl=3.18, Tc=0.4, WSA=28.20, Tmax=2.30, Amax=1.051, Mass=6500,
             Ff=1.5, Fa=1.5, Boa=4.2, Loa=12.5,
             App=[Keel(Cu=1.00, Cl=0.78, Span=1.90), Rudder(Cu=0.48, Cl=0.22, Span=1.15)],
             Sails=[Main("MN1", P=16.60, E=5.60, Roach=0.1, BAD=1.0), Jib("J1", I=16.20, J=5.10, LPG=5.40, HBI=1.8),
                    Kite("A2", area=150.0, vce=9.55), Kite("A5", area=75.0, vce=2.75)])
vpp = VPP(Yacht=YD41)
vpp.set_analysis(tws_range=np.arange(4.0, 22.0, 2.0), twa_range=np.linspace(30.0, 180.0, 31))
t0 = time.perf_counter()
vpp.run()
solve = time.perf_counter() - t0
vpp.write("results")
vpp.polar(3, True)
vpp.SailChart(True)
print("PEER_SOLVE_SECONDS", json.dumps(solve))
"""

#: vpp's solve alone, in one process, on the same grid. With a second argument ``imports-first`` the
#: modules solve_polar imports on first use (vpp.solve, pandas for the tables) are imported before the
#: clock starts, as the peer's script imports its package before timing VPP.run()
VPP_SOLVE = """
import json, sys, time
import vpp
boat = vpp.load_boat(sys.argv[1])
if sys.argv[2:] == ["imports-first"]:
    import pandas, vpp.solve
t0 = time.perf_counter()
p = vpp.solve_polar(boat, tws=list(range(4, 21, 2)), twa=list(range(30, 181, 5)), jobs=1)
wall = time.perf_counter() - t0
print("VPP_SOLVE", json.dumps({"seconds": wall, "points": len(p.table), "failed": p.n_failed,
                               "solves": p.meta["solver"]["solves"]}))
"""


def _load() -> str:
    return "/".join(f"{v:.2f}" for v in os.getloadavg())


def ensure_peer(venv: Path) -> Path | None:
    """The peer venv's python with python-vpp importable, installing it if needed; None if that fails."""
    py = venv / "bin" / "python"
    check = [str(py), "-c", "import python_vpp"]
    if py.exists() and subprocess.run(check, capture_output=True).returncode == 0:
        return py
    print(f"installing python-vpp into {venv} ...", flush=True)
    steps = ([sys.executable, "-m", "venv", "--clear", str(venv)] if not py.exists() else None,
             [str(py), "-m", "pip", "install", "--quiet", "python-vpp"])
    for cmd in filter(None, steps):
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            last = (r.stderr or r.stdout).strip().splitlines()[-1:] or ["no output"]
            print(f"skipped: cannot install the peer into {venv} ({Path(cmd[0]).name} {cmd[1]} {cmd[2]}): {last[0]}")
            return None
    return py if subprocess.run(check, capture_output=True).returncode == 0 else None


CPU: dict[str, list[float]] = {}  #: CPU seconds (user + system, with worker processes) of each timed run


def timed(cmd, env=None, cwd=None, name: str | None = None) -> tuple[float, str]:
    """Wall time [s] of ``cmd`` as a whole process, and its stdout; raises on a non-zero exit. With
    ``name``, its CPU time (children included) is appended to ``CPU[name]``: on a busy machine the CPU
    seconds still compare the work done, where the wall time mostly measures the other users."""
    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd)
    wall = time.perf_counter() - t0
    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if name:
        CPU.setdefault(name, []).append(c1.ru_utime - c0.ru_utime + c1.ru_stime - c0.ru_stime)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} exited {r.returncode}: {r.stderr[-2000:]}")
    return wall, r.stdout


def _tagged(stdout: str, tag: str):
    return json.loads(next(line for line in stdout.splitlines() if line.startswith(tag)).split(" ", 1)[1])


def _source_hash() -> str:
    """The model-source hash (part of every compiled library's key) of the tree ``vpp`` runs from."""
    code = "from vpp.model_options import model_source_hash; print(model_source_hash())"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()


def run_vpp(env: dict, out: Path, name: str | None = None) -> float:
    cmd = [sys.executable, "-m", "vpp.cli", "polar", str(ROOT / "configs" / "yd41.yaml"), "--tws", TWS_KN,
           "--twa", TWA_DEG, "--out", str(out), "--quiet"]
    return timed(cmd, env, name=name)[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=1, help="repeats of each timing (the median is reported)")
    ap.add_argument("--peer-venv", type=Path, default=OUT / "peer_venv")
    ap.add_argument("--cache", type=Path, default=OUT / "vpp_cache", help="VPP_CACHE_DIR for the compiled runs")
    a = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    peer = ensure_peer(a.peer_venv)
    if peer is None:
        return
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(ROOT / "vpp")], check=True)  # see above
    env = os.environ | {"MPLBACKEND": "Agg", "VPP_CACHE_DIR": str(a.cache)}
    sx, compiled = env | {"VPP_COMPILE": "never"}, env | {"VPP_COMPILE": "auto"}
    res = {"load_before": _load(), "cpus": os.cpu_count()}
    print(f"load average before: {res['load_before']} ({os.cpu_count()} CPUs)", flush=True)
    with tempfile.TemporaryDirectory(prefix="vpp-peer-") as tmp:
        tmp = Path(tmp)
        (tmp / "runVPP.py").write_text(PEER_SCRIPT)
        (tmp / "solve.py").write_text(VPP_SOLVE)
        source = _source_hash()
        first = run_vpp(env | {"VPP_COMPILE": "always"}, tmp / "first")  # compiles what is not cached yet
        print(f"vpp first run with --compile (compiles what {a.cache} lacks): {first:.2f} s", flush=True)
        rows = {"peer": [], "peer_solve": [], "vpp_sx": [], "vpp_compiled": [], "vpp_sx_solve": [],
                "vpp_compiled_solve": [], "vpp_compiled_solve_imports_first": []}
        for _ in range(a.repeat):
            wall, out = timed([str(peer), "runVPP.py"], env, cwd=tmp, name="peer")
            rows["peer"].append(wall)
            rows["peer_solve"].append(_tagged(out, "PEER_SOLVE_SECONDS"))
            for name, e in (("vpp_sx", sx), ("vpp_compiled", compiled)):
                rows[name].append(run_vpp(e, tmp / name, name))
                s = _tagged(timed([sys.executable, str(tmp / "solve.py"), str(ROOT / "configs" / "yd41.yaml")],
                                  e)[1], "VPP_SOLVE")
                rows[f"{name}_solve"].append(s["seconds"])
                if name == "vpp_compiled":
                    rows[f"{name}_solve_imports_first"].append(_tagged(timed(
                        [sys.executable, str(tmp / "solve.py"), str(ROOT / "configs" / "yd41.yaml"), "imports-first"],
                        e)[1], "VPP_SOLVE")["seconds"])
                res[f"{name}_points"] = s
            print("  " + ", ".join(f"{k} {v[-1]:.2f} s" for k, v in rows.items()), flush=True)
    med = {k: statistics.median(v) for k, v in rows.items()}
    cpu = {k: statistics.median(v) for k, v in CPU.items()}
    res |= {"first_run_with_compile_s": first, "median_s": med, "runs": rows, "cpu_s": CPU, "load_after": _load()}
    print(f"\npeer grid 9 TWS x 31 TWA (median of {a.repeat}):")
    print(f"  whole process: peer {med['peer']:.2f} s; vpp {med['vpp_sx']:.2f} s SX "
          f"({med['peer'] / med['vpp_sx']:.1f}x), {med['vpp_compiled']:.2f} s compiled "
          f"({med['peer'] / med['vpp_compiled']:.1f}x)")
    print(f"  solve only:    peer {med['peer_solve']:.2f} s; vpp {med['vpp_sx_solve']:.2f} s SX "
          f"({med['peer_solve'] / med['vpp_sx_solve']:.1f}x), {med['vpp_compiled_solve']:.2f} s compiled "
          f"({med['peer_solve'] / med['vpp_compiled_solve']:.1f}x); compiled with vpp.solve and pandas imported "
          f"before the clock starts, as the peer's package is, {med['vpp_compiled_solve_imports_first']:.2f} s "
          f"({med['peer_solve'] / med['vpp_compiled_solve_imports_first']:.1f}x)")
    print(f"  whole process, CPU seconds (workers included): peer {cpu['peer']:.2f}; vpp {cpu['vpp_sx']:.2f} SX "
          f"({cpu['peer'] / cpu['vpp_sx']:.1f}x), {cpu['vpp_compiled']:.2f} compiled "
          f"({cpu['peer'] / cpu['vpp_compiled']:.1f}x)")
    if _source_hash() != source:
        print("  WARNING: the model sources changed during the run (someone edited the tree), so the compiled "
              "runs missed the cache and solved on SX: rerun on a tree nobody is editing")
    print(f"  load average before {res['load_before']}, after {res['load_after']}")
    (OUT / "peer_speed.json").write_text(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
