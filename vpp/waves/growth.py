r"""How the mean added resistance grows with Hs, and why: the spectrum's overlap with the response.

Linear seakeeping gives :math:`\bar R(H_s) = 2\int R_{aw}/\zeta_a^2\,S(\omega; H_s)\,d\omega`. At a fixed
spectral shape (two-parameter spectra at a fixed Tp) this is exactly Hs^2. In a one-parameter sea the
peak period grows with Hs (ITTC: Tp = 5.00 sqrt(Hs) s), so the energy moves to longer waves and what a
boat meets depends on where its response sits: a response peaked at frequencies well above the
spectral peak sees the spectrum's tail, :math:`S \to 8.1\cdot10^{-3}g^2\omega^{-5}`, which does not
depend on Hs, so the added resistance saturates. :func:`hs_growth` reports, per model, the growth of
the computed mean and the narrow-band estimate of that growth, the ratio of the spectral densities at
the frequency where the operator peaks, which the computed growth must approach when the response is
narrow (and lie between the density ratios over the response's band in any case).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vpp.boat import Boat
from vpp.waves.added_resistance import MODELS, mean_added_resistance
from vpp.waves.spectra import SeaState

__all__ = ["HsGrowth", "hs_growth", "response_peak_frequency"]


@dataclass(frozen=True)
class HsGrowth:
    """Growth of the mean added resistance between two sea states of one model."""

    model: str
    r_low: float  #: mean added resistance in the lower sea [N]
    r_high: float  #: mean added resistance in the higher sea [N]
    omega_peak: float  #: frequency of the operator's peak [rad/s]
    density_ratio: float  #: S_high(omega_peak)/S_low(omega_peak) [-], the narrow-band estimate of the growth

    @property
    def growth(self) -> float:
        """r_high / r_low [-] (NaN where the lower sea gives 0)."""
        return self.r_high / self.r_low if self.r_low > 0.0 else math.nan


def response_peak_frequency(boat: Boat, model: str, speed: float, heading: float) -> float:
    """Absolute wave frequency [rad/s] where the model's operator R_aw/zeta_a^2 peaks (lambda/LWL 0.3-6)."""
    lam = np.geomspace(0.3, 6.0, 400)
    w = np.sqrt(2.0 * math.pi * boat.conditions.g / (lam * boat.hull.lwl))
    op = MODELS[model](boat, speed, heading, w)
    return float(w[int(np.argmax(op))])


def hs_growth(boat: Boat, model: str, speed: float, heading: float, low: SeaState, high: SeaState) -> HsGrowth:
    """Mean added resistance [N] of ``model`` in the two sea states and the narrow-band growth estimate.

    Parameters
    ----------
    speed : float      Boat speed [m/s].
    heading : float    Wave heading mu [rad] (pi = head seas).
    low, high : SeaState   The two seas (e.g. one-parameter ITTC seas of two heights).
    """
    r = [float(mean_added_resistance(boat, s, speed, heading, model)) for s in (low, high)]
    wp = response_peak_frequency(boat, model, speed, heading)
    ratio = float(high.density(wp) / low.density(wp))
    return HsGrowth(model, r[0], r[1], wp, ratio)
