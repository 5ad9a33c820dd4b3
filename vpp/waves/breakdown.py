"""Report and plot of the wave response at one speed and heading, for ``vpp waves`` to call."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from vpp.boat import Boat
from vpp.waves.added_resistance import MODELS, frequency_grid, mean_added_resistance
from vpp.waves.response import strip_theory_response
from vpp.waves.spectra import SeaState
from vpp.waves.validity import WARNINGS, added_resistance_warnings

__all__ = ["plot_waves", "waves_report", "waves_warnings"]


def waves_report(boat: Boat, speed: float, sea_state: SeaState, heading: float = math.pi):
    """Rows (name, value, unit) and a table of RAOs/operators against frequency.

    Parameters
    ----------
    speed : float     Boat speed [m/s].
    heading : float   Wave heading mu [rad] (pi = head seas).

    Returns
    -------
    (rows, rao_table): rows is a list of (name, value, unit); rao_table has columns omega [rad/s],
    lambda_over_lwl, omega_e [rad/s], heave_rao [-], pitch_rao [-] (theta/(k zeta_a)),
    raw_op_strip, raw_op_kvt and raw_op_lp (Liu & Papanikolaou) [N/m^2], spectrum [m^2 s/rad].
    """
    g, L = boat.conditions.g, boat.hull.lwl
    w = frequency_grid(sea_state)
    st = strip_theory_response(boat, speed, heading, w)
    table = pd.DataFrame({
        "omega": w,
        "lambda_over_lwl": 2.0 * math.pi * g / (w * w * L),
        "omega_e": st.omega_e,
        "heave_rao": np.abs(st.heave),
        "pitch_rao": np.abs(st.pitch),
        "raw_op_strip": MODELS["strip_theory"](boat, speed, heading, w),
        "raw_op_kvt": MODELS["kvt2006"](boat, speed, heading, w),
        "raw_op_lp": MODELS["liu_papanikolaou"](boat, speed, heading, w),
        "spectrum": sea_state.density(w),
    })
    r = {m: float(mean_added_resistance(boat, sea_state, speed, heading, m, w)) for m in MODELS}
    rows = [
        ("Hs", sea_state.hs, "m"),
        ("Tp", sea_state.tp, "s"),
        ("spectrum", float("nan"), sea_state.spectrum),
        ("speed", speed, "m/s"),
        ("Fn", speed / math.sqrt(g * L), "-"),
        ("wave heading", math.degrees(heading), "deg (180 = head seas)"),
        ("kyy/LWL", boat.inertia.kyy / L, "-"),
        ("R_aw KVT 2006", r["kvt2006"], "N"),
        ("R_aw strip theory", r["strip_theory"], "N"),
        ("R_aw Liu & Papanikolaou 2020", r["liu_papanikolaou"], "N"),
        ("peak heave RAO", float(table.heave_rao.max()), "-"),
        ("peak pitch RAO", float(table.pitch_rao.max()), "-"),
    ]
    return rows, table


def waves_warnings(boat: Boat, speed: float, heading: float = math.pi) -> list[str]:
    """Where the response models are extrapolated at this speed [m/s] and heading [rad] (one line each)."""
    return [w for model in WARNINGS for w in added_resistance_warnings(boat, model, [speed], [heading])]


def plot_waves(boat: Boat, speed: float, sea_state: SeaState, heading: float, path) -> None:
    """Plot the response operators against lambda/LWL and spectrum x operator against omega (PNG/PDF)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows, t = waves_report(boat, speed, sea_state, heading)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    a1.plot(t.lambda_over_lwl, t.raw_op_kvt / 1e3, label="KVT 2006 regression")
    a1.plot(t.lambda_over_lwl, t.raw_op_strip / 1e3, label="strip theory (Gerritsma-Beukelman)")
    a1.plot(t.lambda_over_lwl, t.raw_op_lp / 1e3, label="Liu & Papanikolaou 2020")
    a1.set_xlabel("lambda / LWL [-]")
    a1.set_ylabel("R_aw / zeta_a^2 [kN/m^2]")
    a1.set_xlim(0.0, 4.0)
    a1.legend()
    a2.plot(t.omega, 2.0 * t.raw_op_kvt * t.spectrum, label="KVT 2006")
    a2.plot(t.omega, 2.0 * t.raw_op_strip * t.spectrum, label="strip theory")
    a2.plot(t.omega, 2.0 * t.raw_op_lp * t.spectrum, label="Liu & Papanikolaou")
    a2.set_xlabel("omega [rad/s]")
    a2.set_ylabel("2 S(omega) R_aw/zeta_a^2 [N s/rad]")
    a2.legend()
    fig.suptitle(f"{boat.name}: {speed:.2f} m/s, heading {math.degrees(heading):.0f} deg, "
                 f"Hs {sea_state.hs:.2f} m, Tp {sea_state.tp:.2f} s")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
