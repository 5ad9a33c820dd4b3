"""Assembled hydro forces: bookkeeping, signs, symmetry, saturation, CasADi agreement, induced models."""

import casadi as ca
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vpp.hydro.breakdown import hydro_breakdown
from vpp.hydro.forces import hydro_forces
from vpp.util.units import DEG, KNOT

V = 7 * KNOT
FIELDS = ("resistance", "side_force", "yaw_moment", "heel_moment", "vertical_force", "pitch_moment")


def test_upright_components_from_first_principles(yd41):
    """Upright with no leeway and no rudder nothing lifts: no side force, no induced or heel drag. The
    hull's friction is the ITTC-57 line on Sc over 0.7 LWL with no form factor (1 + k = 1); at the speed
    where Rn = 1e7 exactly, Cf = 0.075 / (7 - 2)^2 = 0.0030 (hand value)."""
    h, c = yd41.hull, yd41.conditions
    v = 1e7 * c.nu_water / (0.7 * h.lwl)
    f = hydro_forces(yd41, v, 0.0, 0.0, 0.0)
    assert f.components["viscous_hull"] == pytest.approx(0.5 * c.rho_water * v**2 * h.sc * 0.0030, rel=1e-6)
    for name in ("induced_keel", "induced_rudder", "heel_keel", "heel_residuary"):
        assert abs(f.components[name]) < 1e-6, name
    assert abs(f.side_force) < 1e-6
    assert sum(f.components.values()) == pytest.approx(f.resistance, rel=1e-12)  # and nothing else is added


@pytest.mark.parametrize("induced", ["lifting_surface", "dsyhs_te"])
def test_symbolic_matches_float(yd41, induced):
    x = ca.SX.sym("x", 4)
    state = (V, 3 * DEG, 20 * DEG, 2 * DEG)
    fs = hydro_forces(yd41, x[0], x[1], x[2], x[3], induced_model=induced)
    ff = hydro_forces(yd41, *state, induced_model=induced)
    fun = ca.Function("f", [x], [getattr(fs, n) for n in FIELDS])
    out = fun(list(state))
    for name, val in zip(FIELDS, out):
        assert float(val) == pytest.approx(float(getattr(ff, name)), rel=1e-9, abs=1e-9), name


def test_side_force_and_yaw_change_sign_with_leeway_and_rudder(yd41):
    up = hydro_forces(yd41, V, 4 * DEG, 0.0, 0.0)
    down = hydro_forces(yd41, V, -4 * DEG, 0.0, 0.0)
    assert up.side_force > 0 > down.side_force
    assert up.yaw_moment == pytest.approx(-down.yaw_moment)
    r_plus = hydro_forces(yd41, V, 0.0, 0.0, 4 * DEG)
    r_minus = hydro_forces(yd41, V, 0.0, 0.0, -4 * DEG)
    # windward rudder lift at the stern turns the bow to leeward (negative yaw)
    assert r_plus.side_force > 0 and r_plus.yaw_moment < 0
    assert r_minus.yaw_moment == pytest.approx(-r_plus.yaw_moment)


def test_port_starboard_symmetry(yd41):
    a = hydro_forces(yd41, V, 3 * DEG, 20 * DEG, 2 * DEG)
    b = hydro_forces(yd41, V, -3 * DEG, -20 * DEG, -2 * DEG)
    assert b.resistance == pytest.approx(a.resistance, rel=1e-9)
    for n in ("side_force", "yaw_moment", "heel_moment"):
        assert getattr(b, n) == pytest.approx(-getattr(a, n), rel=1e-9)
    assert b.vertical_force == pytest.approx(a.vertical_force, rel=1e-9)


def test_munk_moment_is_destabilising(yd41):
    f = hydro_forces(yd41, V, 3 * DEG, 0.0, 0.0)
    assert f.details["munk_moment"] > 0


def test_heeled_hull_resistance_acts_to_leeward(yd41):
    f = hydro_forces(yd41, V, 0.0, 20 * DEG, 0.0)
    assert f.details["resistance_lateral_offset"] < 0
    assert hydro_forces(yd41, V, 0.0, 0.0, 0.0).yaw_moment == pytest.approx(0.0, abs=1e-9)


def test_heeled_hull_drag_turns_the_bow_to_leeward(yd41):
    # First principles, independent of the model's bookkeeping: x forward, y to windward, z up; a drag
    # is a force (-D, 0, 0) and its yaw moment about the vertical axis is the z component of r x F.
    # With the hull's drag acting to leeward of the centreline (y < 0) that is y * (-(-D)) = D y < 0:
    # bow to leeward. Only the hull's drag changes with its wetted area (lift, Munk moment and the
    # appendages do not), so the change of the yaw moment isolates it.
    import dataclasses

    import numpy as np

    state = (V, 0.0, 20 * DEG, 0.0)
    base = hydro_forces(yd41, *state)
    wetter = dataclasses.replace(yd41, hull=dataclasses.replace(yd41.hull, sc=1.2 * yd41.hull.sc))
    more = hydro_forces(wetter, *state)
    d_drag = float(more.resistance - base.resistance)
    y_b = float(base.details["resistance_lateral_offset"])
    assert d_drag > 0 and y_b < 0
    expected = np.cross([0.0, y_b, 0.0], [-d_drag, 0.0, 0.0])[2]
    assert expected < 0  # bow to leeward
    assert float(more.yaw_moment - base.yaw_moment) == pytest.approx(expected, rel=1e-6)


