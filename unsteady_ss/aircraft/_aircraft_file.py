"""Aircraft files: TOML with every quantity's unit and source.

Format 2 (what :func:`write_aircraft` writes) holds one table per part:

.. code-block:: toml

   format = 2
   name = { value = "Navion", source = "Nelson (1998), App. B" }

   [airframe]
   mass = { value = 2750.0, unit = "lb", source = "..." }
   wing_area = { value = 184.0, unit = "ft^2" }
   ...

   [condition]
   altitude = { value = 5000.0, unit = "ft" }   # or density = {...}
   airspeed = { value = 240.0, unit = "ft/s" }  # or, with altitude, mach = 0.22

   [longitudinal]                               # or [longitudinal_totals]
   cm_q = -18.10                                # bare numbers only for pure numbers
   ...

   [lateral]                                    # optional: the lateral-directional totals
   cn_beta = { value = 0.071, unit = "1/rad" }
   cl_p = -0.41
   ...

``[longitudinal_totals]`` gives published total derivatives instead
(``cl_alpha``, ``cm_alpha``, ``cm_q``, ``cl_q``, ``cl_delta_e``,
``cm_delta_e``, ``cx_alpha`` or ``cd_alpha``, and optionally
``cm_alpha_dot``, ``cd_u``, ``cl_u``, ``cm_u``, ``lift_coefficient``,
``drag_coefficient``, ``thrust_speed_exponent``, ``tail_lift_slope``,
``downwash_gradient``, and a ``source`` text for the set); they are split
into components by :meth:`~unsteady_ss.LongitudinalDerivatives.from_totals`,
whose rule each derived value's source records. The optional ``[lateral]``
table holds the fields of :class:`~unsteady_ss.LateralDerivatives` (the
published totals as they are); the lateral models need the airframe's
``roll_inertia`` and ``yaw_inertia`` too (and ``product_of_inertia``,
default zero).

Format 1 (the flat form: every longitudinal field at the top level) is read
too. Every dimensional value, and every derivative per angle, needs its
unit; ``density`` and ``altitude`` may both be given only if they agree
with the ISA (to 0.5 %). ``mach`` (a pure number) may replace ``airspeed``
when ``altitude`` is given. Units understood: mass ``kg, slug, lb``
(pound-mass); pitch inertia ``kg m^2, slug ft^2``; length ``m, ft``; area
``m^2, ft^2``; speed ``m/s, ft/s, kt``; density ``kg/m^3, slug/ft^3``;
coefficients and derivatives ``-, 1/rad, 1/deg``. Unknown or missing keys
and unknown units are errors.
"""

from __future__ import annotations

import dataclasses
import tomllib

import tomli_w

from .._files import load_toml, write_atomic
from .._validation import (as_choice, as_finite_scalar, as_instance, as_keys, as_path,
                           as_readable_file)
from ._aircraft import BOEING747_FILE, FIELD_PARTS, Aircraft, navion_file
from ._airframe import AIRFRAME_FIELDS, LATERAL_INERTIA_FIELDS, Airframe
from ._atmosphere import isa_density, standard_atmosphere
from ._condition import FlightCondition, airspeed_from
from ._derivatives import LONGITUDINAL_FIELDS, LongitudinalDerivatives
from ._lateral import LATERAL_FIELDS, LateralDerivatives
from ._ranges import FIELD_KINDS, check_text
from ._units import SI_UNIT, UNITS

__all__ = ["FORMAT_VERSION", "READABLE_VERSIONS", "boeing747", "navion", "read_aircraft",
           "write_aircraft"]

