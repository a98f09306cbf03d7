"""The airframe: geometry, mass and inertia, independent of the flight condition."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from .._defaults import SHED_VORTEX_X0, WAKE_SPEED_RATIO
from .._validation import as_choice, as_instance, as_names
from ..aero import WingTailGeometry
from ._ranges import check_fields, check_text

__all__ = ["AIRFRAME_FIELDS", "Airframe", "LATERAL_INERTIA_FIELDS", "checked_sources",
           "recorded_source"]

#: The numeric fields of :class:`Airframe`, in order (those of the longitudinal models).
AIRFRAME_FIELDS = ("mass", "pitch_inertia", "wing_area", "wing_span", "wing_chord", "tail_area",
                   "tail_aspect_ratio", "tail_arm", "x0", "wake_speed_ratio")
#: The optional inertias of the lateral-directional models (None: not given).
LATERAL_INERTIA_FIELDS = ("roll_inertia", "yaw_inertia", "product_of_inertia")


def checked_sources(sources, fields, owner):
    """`sources` as a tuple of ``(field, text)`` string pairs, one per field of `fields`.

    Parameters
    ----------
    sources : tuple of (str, str) or dict
        Where each value came from.
    fields : collection of str
        The fields a source may name.
    owner : str
        The value class, for the messages.
    """
    if isinstance(sources, dict):
        sources = tuple(sources.items())
    as_instance(sources, "sources", (tuple, list), "(field, text) pairs or a dict")
    if not all(isinstance(item, (tuple, list)) and len(item) == 2 for item in sources):
        raise TypeError(f"sources must be (field, text) string pairs; got {sources!r}")
    # distinct: a dict would keep the last twin
    as_names([item[0] for item in sources], f"sources (fields of {owner})", tuple(sorted(fields)))
    for key, text in sources:
        check_text(text, f"sources[{key!r}]")
    return tuple(tuple(item) for item in sources)


def recorded_source(sources, key, fields, owner):
    """The source that `sources` records for the field `key` ('' if none).

    Parameters
    ----------
    sources : tuple of (str, str)
        Checked ``(field, text)`` pairs.
    key : str
        The field asked for: a ValueError if it is not one of `fields`.
    fields : tuple of str
        The fields of the value class `owner` (its name, for the message).
    owner : str
    """
    as_choice(key, f"key (a field of {owner})", fields)
    return dict(sources).get(key, "")


@dataclass(frozen=True)
class Airframe:
    """The airframe of the longitudinal equations: geometry, mass and pitch inertia (SI).

    What does not change with the flight condition. The wing-tail geometry
    of Eq. 12-16 (and so the unsteady model's fits) depends on these values
    only. Checked once, when made.

    Parameters
    ----------
    name : str
        The aircraft's name.
    mass : float
        [kg].
    pitch_inertia : float
        ``I_y`` [kg m^2].
    wing_area, wing_span, wing_chord : float
        ``S`` [m^2], ``b`` [m], mean aerodynamic chord ``c_w`` [m].
    tail_area : float
        Horizontal tail area ``S_t`` [m^2], below `wing_area`.
    tail_aspect_ratio : float
        ``A_t``; the tail span is ``sqrt(A_t S_t)`` and its chord ``S_t/b_t``.
    tail_arm : float
        ``l_t`` [m], wing quarter-chord to tail quarter-chord; must exceed
        ``(1 + x0) c_w/2`` so that the wing's shed vortex passes the tail.
    x0 : float, optional
        Initial shed-vortex distance in each surface's half-chords (Eq. 12-14;
        default 1).
    wake_speed_ratio : float, optional
        Speed of the tail's shed vortex over ``U`` in Eq. 14 (default 1).
    roll_inertia, yaw_inertia : float, optional
        ``I_x``, ``I_z`` [kg m^2] in stability axes, for the
        lateral-directional models (default None: not given; both or neither).
    product_of_inertia : float, optional
        ``I_xz = integral of x z dm`` [kg m^2] in stability axes (Etkin &
        Reid 1996, Ch. 4: ``I_x p' - I_xz r' = L``, ``I_z r' - I_xz p' =
        N``); default None (zero), given only with the two inertias, and
        ``I_xz^2 < I_x I_z``.
    sources : tuple of (str, str), optional
        ``(field, source)`` pairs documenting where each value came from
        (``"name"`` included).

    See Also
    --------
    unsteady_ss.Aircraft : an airframe at a flight condition, with its derivatives.
    unsteady_ss.FlightCondition, unsteady_ss.LongitudinalDerivatives

    Examples
    --------
    >>> import unsteady_ss as us
    >>> frame = us.navion().airframe
    >>> round(frame.wing_aspect_ratio, 3), round(frame.mean_geometric_chord, 3)
    (6.063, 1.679)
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
    x0: float = SHED_VORTEX_X0
    wake_speed_ratio: float = WAKE_SPEED_RATIO
    roll_inertia: float | None = None
    yaw_inertia: float | None = None
    product_of_inertia: float | None = None
    sources: tuple = field(default=(), compare=False, repr=False)

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.strip():
            raise TypeError(f"name must be a nonempty string; got {self.name!r}")
        check_text(self.name, "name")
        check_fields(self, AIRFRAME_FIELDS)
        limit = (1.0 + self.x0) * self.wing_chord / 2.0
        if self.tail_arm <= limit:
            raise ValueError(f"tail_arm must be > (1 + x0) c/2 = {limit!r} m (the tail must lie "
                             f"behind the wing's starting vortex); got {self.tail_arm!r}")
        if self.tail_area >= self.wing_area:
            raise ValueError(f"tail_area must be < wing_area = {self.wing_area!r}; "
                             f"got {self.tail_area!r}")
        given = [k for k in LATERAL_INERTIA_FIELDS if getattr(self, k) is not None]
        check_fields(self, given)
        if given and not {"roll_inertia", "yaw_inertia"} <= set(given):
            raise ValueError(f"roll_inertia and yaw_inertia must be given together (and "
                             f"product_of_inertia only with them); got only {given}")
        if self.product_of_inertia is not None and \
                self.product_of_inertia**2 >= self.roll_inertia * self.yaw_inertia:
            raise ValueError(f"product_of_inertia must satisfy I_xz^2 < I_x I_z (a positive "
                             f"inertia tensor); got I_xz = {self.product_of_inertia!r} with I_x "
                             f"= {self.roll_inertia!r}, I_z = {self.yaw_inertia!r}")
        object.__setattr__(self, "sources", checked_sources(
            self.sources, (*AIRFRAME_FIELDS, *LATERAL_INERTIA_FIELDS, "name"), "Airframe"))

    def replace(self, **changes):
        """Return a copy with some fields changed (checked again).

        Parameters
        ----------
        **changes
            Field names and their new values (SI units).

        Returns
        -------
        Airframe

        Raises
        ------
        TypeError
            For a name that is no field.
        ValueError
            For a value outside its plausible range, or a tail that no
            longer lies behind the wing's starting vortex.

        See Also
        --------
        unsteady_ss.Aircraft.replace : change a field of any part of an aircraft.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> frame = us.navion().airframe
        >>> round(frame.replace(wing_span=12.0).wing_aspect_ratio, 3)
        8.424
        """
        return dataclasses.replace(self, **changes)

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
    def mean_geometric_chord(self):
        """``S / b`` [m] (the chord of 14 CFR 23.333(c) and 23.341)."""
        return self.wing_area / self.wing_span

    @property
    def tail_volume(self):
        """Horizontal-tail volume ratio ``V_H = l_t S_t / (c_w S)``."""
        return self.tail_arm * self.tail_area / (self.wing_chord * self.wing_area)

    def wing_tail_geometry(self):
        """Return the :class:`~unsteady_ss.WingTailGeometry` of Eq. 13-16.

        Returns
        -------
        WingTailGeometry
            Aspect ratios, chord ratio, tail arm in wing half-chords, ``x0``
            and the wake speed ratio.

        See Also
        --------
        unsteady_ss.fit_aerodynamics : the fits made for this geometry.
        unsteady_ss.fit_wing_tail_constants : the constants of Eq. 15-16.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> geometry = us.navion().airframe.wing_tail_geometry()
        >>> round(geometry.tail_arm, 3), round(geometry.chord_ratio, 3)
        (5.614, 1.738)
        """
        geometry = self.__dict__.get("_wing_tail_geometry")
        if geometry is None:  # made and checked once per airframe (both are frozen)
            geometry = WingTailGeometry(
                aspect_ratio=self.wing_aspect_ratio,
                tail_aspect_ratio=self.tail_aspect_ratio,
                chord_ratio=self.wing_chord / self.tail_chord,
                tail_arm=self.tail_arm / (self.wing_chord / 2.0),
                x0=self.x0,
                wake_speed_ratio=self.wake_speed_ratio,
            )
            object.__setattr__(self, "_wing_tail_geometry", geometry)
        return geometry

    def source(self, key):
        """Return where the value of the field `key` came from ('' if not recorded).

        Parameters
        ----------
        key : str
            A field of :class:`Airframe` or ``"name"``.

        Returns
        -------
        str

        Raises
        ------
        ValueError
            If `key` is no field of :class:`Airframe`.

        See Also
        --------
        unsteady_ss.Aircraft.source : the source of a field of any part.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> us.navion().airframe.source("mass")[:17]
        'T69 Table X-A and'
        """
        return recorded_source(self.sources, key, (*AIRFRAME_FIELDS, *LATERAL_INERTIA_FIELDS,
                                                   "name"), "Airframe")
