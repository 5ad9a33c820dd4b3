"""Physical plausibility bounds that relate the fields of a boat (the schema bounds each field alone).

Each rule is a function of the built :class:`vpp.boat.Boat` (SI) returning ``(field, value, lo,
hi, reason)`` tuples in the file's units; :func:`check_plausible` reports the first value outside
its ``[lo, hi]`` as one line naming the field, the value, the range and the reason. A value the
loader estimated is marked "(estimated)", so the user knows which given field to change.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

from vpp import boat as b
from vpp.config import estimate as est
from vpp.errors import InputError

Bound = tuple[str, float, float, float, str]


def hull_bounds(boat: b.Boat) -> Iterable[Bound]:
    h = boat.hull
    yield "hull.boa", h.boa, 0.0, h.loa, "a monohull is longer than it is wide (LOA)"
    yield ("hull.aw", h.aw, 0.40 * h.lwl * h.bwl, h.lwl * h.bwl,
           "waterplane coefficient Aw/(LWL BWL) 0.40-1.00: the waterplane lies within its LWL x BWL rectangle")
    gko = est.canoe_wetted_area_gko1992(h.volume, h.lwl, h.bwl, h.tc, h.cm)
    # below: no floating body wets less than the hemisphere of its volume, (18 pi)^(1/3) Vc^(2/3)
    # (the isoperimetric inequality in a half-space); above: twice the regression
    yield ("hull.sc", h.sc, (18.0 * math.pi) ** (1.0 / 3.0) * h.volume ** (2.0 / 3.0), 2.0 * gko,
           "from the hemisphere of the same volume to 2 x the Gerritsma-Keuning-Onnink 1992 regression")


def appendage_bounds(boat: b.Boat) -> Iterable[Bound]:
    h = boat.hull
    fwd = h.loa - h.lwl  # the longest bow overhang the overall length allows
    for name, a in (("keel", boat.keel), ("rudder", boat.rudder)):
        yield (f"{name}.x", a.x_qc, -fwd, h.loa + a.root_chord,
               "the root quarter-chord lies on the hull: -(LOA - LWL) to LOA + root chord aft of the FP")
        c = a.mean_chord
        yield (f"{name}.volume", a.volume, 0.1 * est.fin_volume(c, a.span, a.thickness_ratio), c * c * a.span,
               "0.1 x the NACA fin estimate to mean chord^2 x span (a block as thick as it is long)")
        if a.bulb is not None:
            cyl = math.pi / 4.0 * a.bulb.diameter**2 * a.bulb.length
            yield (f"{name}.bulb.volume", a.bulb.volume, 0.2 * cyl, cyl,
                   "0.2-1.0 x the cylinder of its length and diameter")


def rig_bounds(boat: b.Boat) -> Iterable[Bound]:
    h, r = boat.hull, boat.rig
    yield ("rig.mast_x", r.mast_x, r.J - (h.loa - h.lwl), h.loa,
           "the mast and the forestay tack J ahead of it stand on the hull: J - (LOA - LWL) to LOA aft of the FP")
    yield "rig.LPG", r.LPG, 0.0, 2.0 * r.J, "at most 2 J (a 200 % genoa; ORC genoas end near 155 %)"


def sail_bounds(boat: b.Boat) -> Iterable[Bound]:
    r = boat.rig
    limits = {
        "main": (0.2 * r.P * r.E, r.P * r.E, "0.2-1.0 x P E: the rectangle on the luff and foot holds any roach"),
        "jib": (0.0, math.hypot(r.I, r.J) * r.LPG, "at most sqrt(I^2 + J^2) LPG, twice the triangle on luff and LP"),
    }
    spin = (0.0, r.mast_height**2, "at most (mast height above sheer)^2: luff and leech end below the masthead")
    index = {"jib": 0, "spin": 0}
    for s in boat.sails:
        if s.kind == "main":
            where = "sails.main"
        else:
            group = "jib" if s.kind == "jib" else "spin"
            where = f"sails.{'headsails' if group == 'jib' else 'spinnakers'}[{index[group]}]"
            index[group] += 1
        lo, hi, why = limits.get(s.kind, spin)
        yield f"{where}.area", s.area, lo, hi, why
        if s.ce_height is not None:
            yield f"{where}.ce_height", s.ce_height, 0.0, r.mast_height, "the centre of effort is below the masthead"


def stability_bounds(boat: b.Boat) -> Iterable[Bound]:
    h, st = boat.hull, boat.stability
    for i, arm in enumerate(st.gz):
        yield (f"stability.gz.arm[{i}]", arm, -h.boa, h.boa,
               "|GZ| <= BOA: the centres of buoyancy and gravity both lie within the beam")
    yield "stability.crew_mass", st.crew_mass, 0.0, h.displacement, "the crew is part of the displacement"


def inertia_bounds(boat: b.Boat) -> Iterable[Bound]:
    h, r, i = boat.hull, boat.rig, boat.inertia
    height = h.tc + boat.keel.span + r.HBI + r.mast_height
    for name, k, extent in (("kxx", i.kxx, math.hypot(h.boa, height)), ("kyy", i.kyy, math.hypot(h.loa, height)),
                            ("kzz", i.kzz, math.hypot(h.loa, h.boa))):
        yield (f"inertia.{name}", k, 0.02 * extent, extent,
               "k^2 is the mass-mean of r^2, so 0.02-1.0 x the boat's extent about that axis")


#: every relational rule, checked in this order after the boat is built
RULES: tuple[Callable[[b.Boat], Iterable[Bound]], ...] = (
    hull_bounds, appendage_bounds, rig_bounds, sail_bounds, stability_bounds, inertia_bounds)


#: smallest residuary resistance Rr/(rho g Vc) [-] the regression in use may give at a hull's form at any
#: Froude number of :data:`FORM_FN` (the regressions are clipped at 0 and floored by a softplus of
#: width 1e-6, so a form they turn negative reads ~7e-7). Real forms sit well above: the smallest of
#: the 499 ORC 2025 development boats (every sixth) and the four ``configs/`` boats, over the four
#: residuary models, is 8.2e-4 at Fn 0.25 and 0.012 from Fn 0.40.
FORM_RR_MIN = 1e-4
#: Froude numbers [-] the hull form's regression is evaluated at: from 0.25 (below, Rr -> 0 for every
#: form) in steps of 0.05 to the top of the model's rows
FORM_FN_FROM, FORM_FN_STEP = 0.25, 0.05


def form_regression_bound(boat: b.Boat) -> tuple[float, float] | None:
    """(Fn, Rr/(rho g Vc)) at the first Froude number where the boat's residuary model
    (``boat.model.residuary``, :data:`vpp.hydro.residuary.RESIDUARY_MODELS`) gives less than
    :data:`FORM_RR_MIN` at its hull form; None where it gives more everywhere. LCB, LCF and Cp each
    inside the schema's range can still make a form the DSYHS never spanned (LCF 20 % forward of an
    LCB 20 % aft), where the regression turns negative: the boat would sail at no resistance. The
    series' own ranges (LCB 0 to -8.2 %, LCF -1.8 to -9.5 %, Cp 0.52-0.60) are those of Keuning &
    Sonnenberg (1999), Approximation of the calm water resistance on a sailing yacht based on the
    DSYHS, 14th CSYS; outside them the loader only warns, since real boats sail there."""
    from vpp.hydro.residuary import RESIDUARY_FN_RANGE, RESIDUARY_MODELS

    h, rho, g = boat.hull, boat.conditions.rho_water, boat.conditions.g
    model = boat.model.residuary
    top = RESIDUARY_FN_RANGE[model][1]
    for k in range(int(round((top - FORM_FN_FROM) / FORM_FN_STEP)) + 1):
        fn = FORM_FN_FROM + k * FORM_FN_STEP
        rr = float(RESIDUARY_MODELS[model](h, fn, rho, g)) / (rho * g * h.volume)
        if rr < FORM_RR_MIN:
            return fn, rr
    return None


def check_hull_form(boat: b.Boat, source: str) -> None:
    """Raise :class:`InputError` where the residuary regression turns negative at the hull's form
    (:func:`form_regression_bound`), naming the form's fields and their values."""
    found = form_regression_bound(boat)
    if found is None:
        return
    h = boat.hull
    parts = [("hull.lcb", h.lcb_pct, "%"), ("hull.lcf", 100.0 * (0.5 - h.lcf_fpp / h.lwl), "%"), ("hull.cp", h.cp, "")]
    given = ", ".join(f"{n} = {v:.3g}{u}" + (" (estimated)" if n in boat.estimated else "") for n, v, u in parts)
    raise InputError(f"hull form {given}: the {boat.model.residuary} residuary regression gives no resistance "
                     f"at Fn {found[0]:.2f} (Rr/(rho g Vc) = {found[1]:.2g}, must be at least {FORM_RR_MIN:g}); "
                     "the DSYHS hulls span LCB 0 to -8.2 %, LCF -1.8 to -9.5 % and Cp 0.52-0.60",
                     field="hull.lcf", source=source)