#: The format :func:`write_aircraft` writes.
FORMAT_VERSION = 2
#: The formats :func:`read_aircraft` reads (1: the flat form, every field at the top level).
READABLE_VERSIONS = (1, 2)
#: Quantity kinds of the keys of ``[longitudinal_totals]``.
TOTALS_KINDS = {
    "cl_alpha": "per_angle", "cm_alpha": "per_angle", "cm_q": "number", "cl_q": "number",
    "cl_delta_e": "per_angle", "cm_delta_e": "per_angle", "cx_alpha": "per_angle",
    "cd_alpha": "per_angle", "cm_alpha_dot": "number", "cd_u": "number", "cl_u": "number",
    "cm_u": "number", "lift_coefficient": "number", "drag_coefficient": "number",
    "thrust_speed_exponent": "number", "tail_lift_slope": "per_angle",
    "downwash_gradient": "number",
}
#: The rate and alpha-dot derivatives, per ``q c/(2U)``, ``alpha' c/(2U)``, ``p b/(2U)``,
#: ``r b/(2U)``: pure numbers whose "per rad" in a publication is that of the rate.
_RATE_DERIVATIVES = ("cm_q", "cl_q", "cz_q", "cm_alpha_dot", "cz_alpha_dot", "cl_p", "cl_r",
                     "cn_p", "cn_r", "cy_p", "cy_r")
#: Totals that are also component fields, under the same name (their sources carry over).
_SAME_NAMED = ("cm_q", "cm_delta_e", "cx_alpha", "cm_u", "lift_coefficient",
               "drag_coefficient", "thrust_speed_exponent", "tail_lift_slope",
               "downwash_gradient")


def _required(cls):
    """The fields of the dataclass `cls` without a default, each as a one-key alternative."""
    return tuple((f.name,) for f in dataclasses.fields(cls)
                 if f.default is dataclasses.MISSING and f.name != "name")


_V2_TABLES = ("airframe", "condition", "longitudinal", "longitudinal_totals", "lateral")
#: ``{table: (allowed keys, required keys)}``, a required entry a tuple of alternatives
#: (``("density", "altitude")``: one of them), as :func:`~unsteady_ss._validation.as_keys`
#: checks them; the tables 2 and 1 are the documents of format 2 and of format 1 (flat),
#: "entry" and "name" the keys of a value's own table.
_KEYS = {
    "airframe": ((*AIRFRAME_FIELDS, *LATERAL_INERTIA_FIELDS), _required(Airframe)),
    "condition": (("airspeed", "density", "altitude", "gravity", "mach"),
                  (("airspeed", "mach"), ("density", "altitude"))),
    "longitudinal": (LONGITUDINAL_FIELDS, _required(LongitudinalDerivatives)),
    "lateral": (LATERAL_FIELDS, _required(LateralDerivatives)),
    "longitudinal_totals": (tuple(TOTALS_KINDS), tuple(
        (k,) for k in ("cl_alpha", "cm_alpha", "cm_q", "cl_delta_e", "cm_delta_e"))),
    "entry": (("value", "unit", "source"), (("value",),)),  # mass = { value, unit, source }
    "name": (("value", "source"), (("value",),)),
    2: (("format", "name", *_V2_TABLES), (("name",), ("airframe",), ("condition",))),
    1: (("format", "name", *(k for k in FIELD_KINDS if k in FIELD_PARTS), "mach"),
        (("name",), *_required(Airframe), ("airspeed", "mach"),
         *_required(LongitudinalDerivatives), ("density", "altitude"))),
}
_HEADER = "# unsteady_ss aircraft description (SI units; derivatives per radian)\n"


