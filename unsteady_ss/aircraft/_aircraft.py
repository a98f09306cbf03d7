"""Aircraft description for the longitudinal equations (Eq. 18-28).

:class:`Aircraft` is a frozen dataclass in SI units (angles in radians,
derivatives per radian); :func:`read_aircraft` and :func:`write_aircraft`
exchange it with a TOML file in which every quantity carries its unit and,
optionally, its source:

.. code-block:: toml

   name = "Navion"
   mass = { value = 2750.0, unit = "lb", source = "Nelson (1998), App. B" }
   wing_area = { value = 184.0, unit = "ft^2" }
   altitude = { value = 5000.0, unit = "ft" }   # or density = {...}
   airspeed = { value = 240.0, unit = "ft/s" }  # or, with altitude, mach = 0.22
   cm_q = -18.10                                # bare numbers only for pure numbers

Every dimensional value, and every derivative per angle, needs its unit;
``density`` and ``altitude`` may both be given only if they agree with the
ISA (to 0.5 %). ``mach`` (a pure number) may replace ``airspeed`` when
``altitude`` is given: the airspeed is then ``mach`` times the standard
atmosphere's speed of sound there (the file's ``mach`` source, if any, goes
to ``airspeed``). Units understood: mass ``kg, slug, lb`` (pound-mass); pitch inertia
``kg m^2, slug ft^2``; length ``m, ft``; area ``m^2, ft^2``; speed ``m/s,
ft/s, kt``; density ``kg/m^3, slug/ft^3``; coefficients and derivatives
``-, 1/rad, 1/deg``. Unknown or missing keys and unknown units are errors.
"""

from __future__ import annotations

import codecs
import dataclasses
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import tomli_w

from .._defaults import SHED_VORTEX_X0, WAKE_SPEED_RATIO
from .._files import write_atomic
from .._validation import as_choice, as_finite_scalar, as_path, as_positive_scalar
from ..aero import WingTailGeometry
from ._atmosphere import isa_density, standard_atmosphere
from ._units import SI_UNIT, STANDARD_GRAVITY, UNITS

__all__ = ["Aircraft", "read_aircraft", "write_aircraft", "navion", "NAVION_FILE",
           "NAVION_COMPLETE_FILE", "PLAUSIBLE_RANGES", "plausible"]

#: Quantity kind of each numeric field, for units in TOML files.
_KINDS = {
    "mass": "mass", "pitch_inertia": "inertia", "wing_area": "area", "wing_span": "length",
    "wing_chord": "length", "tail_area": "area", "tail_aspect_ratio": "number",
    "tail_arm": "length", "airspeed": "speed", "density": "density", "altitude": "length",
    "wing_lift_slope": "per_angle", "tail_lift_slope": "per_angle",
    "downwash_gradient": "number", "cx_alpha": "per_angle", "cm_q": "number",
    "cz_delta_e": "per_angle", "cm_delta_e": "per_angle", "cx_u": "number", "cz_u": "number",
    "cm_u": "number", "cm_alpha": "per_angle", "cz_q": "number", "x0": "number",
    "wake_speed_ratio": "number", "gravity": "acceleration",
    "lift_coefficient": "number", "drag_coefficient": "number",
    "thrust_speed_exponent": "number",
}
#: Keys of a TOML file that are not fields, with their quantity kind: the
#: Mach number, which with ``altitude`` gives the airspeed.
_EXTRA_KINDS = {"mach": "number"}