def check_plausible(boat: b.Boat, source: str, rules: dict[str, str] | None = None) -> None:
    """Raise :class:`InputError` for the first value outside its relational bound, then for a hull
    form the residuary regression turns negative (:func:`check_hull_form`).

    ``rules`` maps the dotted paths the loader estimated to the rule it used; a value under such a
    path (``stability.gz.arm[10]`` under ``stability.gz``) is named as "estimated from" that rule,
    so the user sees which of their values led to it."""
    for rule in RULES:
        for name, value, lo, hi, why in rule(boat):
            if not lo - 1e-9 <= value <= hi + 1e-9:
                raise InputError(f"{name} = {value:.4g}{estimated_tag(name, boat, rules)}: must be between "
                                 f"{lo:.4g} and {hi:.4g} ({why})", field=name, source=source)
    check_hull_form(boat, source)


def estimated_tag(name: str, boat: b.Boat, rules: dict[str, str] | None) -> str:
    """`` (estimated from RULE)`` when ``name`` or a path above it was estimated, else empty."""
    parts = name.replace("[", ".[").split(".")
    for k in range(len(parts), 0, -1):
        path = ".".join(parts[:k]).replace(".[", "[")
        if rules and path in rules:
            return f" (estimated from {rules[path]})"
        if path in boat.estimated:
            return " (estimated)"
    return ""


def check_sail_set(name: str, kinds: list[str], where: str, source: str) -> None:
    """A sail set flies the main (or, on a boat rated without one, a headsail) and at most one
    spinnaker or code zero. Main-less boats exist: ORC certificate GER/GER8537 lists a jib and a
    gennaker and no mainsail."""
    if "main" not in kinds and "jib" not in kinds:
        raise InputError(f"{where} {name!r}: a sail set must include the main (or a headsail on a boat without one)",
                         field=where, source=source)
    flying = sum(k.endswith("spinnaker") or k == "code_zero" for k in kinds)
    if flying > 1:
        raise InputError(f"{where} {name!r}: {flying} spinnakers or code zeros; a set flies at most one",
                         field=where, source=source)