def _convert(key, entry, kind):
    """``(SI value, source)`` of one TOML entry (a bare number or a table)."""
    if isinstance(entry, dict):
        as_keys(entry, f"[{key}]", *_KEYS["entry"])
    else:
        entry = {"value": entry}
    if "unit" not in entry and kind != "number":
        raise ValueError(f"{key}: a dimensional value needs its unit (so does a derivative per "
                         f"angle), e.g. {key} = {{ value = {entry['value']!r}, unit = "
                         f"{SI_UNIT[kind]!r} }}; one of {list(UNITS[kind])}")
    if kind == "number" and entry.get("unit", "-") != "-" and key in _RATE_DERIVATIVES:
        raise ValueError(f"{key}: unit must be '-' (a pure number); got {entry['unit']!r}: a "
                         "rate or alpha-dot derivative is per q c/(2U) or alpha' c/(2U) (p "
                         "b/(2U), r b/(2U)), so the 'per rad' of a published one is that of the "
                         f"rate's: give the value bare ({key} = {entry['value']!r})")
    unit = as_choice(entry.get("unit", SI_UNIT[kind]), f"{key}: unit", tuple(UNITS[kind]))
    source = entry.get("source", "")
    check_text(source, f"{key}: source")
    return as_finite_scalar(entry["value"], key) * UNITS[kind][unit], source


def _name_entry(entry):
    """``(name, source)`` of the ``name`` entry: a string or ``{value, source}``.

    The name itself is the airframe's to check (a nonempty string).
    """
    entry = entry if isinstance(entry, dict) else {"value": entry}
    as_keys(entry, "[name]", *_KEYS["name"])
    check_text(entry.get("source", ""), "name: source")
    return entry["value"], entry.get("source", "")


def _table(entries, table, kinds):
    """``({key: SI value}, {key: source})`` of the table `table`, its keys checked."""
    as_keys(as_instance(entries, table, dict, "a table"), f"[{table}]", *_KEYS[table])
    values, sources = {}, {}
    for key, entry in entries.items():
        values[key], source = _convert(key, entry, kinds[key])
        if source:
            sources[key] = source
    return values, sources


def _condition(values, sources):
    """The :class:`FlightCondition` of a file's condition entries (``mach`` or ``airspeed``)."""
    if "mach" in values:
        if "altitude" not in values:
            raise ValueError("mach needs altitude (the speed of sound of the standard atmosphere)")
        air = standard_atmosphere(values["altitude"])
        mach = values.pop("mach")
        values["airspeed"] = airspeed_from(values.get("airspeed"), mach, air)  # not both
        note = f"mach = {mach!r} at the standard speed of sound {air.speed_of_sound:.6g} m/s"
        text = sources.pop("mach", "")
        sources["airspeed"] = f"{note}; {text}" if text else note
    if "density" not in values:
        values["density"] = isa_density(values["altitude"])
    return FlightCondition(**values, sources=tuple(sources.items()))


def _totals(frame, entries):
    """The :class:`LongitudinalDerivatives` split from a ``[longitudinal_totals]`` table."""
    entries = dict(as_instance(entries, "longitudinal_totals", dict, "a table"))
    source = entries.pop("source", "")
    check_text(source, "longitudinal_totals.source")
    values, sources = _table(entries, "longitudinal_totals", TOTALS_KINDS)
    data = LongitudinalDerivatives.from_totals(frame, **values, source=source)
    notes = dict(data.sources)
    notes.update({k: v for k, v in sources.items() if k in _SAME_NAMED})
    return data.replace(sources=tuple(notes.items()))


def _parts(name_entry, tables):
    """The parts of a document: its ``name`` entry and its tables ``{table: entries}``."""
    name, name_source = _name_entry(name_entry)
    kinds = {**FIELD_KINDS, "mach": "number"}
    values, sources = _table(tables["airframe"], "airframe", kinds)
    if name_source:
        sources["name"] = name_source
    frame = Airframe(name=name, **values, sources=tuple(sources.items()))
    condition = _condition(*_table(tables["condition"], "condition", kinds))
    lateral = None
    if "lateral" in tables:
        values, sources = _table(tables["lateral"], "lateral", kinds)
        lateral = LateralDerivatives(**values, sources=tuple(sources.items()))
    if "longitudinal_totals" in tables:
        return frame, condition, _totals(frame, tables["longitudinal_totals"]), lateral
    values, sources = _table(tables["longitudinal"], "longitudinal", kinds)
    return (frame, condition, LongitudinalDerivatives(**values, sources=tuple(sources.items())),
            lateral)


