"""The aero force model: full power by hand, depowering never adds heel, mirror tack, CasADi symbols."""

import math
from dataclasses import replace

import casadi as ca
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vpp.aero.breakdown import aero_breakdown
from vpp.aero.forces import aero_forces, mirror_tack
from vpp.aero.sailset import sail_set_coefficients
from vpp.util.units import DEG, kn_to_ms

FIELDS = ("drive", "side_force", "heel_moment", "yaw_moment", "pitch_moment", "vertical_force", "aws", "awa")


def _set(boat, kinds):
    """The boat's sail set made of exactly these kinds (names differ between the YAML and the fixture)."""
    for ss in boat.sail_sets:
        if sorted(s.kind for s in ss.sails) == sorted(kinds):
            return ss
    pytest.skip(f"the boat has no {kinds} sail set")


UPWIND = ("main", "jib")
ASYM = ("main", "asymmetric_spinnaker")


def test_full_power_coefficients_by_hand(yd41):
    # AWA 60 deg is a cell of both ORC 2023 tables (HIGH sets, as the YD-41 rig says):
    # main CL 1.38319 CD 0.11302 kp 0.01379 (Table 5.1), jib CL 1.25 CD 0.35 kp 0.016 (Table 5.4);
    # areas from the boat (51.1 and 45.9 m^2); no blanketing below 135 deg; fcdmult(1) = 1.06.
    ss = _set(yd41, UPWIND)
    c = sail_set_coefficients(yd41, ss, 60 * DEG, flat=1.0, reef=1.0)
    am, aj = (next(s.area for s in ss.sails if s.kind == k) for k in UPWIND)
    aref = am + aj
    clmax = (1.38319 * am + 1.25 * aj) / aref
    cd0 = (0.11302 * am + 0.35 * aj) / aref
    kpp_cl2 = (0.01379 * 1.38319**2 * am + 0.016 * 1.25**2 * aj) / aref
    fcdj = 0.35 * aj / (0.11302 * am + 0.35 * aj)
    cd = cd0 * (1.06 * fcdj + (1 - fcdj)) + (kpp_cl2 + clmax**2 * aref / (math.pi * c.heff**2)) * 1.06
    assert c.aref == pytest.approx(aref, rel=1e-12)
    assert c.cl == pytest.approx(clmax, rel=1e-6)
    assert c.cd == pytest.approx(cd, rel=1e-5)  # fcdmult(1) is 1.06 to 1e-7 through the smooth clamp


def test_effective_height_upwind_by_hand(yd41):
    # eq 5.42: roach 0.1, frac 16.2/17.6, overlap 5.4/5.1; b = P + BAD = 17.6 (jib head I = 16.2 is lower),
    # b_max = 19.4; kheff(60 deg): the older table between 58.1271 (0.8550) and 61.0012 (0.8418) is
    # 0.846, stretched about 0.80 by (1.45 - 0.80)/(1.2195 - 0.80) for the 2023 curve: 0.871
    rig = yd41.rig
    esc = 1.1 + 0.08 * (0.1 - 0.2) + 0.5 * (0.68 + 0.31 * 16.2 / 17.6 + 0.075 * 5.4 / 5.1 - 1.1)
    c = sail_set_coefficients(yd41, _set(yd41, UPWIND), 60 * DEG)
    assert c.heff / (esc * (rig.P + rig.BAD + rig.HBI)) == pytest.approx(0.80 + 0.046 * 0.65 / 0.4195, abs=0.003)


def test_forces_resolve_like_orc_upright(yd41):
    # leeway = heel = 0: drive = q A (CL sin b - CD cos b) + windage (ORC eqs 5.50-5.52)
    ss = _set(yd41, UPWIND)
    f = aero_forces(yd41, ss, kn_to_ms(6), 0.0, 0.0, 1.0, 1.0, kn_to_ms(10), 60 * DEG)
    d = f.details
    q = 0.5 * yd41.conditions.rho_air * f.aws**2
    drive_sails = q * d["Aref"] * (d["CL"] * math.sin(f.awa) - d["CD"] * math.cos(f.awa))
    assert f.details["sails"]["drive"] == pytest.approx(drive_sails, rel=1e-6)
    assert f.vertical_force == pytest.approx(0.0, abs=1e-9)
    side = q * d["Aref"] * (d["CL"] * math.cos(f.awa) + d["CD"] * math.sin(f.awa))
    assert f.details["sails"]["heel_moment"] == pytest.approx(side * d["z_ce"], rel=1e-6)


