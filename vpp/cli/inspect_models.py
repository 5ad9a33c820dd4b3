"""`vpp hydro` and `vpp aero`: print a model's force and moment breakdown, one labelled line each."""

from __future__ import annotations

import click

from vpp.cli.options import FINITE
from vpp.cli.support import reporting_errors
from vpp.errors import InputError


def _print_rows(rows):
    width = max(len(r[0]) for r in rows)
    for label, value, unit in rows:
        click.echo(f"{label:<{width}}  {value:12.4g} {unit}".rstrip())


def _check(name, value, lo, hi, unit):
    if not lo <= value <= hi:
        raise InputError(f"{name} = {value:g} {unit}: must be between {lo:g} and {hi:g} {unit}")


#: allowed range and unit of each option of `vpp hydro` and `vpp aero`: name -> (lo, hi, unit)
RANGES = {"--speed": (0.1, 40, "kn"), "--heel": (0, 60, "deg"), "--leeway": (-20, 20, "deg"),
          "--rudder": (-35, 35, "deg"), "--trim": (-5, 5, "deg"), "--sinkage": (-0.5, 0.5, "m"),
          "--tws": (0.5, 60, "kn"), "--twa": (0, 180, "deg"), "--flat": (0.1, 1.0, ""), "--reef": (0.3, 1.0, "")}


def _check_options(**values):
    """Check each given option (keyword = option name without dashes) against :data:`RANGES`."""
    for key, value in values.items():
        name = "--" + key
        _check(name, value, *RANGES[name])


@click.command()
@click.argument("boat_file", type=click.Path(dir_okay=False))
@click.option("--speed", required=True, type=FINITE, help="Boat speed [kn].")
@click.option("--heel", required=True, type=FINITE, help="Heel [deg].")
@click.option("--leeway", required=True, type=FINITE, help="Leeway [deg].")
@click.option("--rudder", default=0.0, show_default=True, type=FINITE, help="Rudder angle [deg].")
@click.option("--trim", default=0.0, show_default=True, type=FINITE, help="Bow-down trim [deg].")
@click.option("--sinkage", default=0.0, show_default=True, type=FINITE, help="Sinkage at the LCF, + down [m].")
@click.option("--crew-arm", "crew_arm", default=None, type=FINITE, help="Crew arm to windward [m] (default: the maximum).")
@click.option("--crew-x", "crew_x", default=None, type=FINITE, help="Crew centre aft of the FP [m] (default: the LCB).")
@reporting_errors
def hydro(boat_file, speed, heel, leeway, rudder, trim, sinkage, crew_arm, crew_x):
    """Hydrodynamic force and moment breakdown of BOAT_FILE at one attitude (the canoe body's
    resistance is evaluated at --trim and --sinkage)."""
    from vpp.config import load_boat
    from vpp.hydro.breakdown import hydro_breakdown
    from vpp.util.units import DEG, KNOT

    _check_options(speed=speed, heel=heel, leeway=leeway, rudder=rudder, trim=trim, sinkage=sinkage)
    boat = load_boat(boat_file)
    if crew_arm is not None:
        _check("--crew-arm", crew_arm, 0, boat.hull.boa, "m")
    if crew_x is not None:
        _check("--crew-x", crew_x, -0.1 * boat.hull.loa, boat.hull.loa, "m")
    _print_rows(hydro_breakdown(boat, speed * KNOT, heel * DEG, leeway * DEG, rudder * DEG, trim=trim * DEG,
                                sinkage=sinkage, crew_arm=crew_arm, crew_x=crew_x))


@click.command()
@click.argument("boat_file", type=click.Path(dir_okay=False))
@click.option("--tws", required=True, type=FINITE, help="True wind speed at the reference height [kn].")
@click.option("--twa", required=True, type=FINITE, help="True wind angle [deg].")
@click.option("--speed", required=True, type=FINITE, help="Boat speed [kn].")
@click.option("--heel", required=True, type=FINITE, help="Heel [deg].")
@click.option("--leeway", default=0.0, show_default=True, type=FINITE, help="Leeway [deg].")
@click.option("--flat", default=1.0, show_default=True, type=FINITE, help="ORC flat (1 = full power).")
@click.option("--reef", default=1.0, show_default=True, type=FINITE, help="ORC reef (1 = full hoist).")
@click.option("--sail-set", "sail_set", default=None, help="Sail set name (default: the first).")
@reporting_errors
def aero(boat_file, tws, twa, speed, heel, leeway, flat, reef, sail_set):
    """Aerodynamic force and moment breakdown of BOAT_FILE at one condition."""
    from vpp.aero.breakdown import aero_breakdown
    from vpp.config import load_boat
    from vpp.util.units import DEG, KNOT

    _check_options(tws=tws, twa=twa, heel=heel, leeway=leeway, flat=flat, reef=reef)
    _check("--speed", speed, 0.0, 40, "kn")  # the aero model may be asked at rest
    boat = load_boat(boat_file)
    names = [s.name for s in boat.sail_sets]
    if sail_set is not None and sail_set not in names:
        raise InputError(f"--sail-set = {sail_set!r}: this boat's sail sets are {', '.join(names)}")
    ss = boat.sail_set(sail_set) if sail_set else boat.sail_sets[0]
    _print_rows(aero_breakdown(boat, ss, tws * KNOT, twa * DEG, speed * KNOT, heel * DEG, leeway * DEG, flat, reef))


COMMANDS = (hydro, aero)
