r"""Mean added resistance in irregular waves, precomputed per boat and sea state, and its interpolant.

.. math:: \bar R_{aw}(U,\mu) = 2\int_0^\infty \frac{R_{aw}}{\zeta_a^2}(\omega;U,\mu)\,S_\zeta(\omega)\,d\omega

integrated in absolute omega (notes §7.3) over the band that holds 99.98 % of the spectrum's energy
(:func:`frequency_grid`): the KVT operator is given against lambda/LWL = 2 pi g/(omega^2 LWL), and the
strip theory forms the (signed) encounter frequency itself, so no Jacobian or triple-valued following-sea
mapping is needed. Short-crested seas (``SeaState.spreading = n``) average the
long-crested result over a cos^(2n) spreading D(theta) = C(n) cos^(2n)(theta), |theta| <= pi/2
(n = 1 is the notes' (2/pi) cos^2).

Heading convention (used by the table and its interpolant): mu is the direction the waves travel
relative to the boat's track, mu = pi head seas, pi/2 beam, 0 following; for waves from the wind
(``SeaState.direction`` = 0) mu = pi - |TWA|; in general mu = pi - (|TWA| + direction)
(:func:`wave_heading`).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
from scipy.interpolate import CubicSpline

from vpp.boat import Boat
from vpp.util.smooth import smooth_abs, smooth_clamp
from vpp.waves.liu_papanikolaou import liu_papanikolaou_added_resistance_operator
from vpp.waves.response import kvt2006_added_resistance_operator, strip_theory_response
from vpp.waves.spectra import SeaState, energy_band

__all__ = [
    "MODELS",
    "AddedResistanceTable",
    "frequency_grid",
    "mean_added_resistance",
    "precompute_added_resistance",
    "regular_wave_added_resistance",
    "spreading_function",
    "wave_heading",
]


def _strip(boat, speed, heading, omega):
    """Strip-theory operator; solved only from head to beam seas, where it is not 0 by construction."""
    speed, heading, omega = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (speed, heading, omega)))
    out = np.zeros(speed.shape)
    ahead = np.cos(heading) < 0.0
    if ahead.any():
        out[ahead] = strip_theory_response(boat, speed[ahead], heading[ahead], omega[ahead]).added_resistance
    return out


#: model name -> operator(boat, speed [m/s], heading [rad], omega [rad/s]) -> R_aw/zeta_a^2 [N/m^2]
MODELS = {"kvt2006": kvt2006_added_resistance_operator, "strip_theory": _strip,
          "liu_papanikolaou": liu_papanikolaou_added_resistance_operator}


def wave_heading(twa, direction=0.0):
    """Wave heading mu [rad] (pi = head seas) from the true wind angle and the wave direction.

    mu = pi - (|TWA| + direction), |.| smooth (width 1e-3 rad), so port and starboard tacks see the same
    sea. Accepts floats and CasADi symbols.

    Parameters
    ----------
    twa : numeric or casadi   True wind angle [rad] (0 = head to wind).
    direction : float         Wave source direction relative to the wind source [rad] (0 = from the wind).
    """
    return math.pi - (smooth_abs(twa, 1e-3) + direction)


def regular_wave_added_resistance(boat: Boat, speed, heading, omega, zeta_a, model: str = "kvt2006"):
    """Added resistance in a regular wave of amplitude ``zeta_a`` [m]: operator x zeta_a^2 [N]."""
    return MODELS[model](boat, speed, heading, omega) * np.asarray(zeta_a, dtype=float) ** 2


#: share of the spectrum's energy m0 that the frequency grid spans (1e-4 left out at each end)
ENERGY_FRACTION = 0.9998


def frequency_grid(sea_state: SeaState, n: int = 128) -> np.ndarray:
    """Absolute-frequency grid [rad/s] over the band holding 99.98 % of the spectrum's energy.

    ``n`` points, geometrically spaced (the spectrum and the operators vary on a relative scale) between
    the frequencies that leave 1e-4 of m0 out at each end (:func:`vpp.waves.spectra.energy_band`), so the
    integral does not depend on how the spectrum is parametrised (PM by Tp, ITTC by Hs alone, JONSWAP).
    """
    lo, hi = energy_band(sea_state, ENERGY_FRACTION)
    return np.geomspace(lo, hi, n)


def spreading_function(n: int, theta):
    """cos^(2n) spreading D(theta) = Gamma(n+1)/(sqrt(pi) Gamma(n+1/2)) cos^(2n)(theta) [1/rad], |theta|<=pi/2."""
    c = math.gamma(n + 1.0) / (math.sqrt(math.pi) * math.gamma(n + 0.5))
    th = np.asarray(theta, dtype=float)
    return np.where(np.abs(th) <= 0.5 * math.pi, c * np.cos(th) ** (2 * n), 0.0)


def mean_added_resistance(boat: Boat, sea_state: SeaState, speed, heading, model: str = "kvt2006",
                          omega=None) -> np.ndarray:
    r"""Long-crested mean added resistance :math:`2\int (R_{aw}/\zeta_a^2) S\,d\omega` [N].

    ``speed`` [m/s] and ``heading`` [rad] broadcast together; the result has their shape. Hs = 0 gives
    exactly 0. Spreading is applied by :func:`precompute_added_resistance`.
    """
    speed, heading = np.broadcast_arrays(np.asarray(speed, float), np.asarray(heading, float))
    if sea_state.calm:
        return np.zeros(speed.shape)
    w = frequency_grid(sea_state) if omega is None else np.asarray(omega, float)
    op = MODELS[model](boat, speed[..., None], heading[..., None], w)
    return 2.0 * np.trapezoid(op * sea_state.density(w), w, axis=-1)


def _fold(mu):
    """Fold a heading into [0, pi] (port/starboard symmetry)."""
    return np.abs(np.arctan2(np.sin(mu), np.cos(mu)))


@dataclass(frozen=True, eq=False)
class AddedResistanceTable:
    """Mean added resistance [N] on a grid of boat speed [m/s] x wave heading [rad] (pi = head seas)."""

    speeds: np.ndarray
    headings: np.ndarray
    values: np.ndarray  #: shape (len(speeds), len(headings)) [N]
    model: str
    sea_state: SeaState
    elapsed: float = field(default=0.0, compare=False)  #: precomputation time [s]

    def __call__(self, speed, heading):
        """NumPy evaluation of the interpolant [N]."""
        f = self.interpolant()
        return float(f(speed, heading))

    def interpolant(self) -> ca.Function:
        """CasADi ``raw(speed [m/s], heading [rad]) -> R_aw [N]``: cubic B-spline over the grid, both
        arguments clamped smoothly inside it (width 1 % of the range), so it is C2 everywhere and
        exactly 0 for Hs = 0. Built once per table."""
        return _interpolant(self)


@functools.lru_cache(maxsize=64)
def _interpolant(table: AddedResistanceTable) -> ca.Function:
    s, h = table.speeds, table.headings
    bs = ca.interpolant("raw_bspline", "bspline", [list(s), list(h)], table.values.ravel(order="F").tolist())
    v, mu = ca.SX.sym("speed"), ca.SX.sym("heading")
    vc = smooth_clamp(v, float(s[0]), float(s[-1]), 0.01 * float(s[-1] - s[0]))
    hc = smooth_clamp(mu, float(h[0]), float(h[-1]), 0.01 * float(h[-1] - h[0]))
    return ca.Function("raw", [v, mu], [bs(ca.vertcat(vc, hc))], ["speed", "heading"], ["raw"])


def precompute_added_resistance(boat: Boat, sea_state: SeaState, model: str = "kvt2006", speeds=None,
                                headings=None, n_omega: int = 128) -> AddedResistanceTable:
    """Mean added resistance [N] of ``boat`` in ``sea_state`` on a speed x heading grid.

    Parameters
    ----------
    model : str       "kvt2006", "strip_theory" or "liu_papanikolaou" (keys of :data:`MODELS`).
    speeds : array    Boat speeds [m/s]; default 16 points from 0.2 m/s to Fn 0.70.
    headings : array  Wave headings [rad] in [0, pi]; default every 10 deg.
    n_omega : int     Frequency points of the spectral integral.

    Returns
    -------
    AddedResistanceTable; ``.interpolant()`` gives the smooth CasADi function for the surge balance.
    """
    import time

    t0 = time.perf_counter()
    g, L = boat.conditions.g, boat.hull.lwl
    s = np.linspace(0.2, 0.70 * math.sqrt(g * L), 16) if speeds is None else np.asarray(speeds, float)
    h = np.radians(np.arange(0.0, 181.0, 10.0)) if headings is None else np.asarray(headings, float)
    if model not in MODELS:
        raise ValueError(f"added-resistance model {model!r} unknown; choose from {', '.join(MODELS)}")
    if sea_state.calm:
        vals = np.zeros((len(s), len(h)))
    else:
        w = frequency_grid(sea_state, n_omega)
        lc = mean_added_resistance(boat, sea_state, s[:, None], h[None, :], model, w)
        if sea_state.spreading is None:
            vals = lc
        else:
            th = np.linspace(-0.5 * math.pi, 0.5 * math.pi, 19)
            wt = spreading_function(sea_state.spreading, th)
            wt = wt / np.trapezoid(wt, th)
            spl = CubicSpline(h, lc, axis=1)
            folded = _fold(h[:, None] + th[None, :])  # (n_h, n_theta)
            vals = np.trapezoid(spl(folded) * wt, th, axis=-1)
    return AddedResistanceTable(s, h, vals, model, sea_state, time.perf_counter() - t0)