def test_low_speed_high_leeway_lift_is_bounded(yd41):
    f = hydro_forces(yd41, 0.5, 15 * DEG, 0.0, 10 * DEG)
    q = 0.5 * 1025 * 0.25
    area = yd41.keel.area + yd41.rudder.area
    c_hull = f.details["c_hull"]
    assert abs(float(f.details["cl_keel"])) < 1.11 and abs(float(f.details["cl_rudder"])) < 1.11
    assert f.side_force < 1.11 * c_hull * q * area


@pytest.mark.parametrize("kn, leeway, heel, rudder", [(5, 3, 0, 0), (7, 3, 20, 2), (7, 4, 10, 0), (8, 2, 25, 3)])
def test_induced_models_agree_within_a_factor_three(yd41, kn, leeway, heel, rudder):
    # DSYHS Te (whole hull-keel-rudder system, F_H^2) vs per-surface lifting lines (sum of L_i^2, e = 0.9):
    # measured ratio 1.32, 2.44, 2.04, 0.79 at these states. The per-surface sum omits the keel-rudder
    # interaction ((L_k + L_r)^2 > L_k^2 + L_r^2) and Te falls with Fn and heel; a factor 3 bounds both.
    state = (kn * KNOT, leeway * DEG, heel * DEG, rudder * DEG)
    a = hydro_forces(yd41, *state)
    b = hydro_forces(yd41, *state, induced_model="dsyhs_te")
    ia = a.components["induced_keel"] + a.components["induced_rudder"]
    assert 1 / 3 < b.components["induced"] / ia < 3.0


@settings(max_examples=40, deadline=None)
@given(v=st.floats(0.5, 8.0), dv=st.floats(0.05, 1.0), leeway=st.floats(0, 6), heel=st.floats(0, 35))
def test_resistance_grows_with_speed(yd41, v, dv, leeway, heel):
    r1 = hydro_forces(yd41, v, leeway * DEG, heel * DEG, 0.0).resistance
    r2 = hydro_forces(yd41, v + dv, leeway * DEG, heel * DEG, 0.0).resistance
    assert r2 > r1


def test_breakdown_rows_are_labelled(yd41):
    rows = hydro_breakdown(yd41, V, 20 * DEG, 3 * DEG, 2 * DEG)
    labels = [r[0] for r in rows]
    assert "total resistance" in labels and len(labels) == len(set(labels))
    total = dict((r[0], r[1]) for r in rows)["total resistance"]
    assert total == pytest.approx(float(hydro_forces(yd41, V, 3 * DEG, 20 * DEG, 2 * DEG).resistance))


# --- resistance at a running attitude ---------------------------------------------------------------


def test_no_attitude_and_zero_attitude_are_the_static_hull_exactly(yd41):
    base = hydro_forces(yd41, V, 3 * DEG, 20 * DEG, 2 * DEG)
    zero = hydro_forces(yd41, V, 3 * DEG, 20 * DEG, 2 * DEG, trim=0.0, sinkage=0.0)
    assert zero.resistance == base.resistance
    assert zero.components == base.components


def test_trim_and_sinkage_change_the_total_resistance(yd41):
    def total(**att):
        return float(hydro_forces(yd41, 8 * KNOT, 4 * DEG, 20 * DEG, 0.0, **att).resistance)

    level = total(trim=0.0, sinkage=0.0)
    # at 8 kn (Fn 0.38) a bow-down trim costs (Viola et al. 2014's high-Fn sign, test below): at least
    # 0.5 % of the total for 1 deg (the canoe body alone gains ~2 % per 0.5 deg, benchmarks/trim_coupling.py)
    assert total(trim=1.0 * DEG) > level * 1.005
    # sinking 3 cm displaces 0.80 m^3 more water (Aw 26.75 m^2), 13 % of the canoe body: at least 1 % more
    assert total(sinkage=0.03) > level * 1.01


@pytest.mark.parametrize("kn, bow_down_is_faster", [(4.0, True), (8.0, False)])
def test_trim_trend_matches_viola_2014(yd41, kn, bow_down_is_faster):
    """Viola, Enlander & Adamson (2014), towing tank, crew moved fore and aft: at low Froude numbers a
    forward crew (bow-down) lowers the resistance, at higher ones it raises it. Fn 0.19 and 0.38 here.
    Only the sign is tested: their hull (a planing skiff) does not give a size for a keelboat."""
    def canoe(trim):
        c = hydro_forces(yd41, kn * KNOT, 0.0, 0.0, 0.0, trim=trim, sinkage=0.0).components
        return c["viscous_hull"] + c["residuary_hull"]

    assert (canoe(0.5 * DEG) < canoe(0.0)) == bow_down_is_faster


def test_attitude_symbolic_matches_float(yd41):
    th, s = ca.SX.sym("th"), ca.SX.sym("s")
    e = hydro_forces(yd41, V, 3 * DEG, 20 * DEG, 2 * DEG, trim=th, sinkage=s).resistance
    f = ca.Function("f", [th, s], [e])
    for trim, sink in ((0.0, 0.0), (0.8 * DEG, 0.01), (-1.5 * DEG, -0.02)):
        ref = hydro_forces(yd41, V, 3 * DEG, 20 * DEG, 2 * DEG, trim=trim, sinkage=sink).resistance
        assert float(f(trim, sink)) == pytest.approx(float(ref), rel=1e-12)
