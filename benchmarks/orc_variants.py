"""Hydrodynamic model variants side by side on a stratified ORC sample, bias by displacement/length class.

Each variant is a set of model options (``vpp.model_options``, passed to ``vpp.solve_polar``) plus,
for the two choices no option reaches (the bare keel regression, the hull-lift position), a patch of
the model module for the duration of its run. Every boat is imported from its
certificate, solved at TWS 6, 10 and 16 kn over the certificate's eight TWA plus beat and run, and
compared with the certificate's polar. The per-boat bias is the mean error over its grid points; the
class figure is the median over the class's boats. Classes: disp / (1025 (0.9 LOA)^3) x 1e3.

Run from the project root (about 3 s per boat and variant on one core)::

    .venv/bin/python benchmarks/orc_variants.py --per-class 12 --variants new,old,te --jobs 2
"""

from __future__ import annotations

import argparse
import contextlib
import json
import multiprocessing as mp
import sys
import time
import warnings
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from benchmarks import orc_accuracy as oa  # noqa: E402

CLASSES = ((0.0, 3.0), (3.0, 4.0), (4.0, 6.0), (6.0, 8.0), (8.0, 99.0))
OUT = ROOT / "benchmarks" / "out" / "variants"


def _keel_defaults(**kw):
    def apply():
        import functools

        from vpp.hydro import appendages as ap

        saved = ap.keel_residuary_resistance_ks1998
        ap.keel_residuary_resistance_ks1998 = functools.partial(saved, **kw)
        return lambda: setattr(ap, "keel_residuary_resistance_ks1998", saved)
    return apply


def _hull_lift_x(fraction):
    def apply():
        from vpp.hydro import forces

        saved = forces.HULL_LIFT_X_FRACTION
        forces.HULL_LIFT_X_FRACTION = fraction
        return lambda: setattr(forces, "HULL_LIFT_X_FRACTION", saved)
    return apply


def _no_patch():
    return lambda: None


def _free_crew_estimated_run():
    """The crew free within its estimated range with the estimated 10 deg stern run (the model before
    the crew was fixed; an ORC import gives no stern run, so ``crew_fore_aft=free`` alone is refused)."""
    def apply():
        import vpp.solve.equilibrium as eqm

        real = eqm.crew_placed
        eqm.crew_placed = lambda boat, _option: boat
        return lambda: setattr(eqm, "crew_placed", real)
    return apply


#: variant name -> (model-option changes, function that patches what no option reaches, returning its undo)
VARIANTS = {
    "new": ({}, _no_patch),
    "old": ({"keel_xcb": "cubic", "hull_influence": "kv2009"}, _keel_defaults(bounded=False)),
    "keel_only": ({"hull_influence": "kv2009"}, _no_patch),
    "te": ({"induced": "dsyhs_te"}, _no_patch),
    "hull_lift_025": ({}, _hull_lift_x(0.25)),
    "hull_lift_040": ({}, _hull_lift_x(0.40)),
    "uncoupled": ({"coupled": False}, _no_patch),
    "free_crew": ({}, _free_crew_estimated_run()),
}


def dl_ratio(record) -> float:
    s = record["boat"]["sizes"]
    return s["displacement"] / (1025.0 * (0.9 * s["loa"]) ** 3) * 1e3


def stratified(records, per_class: int, seed: int = 11) -> list[int]:
    rng = np.random.default_rng(seed)
    dl = np.array([dl_ratio(r) for r in records])
    out = []
    for lo, hi in CLASSES:
        idx = np.flatnonzero((dl >= lo) & (dl < hi))
        out += [int(i) for i in rng.choice(idx, size=min(per_class, idx.size), replace=False)]
    return sorted(out)


def _solve(args):
    variant, idx, record, tws = args
    model, patch = VARIANTS[variant]
    undo = patch()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            r = oa.solve_certificate(idx, record, variant, cache=False, tws_kn=tws, model=model)
    finally:
        undo()
    r["variant"] = variant
    return r


def summarise(results, records) -> pd.DataFrame:
    rows = []
    for r in results:
        g = [p for p in r["rows"] if p["point"] == "grid"]
        err = np.array([100 * (p["our_speed_kn"] / p["orc_speed_kn"] - 1) for p in g], float)
        beat = [p for p in r["rows"] if p["point"] == "beat"]
        rows.append({"variant": r["variant"], "index": r["index"], "type": r["type"],
                     "dl": dl_ratio(records[r["index"]]), "bias_pct": np.nanmean(err) if err.size else np.nan,
                     "mae_pct": np.nanmean(np.abs(err)) if err.size else np.nan,
                     "beat_vmg_err_pct": np.nanmean([100 * (p["our_vmg_kn"] / p["orc_vmg_kn"] - 1) for p in beat]),
                     "failed": sum(p.get("status") != "ok" for p in r["rows"]),
                     "rudder_beat_deg": np.nanmean([p.get("rudder_deg", np.nan) for p in beat]),
                     "error": r["error"] or ""})
    df = pd.DataFrame(rows)
    df["class"] = pd.cut(df["dl"], [c[0] for c in CLASSES] + [CLASSES[-1][1]], right=False,
                         labels=["<3", "3-4", "4-6", "6-8", ">8"])
    return df