def _parts_v2(data):
    """The parts of a format-2 document."""
    as_keys(data, "", *_KEYS[2])
    if ("longitudinal" in data) == ("longitudinal_totals" in data):
        raise ValueError("give one of the tables [longitudinal] (components) and "
                         "[longitudinal_totals] (published totals)")
    return _parts(data["name"], data)


def _parts_v1(data):
    """The parts of a format-1 (flat) document: its fields grouped into the tables of format 2."""
    tables = sorted(k for k in data if k in _V2_TABLES)
    if tables:
        raise ValueError(f"tables {tables} belong to format 2: add format = 2 at the top")
    as_keys(data, "", *_KEYS[1])
    grouped = {"airframe": {}, "condition": {}, "longitudinal": {}}
    for key, entry in data.items():
        if key not in ("format", "name"):
            grouped["condition" if key == "mach" else FIELD_PARTS[key]][key] = entry
    return _parts(data["name"], grouped)


def read_aircraft(path):
    """Read an :class:`~unsteady_ss.Aircraft` from a TOML file (units converted to SI).

    Parameters
    ----------
    path : path-like
        A UTF-8 TOML file of format 2 (tables ``[airframe]``,
        ``[condition]`` and ``[longitudinal]`` or ``[longitudinal_totals]``)
        or format 1 (every field at the top level; ``format = 1`` may be
        left out). Give either ``density`` or ``altitude`` (ISA density), or
        both if they agree to 0.5 %; and either ``airspeed`` or, with
        ``altitude``, ``mach``.

    Returns
    -------
    Aircraft

    Raises
    ------
    ValueError
        For a path that cannot be read (missing, no permission) or is no
        regular file (a folder, device, named pipe or socket),
        a file that is not UTF-8 or not TOML, another format version,
        unknown, missing or badly formed keys or units, and values the parts
        refuse (the message starts with the file's name and names the key;
        values are quoted in SI).
    TypeError
        For a `path` that is not a path, a table that is not a table, or a
        value that is not a number (or a source that is not text).

    See Also
    --------
    write_aircraft, unsteady_ss.navion

    Examples
    --------
    >>> import unsteady_ss as us
    >>> us.read_aircraft(us.NAVION_FILE).name
    'Navion'
    """
    path = as_readable_file(path, "path")
    try:
        data = load_toml(path)
        version = data.get("format", 1)
        if isinstance(version, bool) or version not in READABLE_VERSIONS:
            raise ValueError(f"format must be one of {list(READABLE_VERSIONS)} (the versions "
                             f"this package reads); got {version!r}")
        parts = _parts_v2(data) if version == 2 else _parts_v1(data)
        return Aircraft(*parts)
    except (TypeError, ValueError) as exc:
        text = str(exc)
        named = text.startswith((f"{path}:", f"path {str(path)!r}"))
        raise type(exc)(text if named else f"{path}: {text}") from exc


def _entries(part, fields):
    """The format-2 table of one part: ``{field: {value, unit, source?}}``."""
    table = {}
    for key in fields:
        value = getattr(part, key)
        if value is None:
            continue
        entry = {"value": value, "unit": SI_UNIT[FIELD_KINDS[key]]}
        if part.source(key):
            entry["source"] = part.source(key)
        table[key] = entry
    return table


