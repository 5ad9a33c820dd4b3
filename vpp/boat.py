"""The boat as frozen data, in SI units.

A :class:`Boat` is built by :func:`vpp.config.load_boat` from a validated boat file (with missing
particulars estimated) and is never mutated. Model functions take plain numbers from it; the
solver assembles them. Nothing here reads files, prints or knows about YAML keys.

Conventions
-----------
* Lengths [m], areas [m^2], volumes [m^3], masses [kg], angles [rad], speeds [m/s].
* Longitudinal positions ``x`` are measured from the forward perpendicular (the bow end of the
  design waterline), positive aft [m]. Vertical positions ``z`` are measured from the design
  waterline, positive up [m].
* ``lcb`` and ``lcf`` are also given as DSYHS-style percentages of LWL from midship, positive
  forward (see :attr:`Hull.lcb_pct`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from vpp.model_options import ModelOptions


@dataclass(frozen=True)
class Hull:
    """Canoe body particulars (upright, at rest)."""

    lwl: float  #: waterline length [m]
    bwl: float  #: waterline beam [m]
    tc: float  #: canoe-body draft [m]
    volume: float  #: canoe-body displaced volume [m^3]
    displacement: float  #: mass floating at the design waterline [kg] (= rho (Vc + Vkeel + Vrudder))
    lcb_fpp: float  #: longitudinal centre of buoyancy, aft of the forward perpendicular [m]
    lcf_fpp: float  #: longitudinal centre of flotation, aft of the forward perpendicular [m]
    cp: float  #: prismatic coefficient [-]
    cm: float  #: midship-section coefficient [-]
    aw: float  #: waterplane area [m^2]
    sc: float  #: canoe-body wetted area, upright [m^2]
    loa: float  #: length overall [m]
    boa: float  #: beam overall [m]
    freeboard_fwd: float  #: freeboard at the bow [m]
    freeboard_aft: float  #: freeboard at the stern [m]
    draft: float | None = None  #: maximum draft as the boat file gives it [m] (the models use tc + keel span)
    #: angle of the stern's run (buttock and counter profile) to the waterline at the waterline's aft end,
    #: as the boat file gives it [rad]; None: not given (the trimmed hull then uses an estimate)
    stern_run: float | None = None

    @property
    def lcb_pct(self) -> float:
        """LCB in % of LWL from midship, positive forward (DSYHS "LCB") [-]."""
        return (0.5 - self.lcb_fpp / self.lwl) * 100.0

    @property
    def lcf_pct(self) -> float:
        """LCF in % of LWL from midship, positive forward [-]."""
        return (0.5 - self.lcf_fpp / self.lwl) * 100.0

    @property
    def freeboard_mean(self) -> float:
        """Average freeboard, ORC's FBAV = 0.625 FF + 0.375 FA [m]."""
        return 0.625 * self.freeboard_fwd + 0.375 * self.freeboard_aft


@dataclass(frozen=True)
class Bulb:
    """A keel bulb, treated as a streamlined body of revolution."""

    length: float  #: [m]
    diameter: float  #: maximum diameter [m]
    volume: float  #: [m^3]


@dataclass(frozen=True)
class Appendage:
    """A trapezoidal lifting surface hanging below the canoe body (keel or rudder)."""

    root_chord: float  #: chord at the hull [m]
    tip_chord: float  #: chord at the tip [m]
    span: float  #: span below the canoe body [m]
    sweep: float  #: quarter-chord sweep angle [rad]
    thickness_ratio: float  #: thickness / chord [-]
    volume: float  #: displaced volume (fin only, bulb excluded) [m^3]
    x_qc: float  #: position of the root quarter-chord point, aft of FP [m]
    bulb: Bulb | None = None

    @property
    def mean_chord(self) -> float:
        """Mean geometric chord [m]."""
        return 0.5 * (self.root_chord + self.tip_chord)

    @property
    def area(self) -> float:
        """Planform (lateral) area [m^2]."""
        return self.span * self.mean_chord

    @property
    def taper(self) -> float:
        """Taper ratio tip/root [-]."""
        return self.tip_chord / self.root_chord

    @property
    def geometric_aspect_ratio(self) -> float:
        """span^2 / area [-]."""
        return self.span**2 / self.area

    @property
    def wetted_area(self) -> float:
        """Wetted area of both sides of the fin [m^2]."""
        return 2.0 * self.area * (1.0 + 0.25 * self.thickness_ratio)