def yd41_against_winvpp(names) -> pd.DataFrame:
    """Per variant and WinVPP TWS: our mean speed error [%] and beat/run VMG against WinVPP's [kn]."""
    import vpp
    from benchmarks import accuracy as acc

    boat = vpp.load_boat(ROOT / "configs" / "yd41.yaml")
    ref = acc.winvpp()
    rows = []
    for name in names:
        model, patch = VARIANTS[name]
        undo = patch()
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                pts, vmg = acc.yd41_on_winvpp_grid(boat, ref, model=model)
        finally:
            undo()
            from vpp.solve import sweep

            sweep.clear_built_nlps()
        for tws, g in pts.groupby("tws_ms"):
            w = ref[ref["tws_ms"] == tws]
            beat, _, run, _ = acc.grid_vmg(w["twa_deg"], w["vs_kn"])
            v = vmg[vmg["tws_ms"] == tws].set_index("point")["vmg_kn"]
            rows.append({"variant": name, "tws_ms": tws, "bias_pct": g["err_pct"].mean(),
                         "mae_pct": g["err_pct"].abs().mean(), "beat_vmg_err_kn": v["beat"] - beat,
                         "run_vmg_err_kn": v["run"] - run, "max_leeway_deg": g["leeway_deg"].max(),
                         "beat_rudder_deg": g.sort_values("twa_deg")["rudder_deg"].iloc[0]})
    return pd.DataFrame(rows)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--per-class", type=int, default=12)
    ap.add_argument("--variants", default="new,old")
    ap.add_argument("--tws", default="6,10,16")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--yd41", action="store_true", help="the YD-41 against WinVPP instead of the ORC sample")
    a = ap.parse_args(argv)
    if a.yd41:
        df = yd41_against_winvpp(a.variants.split(","))
        OUT.mkdir(parents=True, exist_ok=True)
        df.to_csv(OUT / "yd41_variants.csv", index=False)
        print(df.round(2).to_string(index=False))
        return
    records = oa.load_records()
    idx = stratified(records, a.per_class, a.seed)
    tws = tuple(float(t) for t in a.tws.split(","))
    names = a.variants.split(",")
    tasks = [(v, i, records[i], tws) for v in names for i in idx]
    t0 = time.perf_counter()
    ctx = contextlib.nullcontext() if a.jobs <= 1 else ProcessPoolExecutor(a.jobs, mp_context=mp.get_context("fork"))
    with ctx as ex:
        results = []
        for k, r in enumerate(map(_solve, tasks) if ex is None else ex.map(_solve, tasks, chunksize=2)):
            results.append(r)
            if (k + 1) % 10 == 0:
                print(f"{k + 1}/{len(tasks)} solved, {time.perf_counter() - t0:.0f} s", file=sys.stderr, flush=True)
    df = summarise(results, records)
    OUT.mkdir(parents=True, exist_ok=True)
    df.to_csv(OUT / "variants.csv", index=False)
    (OUT / "variants.json").write_text(json.dumps({"indices": idx, "tws": tws, "variants": names}))
    piv = df.pivot_table(index="class", columns="variant", values="bias_pct", aggfunc="median", observed=False)
    print(f"{len(idx)} boats x {len(names)} variants in {time.perf_counter() - t0:.0f} s (TWS {a.tws} kn)")
    print("median per-boat bias [%] by disp/length class:\n" + piv.round(2).to_string())
    for col, what in (("mae_pct", "median per-boat mean |err| [%]"), ("beat_vmg_err_pct", "median beat VMG err [%]"),
                      ("rudder_beat_deg", "median beat rudder [deg]"), ("failed", "failed points (sum)")):
        agg = "sum" if col == "failed" else "median"
        print(f"{what}:\n" + df.pivot_table(index="class", columns="variant", values=col, aggfunc=agg,
                                            observed=False).round(2).to_string())
    print("all boats, median bias:", df.groupby("variant")["bias_pct"].median().round(2).to_dict())


if __name__ == "__main__":
    main()