def test_heeled_sail_force_pushes_down(yd41):
    f = aero_forces(yd41, _set(yd41, UPWIND), 3.0, 0.0, 20 * DEG, 1.0, 1.0, 6.0, 45 * DEG)
    assert f.vertical_force < 0.0
    assert f.side_force > 0.0 and f.heel_moment > 0.0


def test_yaw_moment_sign_from_ce_position(yd41):
    # upright, no leeway: yaw = side (x_ce - x_ref); moving every CE aft (mast aft) turns the bow to windward more
    ss = _set(yd41, UPWIND)
    args = (kn_to_ms(6), 0.0, 0.0, 1.0, 1.0, kn_to_ms(12), 50 * DEG)
    f0 = aero_forces(yd41, ss, *args)
    aft = replace(yd41, rig=replace(yd41.rig, mast_x=yd41.rig.mast_x + 1.0))
    f1 = aero_forces(aft, ss, *args)
    assert f1.yaw_moment - f0.yaw_moment == pytest.approx(f0.details["sails"]["side_force"] * 1.0, rel=0.05)


@pytest.mark.parametrize("kinds", [UPWIND, ASYM])
@settings(max_examples=25, deadline=None)
@given(twa=st.floats(35 * DEG, 100 * DEG), tws=st.floats(3, 12), heel=st.floats(0, 25 * DEG),
       f_hi=st.floats(0.45, 1.0), df=st.floats(0.01, 0.5))
def test_reducing_flat_never_increases_heeling_moment(yd41, kinds, twa, tws, heel, f_hi, df):
    # while the lift heels the boat (AWA < 90 deg; beyond, the lift vector tilts to windward and
    # flattening can raise the heeling force, so the property is physical only upwind)
    ss = _set(yd41, kinds)
    f_lo = max(0.42, f_hi - df)
    hi = aero_forces(yd41, ss, 2.5, 2 * DEG, heel, f_hi, 1.0, tws, twa)
    if hi.awa >= 85 * DEG:
        return
    lo = aero_forces(yd41, ss, 2.5, 2 * DEG, heel, f_lo, 1.0, tws, twa)
    assert lo.heel_moment <= hi.heel_moment + 1e-9


@pytest.mark.parametrize("kinds", [UPWIND, ASYM])
@settings(max_examples=25, deadline=None)
@given(twa=st.floats(35 * DEG, 170 * DEG), tws=st.floats(3, 12), heel=st.floats(0, 25 * DEG),
       r_hi=st.floats(0.55, 1.0), dr=st.floats(0.01, 0.5))
def test_reducing_reef_never_increases_heeling_moment(yd41, kinds, twa, tws, heel, r_hi, dr):
    ss = _set(yd41, kinds)
    r_lo = max(0.5, r_hi - dr)
    hi = aero_forces(yd41, ss, 2.5, 2 * DEG, heel, 1.0, r_hi, tws, twa)
    lo = aero_forces(yd41, ss, 2.5, 2 * DEG, heel, 1.0, r_lo, tws, twa)
    assert lo.heel_moment <= hi.heel_moment + 1e-9


@settings(max_examples=30, deadline=None)
@given(twa=st.floats(30 * DEG, 175 * DEG), tws=st.floats(2, 14), speed=st.floats(0, 5),
       heel=st.floats(0, 30 * DEG), leeway=st.floats(0, 8 * DEG), flat=st.floats(0.42, 1), reef=st.floats(0.5, 1))
def test_port_tack_is_mirror_image(yd41, twa, tws, speed, heel, leeway, flat, reef):
    ss = _set(yd41, UPWIND)
    stb = aero_forces(yd41, ss, speed, leeway, heel, flat, reef, tws, twa)
    port = aero_forces(yd41, ss, speed, -leeway, -heel, flat, reef, tws, -twa)
    want = mirror_tack(stb)
    for name in FIELDS:
        assert getattr(port, name) == pytest.approx(getattr(want, name), rel=1e-9, abs=1e-9), name