#: Values that some aircraft can have, per field, in SI units (derivatives per
#: radian): beyond them a value is a typing or unit mistake. From model
#: aircraft (~1 kg, 0.1 m span) to the largest transports (A380: 575 t,
#: 80 m span, 845 m^2, I_y ~ 5e7 kg m^2); airspeeds to 1000 m/s; densities
#: from the ISA at 47 km to twice sea level; lift slopes to 3 pi per rad
#: (above the thin-aerofoil 2 pi); nondimensional derivatives to 1000.
PLAUSIBLE_RANGES = {
    "mass": (0.1, 2e6), "pitch_inertia": (1e-4, 1e9), "wing_area": (1e-3, 5e3),
    "wing_span": (0.05, 500.0), "wing_chord": (0.005, 100.0), "tail_area": (1e-4, 5e3),
    "tail_aspect_ratio": (0.1, 50.0), "tail_arm": (0.005, 500.0), "airspeed": (0.5, 1000.0),
    "density": (1e-3, 2.5), "wing_lift_slope": (0.0, 3 * math.pi),
    "tail_lift_slope": (0.0, 3 * math.pi), "downwash_gradient": (0.0, 1.0),
    "cx_alpha": (-1e3, 1e3), "cm_q": (-1e3, 1e3), "cz_delta_e": (-1e3, 1e3),
    "cm_delta_e": (-1e3, 1e3), "cx_u": (-1e3, 1e3), "cz_u": (-1e3, 1e3), "cm_u": (-1e3, 1e3),
    "cm_alpha": (-1e3, 1e3), "cz_q": (-1e3, 1e3), "x0": (1e-3, 1e3),
    "wake_speed_ratio": (0.01, 10.0), "gravity": (0.1, 100.0),
    "lift_coefficient": (0.0, 5.0), "drag_coefficient": (0.0, 2.0),
    "thrust_speed_exponent": (-3.0, 3.0),
}
#: Fields that must be > 0 (the others of :data:`PLAUSIBLE_RANGES` may be 0).
_POSITIVE = ("wing_lift_slope", "tail_lift_slope")


def plausible(value, key, name=None):
    """`value` as a float if it lies in ``PLAUSIBLE_RANGES[key]``, or raise naming `name`.

    Parameters
    ----------
    value : float
        In SI units.
    key : str
        A field of :class:`Aircraft` (e.g. ``"airspeed"``).
    name : str, optional
        The argument's name in the message (default `key`).
    """
    key = as_choice(key, "key", tuple(PLAUSIBLE_RANGES))  # a KeyError named no argument
    name = key if name is None else name
    low, high = PLAUSIBLE_RANGES[key]
    x = as_finite_scalar(value, name)
    if not low <= x <= high or (x == 0.0 and key in _POSITIVE):
        raise ValueError(f"{name} must be in {_range_text(key, low, high)} "
                         f"(no aircraft is outside); got {x!r}")
    return x