@dataclass(frozen=True)
class Rig:
    """Rig dimensions as measured for ORC (all [m])."""

    I: float  # noqa: E741  foretriangle height
    J: float  #: foretriangle base
    P: float  #: mainsail luff
    E: float  #: mainsail foot
    LPG: float  #: perpendicular of the largest headsail
    BAD: float  #: boom above deck (sheer)
    HBI: float  #: height of the sheer above the waterline
    mast_height: float  #: mast top above the sheer
    mast_diameter: float  #: mean mast section (fore-aft) [m]
    roach: float  #: ORC roach parameter [-]
    fractionality: float  #: forestay height / mast height (IG/(P+BAD)) [-]
    main_coefficients: str  #: ORC main coefficient set: "low", "medium" or "high"
    jib_coefficients: str  #: ORC jib coefficient set: "low", "medium" or "high"
    mast_x: float  #: mast front, aft of FP [m]

    @property
    def overlap(self) -> float:
        """Headsail overlap LPG/J [-]."""
        return self.LPG / self.J


@dataclass(frozen=True)
class Sail:
    """One sail: its kind picks the coefficient table."""

    name: str
    kind: str  #: "main", "jib", "symmetric_spinnaker", "asymmetric_spinnaker", "code_zero"
    area: float  #: rated area [m^2]
    ce_height: float | None = None  #: centre of effort above the sheer, if known [m]


@dataclass(frozen=True)
class SailSet:
    """Sails flown together."""

    name: str
    sails: tuple[Sail, ...]

    @property
    def area(self) -> float:
        return sum(s.area for s in self.sails)

    @property
    def has_spinnaker(self) -> bool:
        return any(s.kind.endswith("spinnaker") for s in self.sails)


@dataclass(frozen=True)
class Stability:
    """Static stability of the boat without crew."""

    heel: tuple[float, ...]  #: heel angles of the GZ table [rad] (starts at 0)
    gz: tuple[float, ...]  #: righting arm at those angles [m]
    crew_mass: float  #: total crew mass on the rail [kg]
    crew_arm: float  #: maximum crew arm from the centreline [m]
    crew_arm_variable: bool = True  #: may the solver move the crew inboard (0..crew_arm)?
    #: fore-aft range of the crew's centre, (forward, aft) limits aft of the FP [m]; None: at the LCB
    crew_x_range: tuple[float, float] | None = None


@dataclass(frozen=True)
class Inertia:
    """Radii of gyration of the boat about its centre of gravity [m]."""

    kxx: float
    kyy: float
    kzz: float


@dataclass(frozen=True)
class Limits:
    """Operating limits the solver must respect."""

    max_heel: float  #: [rad]
    min_flat: float  #: [-] (1 = full power)
    min_reef: float  #: [-] (1 = full hoist)
    max_rudder: float  #: [rad]
    max_leeway: float  #: [rad]


@dataclass(frozen=True)
class Conditions:
    """Environment and the default polar grid."""

    tws: tuple[float, ...]  #: default true wind speeds [m/s]
    twa: tuple[float, ...]  #: default true wind angles [rad]
    rho_water: float  #: [kg/m^3]
    rho_air: float  #: [kg/m^3]
    nu_water: float  #: kinematic viscosity of water [m^2/s]
    wind_ref_height: float  #: height at which TWS is given [m]
    g: float = 9.80665  #: [m/s^2]


@dataclass(frozen=True)
class Sea:
    """The sea state a polar is solved in (from the boat file's ``waves`` block), SI.

    ``wind_sea``: Hs and Tp grow with the wind (fetch-limited, ``fetch`` [m], None = fully
    developed); otherwise a fixed ``hs`` [m] and peak period ``tp`` [s].
    """

    hs: float | None
    tp: float | None
    spectrum: str = "jonswap"
    gamma: float = 3.3
    direction: float = 0.0  #: wave source relative to the wind source [rad]
    spreading: int | None = None
    model: str = "kvt2006"
    wind_sea: bool = False
    fetch: float | None = 30e3


@dataclass(frozen=True)
class Boat:
    """Everything the models need about one yacht, in SI units."""

    name: str
    hull: Hull
    keel: Appendage
    rudder: Appendage
    rig: Rig
    sails: tuple[Sail, ...]
    sail_sets: tuple[SailSet, ...]
    stability: Stability
    inertia: Inertia
    limits: Limits
    conditions: Conditions
    sea: Sea | None = None  #: default sea state (None = calm water)
    estimated: tuple[str, ...] = field(default=())  #: dotted paths of quantities estimated
    source_hash: str = ""  #: SHA-256 of the boat file's bytes
    model: ModelOptions = field(default_factory=ModelOptions)  #: the boat file's ``model:`` block

    def sail_set(self, name: str) -> SailSet:
        for s in self.sail_sets:
            if s.name == name:
                return s
        names = ", ".join(s.name for s in self.sail_sets)
        raise KeyError(f"no sail set {name!r}; this boat has: {names}")