@pytest.mark.parametrize("kinds", [UPWIND, ASYM])
def test_aero_forces_accepts_casadi_symbols(yd41, kinds):
    ss = _set(yd41, kinds)
    x = ca.SX.sym("x", 7)  # speed, leeway, heel, flat, reef, tws, twa
    f = aero_forces(yd41, ss, *[x[i] for i in range(7)])
    fn = ca.Function("aero", [x], [getattr(f, n) for n in FIELDS])
    vals = [3.2, 0.04, 0.3, 0.8, 0.9, 7.0, 1.1]
    ref = aero_forces(yd41, ss, *vals)
    got = [float(v) for v in fn(vals)]
    assert got == pytest.approx([float(getattr(ref, n)) for n in FIELDS], rel=1e-10)


def test_breakdown_rows(yd41):
    rows = aero_breakdown(yd41, _set(yd41, UPWIND).name, kn_to_ms(12), 45 * DEG, kn_to_ms(6.5), 18 * DEG)
    labels = {r[0]: r for r in rows}
    f = aero_forces(yd41, _set(yd41, UPWIND), kn_to_ms(6.5), 0.0, 18 * DEG, 1.0, 1.0, kn_to_ms(12), 45 * DEG)
    assert labels["AWA"][2] == "deg" and labels["AWA"][1] == pytest.approx(f.awa / DEG)
    assert labels["heeling moment"] == ("heeling moment", pytest.approx(f.heel_moment), "N·m")
    assert all(isinstance(r[1], float) and isinstance(r[0], str) and isinstance(r[2], str) for r in rows)


@pytest.mark.parametrize("reference", ["centreline", "track"])
def test_sail_tables_read_at_the_wind_triangle_angle(yd41, reference):
    # Upright, 5 deg of leeway, by hand: the wind triangle on the track gives the apparent wind angle
    # from the track, atan2(W sin(TWA), W cos(TWA) + V); the hull's centreline points 5 deg to windward
    # of the track, so the wind meets the centreline 5 deg further aft. The tables are read at the angle
    # named; the forces are lift normal to the wind and drag along it, whatever the angle they were
    # read at, so drive and side force follow from the same triangle.
    ss = _set(yd41, UPWIND)
    v, twa, lw = 3.0, 45 * DEG, 5 * DEG
    f = aero_forces(yd41, ss, v, lw, 0.0, 1.0, 1.0, kn_to_ms(12.0), twa, awa_reference=reference)
    w = float(f.details["tws_ce"])  # the wind at the CE height (profile tested in test_wind.py)
    awa = math.atan2(w * math.sin(twa), w * math.cos(twa) + v)
    table_angle = awa - lw if reference == "centreline" else awa
    c = sail_set_coefficients(yd41, ss, table_angle, 1.0, 1.0)
    q = 0.5 * yd41.conditions.rho_air * (w * w + v * v + 2 * w * v * math.cos(twa))
    assert float(f.awa) == pytest.approx(awa, abs=1e-9)
    assert float(f.details["CL"]) == pytest.approx(float(c.cl), rel=1e-7)  # |angle| smoothed over 1e-4 rad
    sails = f.details["sails"]  # without the windage
    assert float(sails["drive"]) == pytest.approx(q * c.aref * (c.cl * math.sin(awa) - c.cd * math.cos(awa)),
                                                  rel=1e-6)
    assert float(sails["side_force"]) == pytest.approx(q * c.aref * (c.cl * math.cos(awa) + c.cd * math.sin(awa)),
                                                       rel=1e-6)


def test_centreline_reading_is_the_track_reading_of_a_boat_without_leeway(yd41):
    # Leeway turns the hull, not the wind: the centreline reading at (leeway 5 deg, TWA) must give the
    # coefficients that the track reading gives at zero leeway for the wind 5 deg further aft, i.e. the
    # same forces a boat without leeway gets at an apparent wind angle 5 deg smaller. At 20-40 deg the
    # main's and jib's CL rise with the angle (ORC 2023 Tables 5.1, 5.4), so reading at the centreline
    # gives less lift close-hauled than reading at the track.
    ss = _set(yd41, UPWIND)
    v, twa, lw = 3.0, 45 * DEG, 5 * DEG
    centre = aero_forces(yd41, ss, v, lw, 0.0, 1.0, 1.0, kn_to_ms(12.0), twa)
    track = aero_forces(yd41, ss, v, lw, 0.0, 1.0, 1.0, kn_to_ms(12.0), twa, awa_reference="track")
    awa = float(centre.awa)
    c_aft = sail_set_coefficients(yd41, ss, awa - lw, 1.0, 1.0)
    assert float(centre.details["CL"]) == pytest.approx(float(c_aft.cl), rel=1e-7)
    assert float(centre.details["CL"]) < float(track.details["CL"])