def _check_text(text, name):
    """Text that a UTF-8 file can hold (no lone surrogates)."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:
        raise ValueError(f"{name} must be text that UTF-8 can encode; got {text!r}") from exc


def _checked_sources(sources):
    """``sources`` as a tuple of ``(field, text)`` string pairs naming known fields."""
    if isinstance(sources, dict):
        sources = tuple(sources.items())
    if isinstance(sources, (str, bytes)) or not isinstance(sources, (tuple, list)):
        raise TypeError(f"sources must be (field, text) pairs or a dict; got "
                        f"{type(sources).__name__}")
    seen = set()
    for item in sources:
        if (not isinstance(item, (tuple, list)) or len(item) != 2
                or not all(isinstance(v, str) for v in item)):
            raise TypeError(f"sources must be (field, text) string pairs; got {item!r}")
        if item[0] not in _KINDS and item[0] != "name":
            raise ValueError(f"sources names an unknown field {item[0]!r}")
        if item[0] in seen:  # a dict of them would keep only the last
            raise ValueError(f"sources names the field {item[0]!r} twice; give one source "
                             "per field")
        seen.add(item[0])
        _check_text(item[1], f"sources[{item[0]!r}]")
    return tuple(tuple(item) for item in sources)


#: Largest relative difference between a given trim ``lift_coefficient`` and
#: the level-flight value ``m g / (q S)`` (5 %: published data sets round
#: C_L and the weight; the Navion's 0.41 of Nelson App. B is 1 % above
#: 2750 lb / (q S) at sea level and 176 ft/s).
TRIM_LIFT_RTOL = 0.05


def _check_trim_lift(aircraft):
    """A nonzero ``lift_coefficient`` must be the level-flight ``m g/(q S)`` (to 5 %)."""
    if aircraft.lift_coefficient == 0.0:
        return
    level = aircraft.trim_lift_coefficient
    if abs(aircraft.lift_coefficient - level) > TRIM_LIFT_RTOL * level:
        raise ValueError(
            f"lift_coefficient {aircraft.lift_coefficient!r} is not the level-flight lift "
            f"coefficient m g/(q S) = {level!r} of this mass, airspeed and density (to "
            f"{TRIM_LIFT_RTOL:.0%}); the complete equations are linearised about level, "
            "trimmed flight")


#: Largest relative difference between a given density and the standard
#: atmosphere's at the given altitude (0.5 %: rounding of tabulated values).
DENSITY_ALTITUDE_RTOL = 0.005


def _check_density_at_altitude(density, altitude):
    standard = isa_density(altitude)
    if abs(density - standard) > DENSITY_ALTITUDE_RTOL * standard:
        raise ValueError(
            f"density {density!r} kg/m^3 disagrees with the standard atmosphere's "
            f"{standard!r} at altitude {altitude!r} m; give one of them (or change both: "
            "Aircraft.at_altitude)")


def _range_text(key, low, high):
    unit = SI_UNIT[_KINDS[key]]
    if key == "downwash_gradient":
        return "[0, 1)"
    left = "(" if key in _POSITIVE else "["
    suffix = "" if unit == "-" else f" {unit}"
    return f"{left}{low:g}, {high:g}]{suffix}"


@dataclass(frozen=True)
class Aircraft:
    """An aircraft and its flight condition, SI units, derivatives per radian.

    Parameters
    ----------
    name : str
    mass : float
        [kg].
    pitch_inertia : float
        ``I_y`` [kg m^2].
    wing_area, wing_span, wing_chord : float
        ``S`` [m^2], ``b`` [m], mean chord ``c_w`` [m].
    tail_area : float
        Horizontal tail area ``S_t`` [m^2].
    tail_aspect_ratio : float
        ``A_t``; the tail span is ``sqrt(A_t S_t)`` and its chord ``S_t/b_t``.
    tail_arm : float
        ``l_t`` [m], wing quarter-chord to tail quarter-chord; must exceed
        ``(1 + x0) c_w/2`` so that the wing's shed vortex passes the tail.
    airspeed : float
        ``U`` [m/s].
    density : float
        ``rho`` [kg/m^3] (see :meth:`at_altitude` for the ISA value).
    wing_lift_slope : float
        ``(C_La)_inf`` of the wing [1/rad], on the wing area.
    tail_lift_slope : float
        ``(C_La)_inf,t`` [1/rad], on the tail area.
    downwash_gradient : float
        ``(d eps/d alpha)_inf`` at the tail, in [0, 1).
    cx_alpha : float
        ``C_xa`` (Eq. 22) [1/rad].
    cm_q : float
        ``C_mq`` per ``q c/(2U)`` (Eq. 24).
    cz_delta_e, cm_delta_e : float
        ``C_zde``, ``C_mde`` [1/rad] (Eq. 23-24).
    cx_u, cz_u, cm_u : float, optional
        Speed derivatives per ``u/U`` (not in the paper; default 0).
    cm_alpha : float, optional
        Wing-body ``C_ma`` [1/rad] besides the tail's (default 0).
    cz_q : float, optional
        ``C_zq`` per ``q c/(2U)`` (default 0).
    lift_coefficient : float, optional
        Trim lift coefficient ``C_L0`` of the complete small-perturbation
        equations (default 0: the paper's Eq. 18-24, without the trim
        forces' dynamic-pressure terms). Nonzero, it must be the level-flight
        ``m g/(q S)`` to 5 % (:data:`TRIM_LIFT_RTOL`); it adds ``-2 C_L0``
        to ``C_zu`` (see :mod:`unsteady_ss.aircraft._longitudinal`).
    drag_coefficient : float, optional
        Trim drag coefficient ``C_D0`` (default 0), balanced by the thrust
        in level flight; it adds ``-C_D0`` to ``C_za`` and
        ``(thrust_speed_exponent - 2) C_D0`` to ``C_xu``.
    thrust_speed_exponent : float, optional
        ``n`` of a thrust ``T ~ U^n`` (default 0: constant thrust, as Nelson
        (1998) takes it; -1: constant power).
    altitude : float or None, optional
        Geopotential altitude [m], -500 to 47000 (the range of
        :func:`~unsteady_ss.aircraft.standard_atmosphere`), for the record
        when `density` came from the standard atmosphere; it also gives the
        speed of sound of :attr:`mach`.
    x0 : float, optional
        Initial shed-vortex distance in half-chords (Eq. 12-14; default 1).
    wake_speed_ratio : float, optional
        Eq. 14 reading of the tail's shed-vortex speed (default 1).
    gravity : float, optional
        [m/s^2] (default 9.80665).
    sources : tuple of (str, str), optional
        ``(field, source)`` pairs documenting where each value came from.
    """

    name: str
    mass: float
    pitch_inertia: float
    wing_area: float
    wing_span: float
    wing_chord: float
    tail_area: float
    tail_aspect_ratio: float
    tail_arm: float
    airspeed: float
    density: float
    wing_lift_slope: float
    tail_lift_slope: float
    downwash_gradient: float
    cx_alpha: float
    cm_q: float
    cz_delta_e: float
    cm_delta_e: float
    cx_u: float = 0.0
    cz_u: float = 0.0
    cm_u: float = 0.0
    cm_alpha: float = 0.0
    cz_q: float = 0.0
    altitude: float | None = None
    lift_coefficient: float = 0.0
    drag_coefficient: float = 0.0
    thrust_speed_exponent: float = 0.0
    x0: float = SHED_VORTEX_X0
    wake_speed_ratio: float = WAKE_SPEED_RATIO
    gravity: float = STANDARD_GRAVITY
    sources: tuple = field(default=(), compare=False)

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.strip():
            raise TypeError(f"name must be a nonempty string; got {self.name!r}")
        _check_text(self.name, "name")
        for key in PLAUSIBLE_RANGES:
            object.__setattr__(self, key, plausible(getattr(self, key), key))
        if self.downwash_gradient >= 1:
            raise ValueError(f"downwash_gradient must be in [0, 1); got {self.downwash_gradient!r}")
        if self.altitude is not None:
            object.__setattr__(self, "altitude", standard_atmosphere(self.altitude).altitude)
            _check_density_at_altitude(self.density, self.altitude)
        limit = (1.0 + self.x0) * self.wing_chord / 2.0
        if self.tail_arm <= limit:
            raise ValueError(
                f"tail_arm must be > (1 + x0) c/2 = {limit!r} m (the tail must lie behind the "
                f"wing's starting vortex); got {self.tail_arm!r}"
            )
        if self.tail_area >= self.wing_area:
            raise ValueError(f"tail_area must be < wing_area = {self.wing_area!r}; "
                             f"got {self.tail_area!r}")
        _check_trim_lift(self)
        object.__setattr__(self, "sources", _checked_sources(self.sources))

    @classmethod
    def at_altitude(cls, altitude, airspeed=None, mach=None, **fields):
        """Build at `altitude` (standard-atmosphere density), from an airspeed or a Mach number.

        Parameters
        ----------
        altitude : float
            Geopotential altitude [m], -500 to 47000
            (:func:`~unsteady_ss.aircraft.standard_atmosphere`).
        airspeed : float, optional
            ``U`` [m/s].
        mach : float, optional
            Mach number, instead of `airspeed` (exactly one of the two):
            ``U = mach a`` with the speed of sound ``a`` at `altitude`.
        **fields
            The other fields of :class:`Aircraft` (not `density`).

        Examples
        --------
        >>> import unsteady_ss as us
        >>> nav = us.navion()
        >>> fields = {k: getattr(nav, k) for k in ("name", "mass", "pitch_inertia",
        ...           "wing_area", "wing_span", "wing_chord", "tail_area",
        ...           "tail_aspect_ratio", "tail_arm", "wing_lift_slope",
        ...           "tail_lift_slope", "downwash_gradient", "cx_alpha", "cm_q",
        ...           "cz_delta_e", "cm_delta_e")}
        >>> jet = us.Aircraft.at_altitude(12192.0, mach=0.7, **fields)
        >>> round(jet.airspeed, 1), round(jet.mach, 3)
        (206.5, 0.7)
        """
        air = standard_atmosphere(altitude)
        return cls(density=air.density, altitude=air.altitude,
                   airspeed=_airspeed_from(airspeed, mach, air), **fields)

    @property
    def mach(self):
        """Mach number ``U/a`` at :attr:`altitude` (standard atmosphere); None without it."""
        if self.altitude is None:
            return None
        return self.airspeed / standard_atmosphere(self.altitude).speed_of_sound

    def source(self, key):
        """Where the value of the field `key` came from ('' if not recorded).

        Parameters
        ----------
        key : str
            A field of :class:`Aircraft` (e.g. ``"cm_q"``) or ``"name"``.

        Returns
        -------
        str

        Raises
        ------
        ValueError
            If `key` is not a field of :class:`Aircraft` (a typo would
            otherwise read as "no source").
        """
        if not isinstance(key, str) or (key not in _KINDS and key != "name"):
            raise ValueError(f"key must be a field of Aircraft (e.g. 'cm_q'); got {key!r}")
        return dict(self.sources).get(key, "")

    def replace(self, **changes):
        """A copy with some fields changed (validated again).

        Parameters
        ----------
        **changes
            Field names and their new values (SI units).

        Returns
        -------
        Aircraft
        """
        return dataclasses.replace(self, **changes)

    # Derived quantities -------------------------------------------------
    @property
    def wing_aspect_ratio(self):
        """``A = b^2/S``."""
        return self.wing_span**2 / self.wing_area

    @property
    def tail_span(self):
        """``b_t = sqrt(A_t S_t)`` [m]."""
        return math.sqrt(self.tail_aspect_ratio * self.tail_area)

    @property
    def tail_chord(self):
        """``c_t = S_t / b_t`` [m]."""
        return self.tail_area / self.tail_span

    @property
    def dynamic_pressure(self):
        """``rho U^2 / 2`` [Pa]."""
        return 0.5 * self.density * self.airspeed**2

    @property
    def trim_lift_coefficient(self):
        """``m g / (q S)``: the lift coefficient of level flight."""
        return self.mass * self.gravity / (self.dynamic_pressure * self.wing_area)

    def wing_tail_geometry(self):
        """The :class:`~unsteady_ss.WingTailGeometry` of Eq. 13-16."""
        return WingTailGeometry(
            aspect_ratio=self.wing_aspect_ratio,
            tail_aspect_ratio=self.tail_aspect_ratio,
            chord_ratio=self.wing_chord / self.tail_chord,
            tail_arm=self.tail_arm / (self.wing_chord / 2.0),
            x0=self.x0,
            wake_speed_ratio=self.wake_speed_ratio,
        )


def _airspeed_from(airspeed, mach, atmosphere):
    """`airspeed` [m/s], or `mach` times the speed of sound of `atmosphere` (exactly one)."""
    if (airspeed is None) == (mach is None):
        raise ValueError("give exactly one of airspeed and mach; got "
                         + ("both" if mach is not None else "neither"))
    if airspeed is not None:
        return airspeed
    mach = as_positive_scalar(mach, "mach")
    speed = mach * atmosphere.speed_of_sound
    low, high = PLAUSIBLE_RANGES["airspeed"]
    if not low <= speed <= high:
        raise ValueError(f"mach {mach!r} gives the airspeed {speed!r} m/s at altitude "
                         f"{atmosphere.altitude!r} m, outside [{low:g}, {high:g}] m/s "
                         "(no aircraft is outside)")
    return speed


_REQUIRED = [f.name for f in dataclasses.fields(Aircraft)
             if f.default is dataclasses.MISSING and f.name not in ("density",)]


#: The version of the TOML format that :func:`read_aircraft` reads and
#: :func:`write_aircraft` writes.
FORMAT_VERSION = 1


def _convert(key, entry):
    """``(SI value, source)`` of one TOML entry (a bare number or a table)."""
    kind = _KINDS[key] if key in _KINDS else _EXTRA_KINDS[key]
    if isinstance(entry, dict):
        unknown = set(entry) - {"value", "unit", "source"}
        if unknown:
            raise ValueError(f"{key}: unknown entries {sorted(unknown)}; "
                             "allowed are value, unit, source")
        if "value" not in entry:
            raise ValueError(f"{key}: missing 'value'")
        if "unit" not in entry and kind != "number":
            raise ValueError(f"{key}: missing 'unit' (every dimensional value and every "
                             f"derivative per angle needs its unit, e.g. unit = "
                             f"{SI_UNIT[kind]!r}; one of {list(UNITS[kind])})")
        unit = entry.get("unit", SI_UNIT[kind])
        if not isinstance(unit, str) or unit not in UNITS[kind]:
            raise ValueError(f"{key}: unknown unit {unit!r}; expected one of {list(UNITS[kind])}")
        value, source = entry["value"], entry.get("source", "")
        if not isinstance(source, str):
            raise TypeError(f"{key}: source must be a string; got {source!r}")
    else:
        if kind != "number":
            raise ValueError(
                f"{key}: a dimensional value needs its unit, e.g. "
                f"{key} = {{ value = {entry!r}, unit = {SI_UNIT[kind]!r} }}")
        value, unit, source = entry, SI_UNIT[kind], ""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TypeError(f"{key} must be a number; got {value!r}")
    return float(value) * UNITS[kind][unit], source


def _load_toml(path):
    """The TOML document of `path` as a dict, or a ValueError naming the file."""
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ValueError(f"path {str(path)!r} cannot be read: {exc.strerror or exc}") from exc
    if raw.startswith(codecs.BOM_UTF8):  # some Windows editors begin UTF-8 with a BOM
        raw = raw[len(codecs.BOM_UTF8):]
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not UTF-8 text (byte {exc.start}: {raw[exc.start]:#04x}); "
                         "save the file as UTF-8") from exc
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{path}: not valid TOML: {exc}") from exc


def _name_entry(entry):
    """``(name, source)`` of the ``name`` entry: a string or ``{value, source}``."""
    if isinstance(entry, dict):
        unknown = set(entry) - {"value", "source"}
        if unknown or "value" not in entry:
            raise ValueError(f"name: expected a string or {{ value = ..., source = ... }}; "
                             f"got the keys {sorted(entry)}")
        name, source = entry["value"], entry.get("source", "")
    else:
        name, source = entry, ""
    if not isinstance(name, str) or not isinstance(source, str):
        raise TypeError(f"name must be a string (and its source a string); got {entry!r}")
    return name, source


def _fields_of(data):
    """Aircraft fields (SI) and ``(field, source)`` pairs of a TOML document."""
    unknown = set(data) - set(_KINDS) - set(_EXTRA_KINDS) - {"name", "format"}
    if unknown:
        raise ValueError(f"unknown keys {sorted(unknown)}")
    version = data.get("format", FORMAT_VERSION)
    if isinstance(version, bool) or version != FORMAT_VERSION:
        raise ValueError(f"format must be {FORMAT_VERSION} (the version this package reads); "
                         f"got {version!r}")
    fields, sources = {}, []
    for key, entry in data.items():
        if key == "format":
            continue
        value, source = _name_entry(entry) if key == "name" else _convert(key, entry)
        fields[key] = value
        if source:
            sources.append((key, source))
    return fields, sources


def _density_of(fields):
    """Fill in ``density`` from the standard atmosphere at ``altitude`` (or check both)."""
    if "density" not in fields:
        fields["density"] = isa_density(fields["altitude"])
    elif "altitude" in fields:
        _check_density_at_altitude(fields["density"], fields["altitude"])


def _airspeed_of(fields, sources):
    """Replace a ``mach`` entry by ``airspeed`` (needs ``altitude``; not with ``airspeed``)."""
    if "mach" not in fields:
        return sources
    if "airspeed" in fields:
        raise ValueError("give airspeed or mach, not both")
    if "altitude" not in fields:
        raise ValueError("mach needs altitude (the speed of sound of the standard atmosphere)")
    air = standard_atmosphere(fields["altitude"])
    mach = fields.pop("mach")
    fields["airspeed"] = _airspeed_from(None, mach, air)
    note = f"mach = {mach!r} at the standard speed of sound {air.speed_of_sound:.6g} m/s"
    text = dict(sources).get("mach")
    return [(k, v) for k, v in sources if k != "mach"] + [
        ("airspeed", f"{note}; {text}" if text else note)]


def read_aircraft(path):
    """Read an :class:`Aircraft` from a TOML file (units converted to SI).

    Parameters
    ----------
    path : path-like
        A UTF-8 TOML file of ``format = 1`` (the key may be left out). Give
        either ``density`` or ``altitude`` (ISA density), or both if they
        agree to 0.5 %; and either ``airspeed`` or, with ``altitude``,
        ``mach``.

    Returns
    -------
    Aircraft

    Raises
    ------
    ValueError
        For a path that cannot be read (missing, a folder, no permission),
        a file that is not UTF-8 or not TOML, another format version,
        unknown, missing or badly formed keys or units, and values the
        :class:`Aircraft` validation refuses (the message starts with the
        file's name and names the key; values are quoted in SI).
    TypeError
        For a `path` that is not a path, or a value that is not a number (or
        a source that is not text).

    Examples
    --------
    >>> import unsteady_ss as us
    >>> us.read_aircraft(us.NAVION_FILE).name
    'Navion'
    """
    path = as_path(path, "path")
    try:
        fields, sources = _fields_of(_load_toml(path))
        sources = _airspeed_of(fields, sources)
        missing = [k for k in _REQUIRED if k not in fields]
        if "density" not in fields and "altitude" not in fields:
            missing.append("density or altitude")
        if missing:
            raise ValueError(f"missing keys {missing}")
        _density_of(fields)
        return Aircraft(**fields, sources=tuple(sources))
    except (TypeError, ValueError) as exc:
        text = str(exc)
        raise type(exc)(text if text.startswith(f"{path}:") else f"{path}: {text}") from exc


def write_aircraft(aircraft, path):
    """Write an :class:`Aircraft` to a TOML file, SI units, with its sources.

    The document is made by ``tomli_w`` (a maintained TOML writer, so any
    text in the name and the sources, newlines and control characters
    included, reads back unchanged) and checked by reading it back before
    the file is replaced.

    Parameters
    ----------
    aircraft : Aircraft
    path : path-like
        Written completely or not at all (a temporary file in the same
        folder, then an atomic rename).

    Raises
    ------
    ValueError
        If `path` is a folder or its folder cannot be written.
    """
    if not isinstance(aircraft, Aircraft):
        raise TypeError(f"aircraft must be an Aircraft; got {type(aircraft).__name__}")
    document = {"format": FORMAT_VERSION}
    name_source = aircraft.source("name")
    document["name"] = ({"value": aircraft.name, "source": name_source} if name_source
                        else aircraft.name)
    for f in dataclasses.fields(Aircraft):
        value = getattr(aircraft, f.name)
        if f.name in ("name", "sources") or value is None:
            continue
        entry = {"value": value, "unit": SI_UNIT[_KINDS[f.name]]}
        if aircraft.source(f.name):
            entry["source"] = aircraft.source(f.name)
        document[f.name] = entry
    text = ("# unsteady_ss aircraft description (SI units; derivatives per radian)\n"
            + tomli_w.dumps(document))
    if tomllib.loads(text) != document:  # tomli_w's own guarantee, checked
        raise RuntimeError("the TOML writer did not reproduce the aircraft; not written")
    path = as_path(path, "path")
    try:  # write_atomic refuses a folder or a missing folder, naming the path
        write_atomic(path, text)
    except OSError as exc:
        raise ValueError(f"path {str(path)!r} cannot be written: {exc.strerror or exc}") from exc


#: The Navion data file shipped with the package.
NAVION_FILE = Path(__file__).with_name("data") / "navion.toml"
#: The complete Navion (speed, drag and lift terms; Nelson 1998 App. B).
NAVION_COMPLETE_FILE = Path(__file__).with_name("data") / "navion_complete.toml"
#: The Navion presets of :func:`navion`.
NAVION_DERIVATIVES = ("paper", "complete")


def navion(derivatives="paper"):
    """The Navion: the paper's preset, or the complete one of Nelson's App. B.

    Parameters
    ----------
    derivatives : {"paper", "complete"}
        ``"paper"``: at 5000 ft and 240 ft/s, as in Wells & Queijo Sec. VI
        (``data/navion.toml``; no speed derivatives: Eq. 18-24 as printed).
        ``"complete"``: at sea level and 176 ft/s with Nelson's (1998)
        App. B derivatives, the trim lift and drag and the speed terms, so
        that the longitudinal model has a phugoid
        (``data/navion_complete.toml``).

    Returns
    -------
    Aircraft
        Every value carries its source (:meth:`Aircraft.source`).
    """
    choice = as_choice(derivatives, "derivatives", NAVION_DERIVATIVES)
    return read_aircraft(NAVION_FILE if choice == "paper" else NAVION_COMPLETE_FILE)