def write_aircraft(aircraft, path):
    """Write an :class:`~unsteady_ss.Aircraft` to a TOML file (format 2, SI units, sources).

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
    TypeError
        If `aircraft` is not an :class:`~unsteady_ss.Aircraft` or `path` is
        not a path.
    ValueError
        If `path` is a folder or its folder cannot be written.

    See Also
    --------
    read_aircraft : the inverse.
    unsteady_ss.Aircraft.replace : change values before writing.

    Examples
    --------
    >>> import pathlib, tempfile, unsteady_ss as us
    >>> ac = us.navion().replace(mass=1300.0)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = pathlib.Path(folder) / "heavy.toml"
    ...     us.write_aircraft(ac, path)
    ...     back = us.read_aircraft(path)
    >>> back == ac, back.source("cm_q") == ac.source("cm_q")
    (True, True)
    """
    as_instance(aircraft, "aircraft", Aircraft)
    name_source = aircraft.source("name")
    document = {"format": FORMAT_VERSION,
                "name": ({"value": aircraft.name, "source": name_source} if name_source
                         else aircraft.name),
                "airframe": _entries(aircraft.airframe, (*AIRFRAME_FIELDS,
                                                         *LATERAL_INERTIA_FIELDS)),
                "condition": _entries(aircraft.condition, ("altitude", "airspeed", "density",
                                                            "gravity")),
                "longitudinal": _entries(aircraft.longitudinal, LONGITUDINAL_FIELDS)}
    if aircraft.lateral is not None:
        document["lateral"] = _entries(aircraft.lateral, LATERAL_FIELDS)
    text = _HEADER + tomli_w.dumps(document)
    if tomllib.loads(text) != document:  # tomli_w's own guarantee, checked
        raise RuntimeError("the TOML writer did not reproduce the aircraft; not written")
    path = as_path(path, "path")
    try:  # write_atomic refuses a folder or a missing folder, naming the path
        write_atomic(path, text)
    except OSError as exc:
        raise ValueError(f"path {str(path)!r} cannot be written: {exc.strerror or exc}") from exc


def navion(derivatives="paper"):
    """Return the Navion: the paper's preset, or the complete one of Nelson's App. B.

    Parameters
    ----------
    derivatives : {"paper", "complete"}
        ``"paper"``: at 5000 ft and 240 ft/s, as in Wells & Queijo Sec. VI
        (``data/navion.toml``; no speed derivatives: Eq. 18-24 as printed).
        ``"complete"``: at sea level and 176 ft/s with Nelson's (1998)
        App. B derivatives, the trim lift and drag and the speed terms, so
        that the longitudinal model has a phugoid, and his lateral-directional
        derivatives and inertias (``data/navion_complete.toml``).

    Returns
    -------
    Aircraft
        Every value carries its source (:meth:`Aircraft.source`).

    See Also
    --------
    read_aircraft, unsteady_ss.LongitudinalModel

    Examples
    --------
    >>> import unsteady_ss as us
    >>> us.navion("complete").condition.altitude
    0.0
    """
    return read_aircraft(navion_file(derivatives))


def boeing747():
    """Return the Boeing 747-100 in approach: a transport-size preset for the CS-25 gust rules.

    Heffley & Jewell's (NASA CR-2144, 1972) flight condition 2: sea level,
    Mach 0.25 (85.1 m/s), gear up, 20 degrees of flap, 564,032 lb; their
    published total derivatives split into the model's wing and tail by
    :meth:`~unsteady_ss.LongitudinalDerivatives.from_totals` on the
    horizontal tail of Hanke's (1970) simulation model
    (``data/boeing747.toml``, every value with its source). It is the one of
    their 747 conditions within the incompressible model's Mach limit (0.3):
    an example of the rules on a large airplane, not a certification case of
    the 747, whose design speeds lie near Mach 0.8.

    Returns
    -------
    Aircraft
        Every value carries its source (:meth:`Aircraft.source`).

    See Also
    --------
    navion : the paper's airplane.
    unsteady_ss.tuned_gust_sweep, unsteady_ss.continuous_turbulence_loads : the CS-25 gust rules.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> ac = us.boeing747()
    >>> round(ac.condition.airspeed, 1), round(ac.longitudinal.wing_lift_slope, 3)
    (85.1, 5.246)
    """
    return read_aircraft(BOEING747_FILE)
