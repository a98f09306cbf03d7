"""The modes of a longitudinal model: short period, phugoid, integrators, lags."""

from __future__ import annotations

import cmath
import dataclasses
import math
import numbers
import re

import numpy as np

from .._optional import optional_module
from .._record import Record
from .._timebase import airspeed_of, model_airspeed
from ._longitudinal import RIGID_BODY_STATES
from ._ranges import plausible
from ._responses import checked_system

__all__ = ["EIGENVALUE_RTOL", "HEADING_STATE", "LATERAL_STATES", "Mode", "ModeTable",
           "RIGID_BODY_SHARE", "has_states", "modes_of", "resolve_lateral_mode_arguments", "rigid_body_indices"]

#: An eigenvalue below this magnitude [1/s] is zero (an integrator), and an
#: imaginary part below this fraction of ``max(1, |lambda|)`` is rounding (a real
#: mode): eigenvalues of these models are computed to ~1e-14.
EIGENVALUE_RTOL = 1e-9
#: A mode is the rigid body's (short period, phugoid; Dutch roll, roll, spiral)
#: only if the four rigid-body states take part in it by more than this share:
#: more than half of its scaled eigenvector (longitudinal), of its
#: participation (lateral, :mod:`~unsteady_ss.aircraft._lateral_modes`);
#: otherwise it is an ``"aerodynamic lag"`` (a lag's or a loop's own mode).
RIGID_BODY_SHARE = 0.5
#: Separators python-control puts between a subsystem's name and its signal's
#: in an interconnection (``"Navion quasisteady_alpha"``), and ours (``"."``).
_NAME_SEPARATORS = ("_", ".")
# The state names python-control gives a system made without names (control.feedback,
# series, parallel): x[0], x[1], ...
_GENERIC_STATE = re.compile(r"x\[\d+\]")
# How to keep the plant's state names through a loop (docs/python_control.md).
_NAMED_LOOP_HINT = ("the loop's states are python-control's generic x[i]: pass the plant's "
                    "names, control.feedback(plant, k, ..., states=plant.state_labels), or "
                    "close the loop with control.interconnect, which names each state "
                    "<system>_<state>")
#: The rigid-body states of a lateral-directional model (``unsteady_ss.LateralModel``).
LATERAL_STATES = ("beta", "p", "r", "phi")
#: The heading, a lateral model's fifth rigid-body state with ``heading=True``.
HEADING_STATE = "psi"
# What the mode tables say of a six-DOF model, which neither names.
_SIX_DOF = ("name each part's modes from its own model (LongitudinalModel.modes(), "
            "LateralModel.modes())")


class Mode(Record):
    """One mode of a linear model: its eigenvalue, frequency, damping and time constant.

    Attributes
    ----------
    name : str
        ``"short period"``, ``"phugoid"``, ``"integrator (u)"``,
        ``"integrator (theta)"``, ``"aerodynamic lag"`` or ``"rigid-body"``;
        a lateral model's ``"spiral"``, ``"roll subsidence"``, ``"Dutch
        roll"``, ``"roll-spiral oscillation"`` or ``"heading"``.
    eigenvalue : complex
        Upper-half-plane member for a pair [1/s] (written to JSON as
        ``{"real", "imag"}``).
    natural_frequency : float
        ``|lambda|`` [rad/s].
    damping_ratio : float
        ``-Re(lambda)/|lambda|`` (1 for a real stable pole, nan at 0).
    time_constant : float
        ``-1/Re(lambda)`` [s] (inf at 0).
    rigid_body_share : float or None
        Fraction of the eigenvector (2-norm) in ``u/U, alpha, q c/(2U),
        theta`` (a lateral mode's: in ``beta, p b/(2U), r b/(2U), phi`` and
        ``psi`` if present);
        None for a mode known by its eigenvalue alone
        (:meth:`of`).
    damped_frequency, period, time_to_half, time_to_double : float
        Properties: ``Im(lambda)`` [rad/s], ``2 pi / Im(lambda)`` [s], and
        ``ln 2 / |Re(lambda)|`` [s] of a decaying or a divergent mode (inf
        otherwise).

    See Also
    --------
    ModeTable : The modes of one model, by name.
    modes_table : Classify a model's eigenvalues into modes.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> sp = us.LongitudinalModel(us.navion("complete"), "quasisteady").modes()["short period"]
    >>> round(sp.natural_frequency, 2), round(sp.damping_ratio, 2)
    (3.57, 0.58)
    >>> sp.to_dict()["eigenvalue"].keys()
    dict_keys(['real', 'imag'])
    >>> round(sp.period, 2), round(sp.time_to_half, 3), sp.time_to_double
    (2.15, 0.337, inf)
    """

    name: str
    eigenvalue: complex
    natural_frequency: float
    damping_ratio: float
    time_constant: float
    rigid_body_share: float | None = None

    @property
    def damped_frequency(self):
        """``Im(lambda)`` [rad/s]: the frequency of the oscillation (0 for a real mode)."""
        return abs(self.eigenvalue.imag)

    @property
    def period(self):
        """``2 pi / Im(lambda)`` [s] (inf for a real mode)."""
        omega = self.damped_frequency
        return 2.0 * np.pi / omega if omega > 0.0 else float("inf")

    @property
    def time_to_half(self):
        """``ln 2 / -Re(lambda)`` [s], the time to half amplitude of a decaying mode (inf
        for one that does not decay)."""
        decay = -self.eigenvalue.real
        return float(np.log(2.0) / decay) if decay > 0.0 else float("inf")

    @property
    def time_to_double(self):
        """``ln 2 / Re(lambda)`` [s], the time to double amplitude of a divergent mode (an
        unstable spiral's, MIL-F-8785C 3.3.1.3; inf for one that does not grow)."""
        growth = self.eigenvalue.real
        return float(np.log(2.0) / growth) if growth > 0.0 else float("inf")

    @classmethod
    def of(cls, name, eigenvalue):
        """Build the mode of an eigenvalue alone (a published one, say).

        Parameters
        ----------
        name : str
            The mode's name (e.g. ``"short period"``).
        eigenvalue : complex
            [1/s], finite and nonzero; either member of a pair (the mode
            keeps the one of the upper half plane).

        Returns
        -------
        Mode
            Its ``natural_frequency``, ``damping_ratio`` and
            ``time_constant`` follow from `eigenvalue`;
            ``rigid_body_share`` is None.

        Raises
        ------
        TypeError
            If `eigenvalue` is not a number.
        ValueError
            If it is not finite or is zero (no damping ratio).

        See Also
        --------
        modes_table : The modes of a model, with their eigenvectors' shares.

        Examples
        --------
        >>> from unsteady_ss import Mode
        >>> mode = Mode.of("short period", -3.0 - 4.0j)
        >>> mode.eigenvalue, mode.natural_frequency, mode.damping_ratio
        ((-3+4j), 5.0, 0.6)
        """
        if isinstance(eigenvalue, bool) or not isinstance(eigenvalue, numbers.Number):
            raise TypeError(f"eigenvalue must be a complex number; got "
                            f"{type(eigenvalue).__name__}")
        lam = complex(eigenvalue)
        if not (cmath.isfinite(lam) and lam != 0):  # |lambda| divides the damping ratio
            raise ValueError(f"eigenvalue must be finite and nonzero; got {lam!r}")
        tau = -1.0 / lam.real if lam.real != 0 else math.inf
        return cls(name, complex(lam.real, abs(lam.imag)), abs(lam), -lam.real / abs(lam), tau)


class ModeTable(Record):
    """The modes of a model, sorted by frequency: a sequence of :class:`Mode`.

    Iterating gives the modes; ``table["short period"]`` the first mode of
    that name (KeyError if none), ``table[0]`` by position.

    Attributes
    ----------
    modes : tuple of Mode
        Sorted by natural frequency.

    See Also
    --------
    modes_table : Build the table of a model.
    LongitudinalModel.modes : The table of a model object.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> table = us.LongitudinalModel(us.navion("complete"), "quasisteady").modes()
    >>> len(table), round(table["phugoid"].natural_frequency, 3)
    (2, 0.216)
    """

    modes: tuple[Mode, ...]

    def __iter__(self):
        return iter(self.modes)

    def __len__(self):
        return len(self.modes)

    def __getitem__(self, key):
        if isinstance(key, str):
            mode = next((m for m in self.modes if m.name == key), None)
            if mode is None:
                raise KeyError(f"no mode named {key!r}; the modes are {self.names()}")
            return mode
        return self.modes[key]

    def names(self):
        """Return the names of the modes, in order.

        Returns
        -------
        list of str

        See Also
        --------
        to_pandas : The whole table.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> us.LongitudinalModel(us.navion("complete"), "quasisteady").modes().names()
        ['phugoid', 'short period']
        """
        return [m.name for m in self.modes]

    def to_pandas(self):
        """Return the table as a ``pandas.DataFrame``, one row per mode.

        Returns
        -------
        pandas.DataFrame
            Columns ``name``, ``eigenvalue``, ``natural_frequency``,
            ``damping_ratio``, ``time_constant``, ``rigid_body_share``.

        See Also
        --------
        names : The names alone.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> frame = us.LongitudinalModel(us.navion("complete"), "quasisteady").modes().to_pandas()
        >>> print(frame[["name", "damping_ratio"]].round(3).to_string(index=False))
                name  damping_ratio
             phugoid          0.075
        short period          0.575
        """
        pandas = optional_module("pandas")
        columns = [f.name for f in dataclasses.fields(Mode)]
        return pandas.DataFrame([[getattr(m, c) for c in columns] for m in self.modes],
                                columns=columns)


def _state_index(labels, state):
    """The indices of the states named `state`, or ending in ``_<state>`` / ``.<state>``."""
    if state in labels:
        return [labels.index(state)]
    return [k for k, lab in enumerate(labels)
            if any(lab.endswith(sep + state) for sep in _NAME_SEPARATORS)]


def has_states(sys, states):
    """Whether `sys` has one state of each of `states` (by name, as :func:`rigid_body_indices`)."""
    labels = list(sys.state_labels)
    return all(len(_state_index(labels, state)) == 1 for state in states)


def rigid_body_indices(sys, name="sys", states=RIGID_BODY_STATES):
    """Indices of the states ``u, alpha, q, theta`` (or `states`) of `sys`, found by name.

    A state named exactly so, else the one state whose name ends with
    ``_<name>`` or ``.<name>`` (a python-control interconnection prefixes
    each subsystem's name).

    Returns
    -------
    list of int
    """
    labels = list(sys.state_labels)
    found = []
    for state in states:
        ends = _state_index(labels, state)
        if len(ends) != 1:
            generic = any(_GENERIC_STATE.fullmatch(label) for label in labels)
            raise ValueError(f"{name} must have the states {list(states)} (or one "
                             "state each whose name ends in _<state>, as in an interconnection); "
                             f"{'none' if not ends else 'several'} for {state!r} among {labels}"
                             + (f"; {_NAMED_LOOP_HINT}" if generic else ""))
        found.append(ends[0])
    return found


def modes_of(sys, airspeed, chord, reference=None):
    """The :class:`ModeTable` of checked models (kernel of :func:`~unsteady_ss.modes_table`).

    Parameters
    ----------
    sys : control.StateSpace
    airspeed, chord : float
        Checked [m/s], [m].
    reference : control.StateSpace or None
        Checked quasi-steady twin (its modes name those of `sys`).
    """
    index = rigid_body_indices(sys)
    scale = np.ones(sys.nstates)
    scale[index[0]] = 1.0 / airspeed
    scale[index[2]] = chord / (2.0 * airspeed)
    modes = _eigen_modes(np.asarray(sys.A), scale, index)
    _name_oscillations(modes)
    _name_integrators(modes)
    if reference is not None:
        _name_by_reference(modes, modes_of(reference, airspeed, chord))
    modes.sort(key=lambda m: m[2])
    return ModeTable(tuple(Mode(*m[:-2]) for m in modes))


def resolve_mode_arguments(sys, airspeed, chord, reference):
    """Checked ``(airspeed, chord)`` of :func:`~unsteady_ss.modes_table`'s arguments."""
    checked_system(sys, "sys")
    if has_states(sys, LATERAL_STATES):
        six = has_states(sys, RIGID_BODY_STATES)
        raise ValueError(f"sys holds the lateral-directional states {list(LATERAL_STATES)}"
                         + (" besides the longitudinal ones (a six-DOF model)" if six else "")
                         + ": modes_table names the longitudinal modes only; "
                         + (_SIX_DOF if six else "lateral_modes_table names the lateral ones"))
    if reference is not None:
        checked_system(reference, "reference")
        if len(reference.state_labels) != len(RIGID_BODY_STATES):
            raise ValueError(f"reference must be the quasi-steady model (states "
                             f"{list(RIGID_BODY_STATES)}); got the states "
                             f"{reference.state_labels}")
        rigid_body_indices(reference, "reference")
    index = rigid_body_indices(sys)
    if sys.nstates > len(index) and reference is None:
        raise ValueError("sys has states besides u, alpha, q, theta: give reference= (its "
                         "quasi-steady twin) so that the short period and phugoid can be named; "
                         "lag states carry most of their eigenvectors")
    if airspeed is None and airspeed_of(sys) is None and reference is not None:
        airspeed = airspeed_of(reference)
    airspeed = model_airspeed(sys, airspeed, "airspeed")
    if reference is not None:
        model_airspeed(reference, airspeed, "airspeed")
    if chord is None:
        raise ValueError("chord must be given: the wing chord [m] scales q (q c/(2U)); a "
                         "LongitudinalModel knows it")
    return plausible(airspeed, "airspeed"), plausible(chord, "wing_chord", "chord")


def resolve_lateral_mode_arguments(sys, airspeed, span):
    """Checked ``(indices of beta, p, r, phi [, psi], airspeed, span)`` of a lateral state space."""
    checked_system(sys, "sys")
    index = rigid_body_indices(sys, "sys", LATERAL_STATES)
    if has_states(sys, (HEADING_STATE,)):  # heading=True: psi is the rigid body's too
        index += rigid_body_indices(sys, "sys", (HEADING_STATE,))
    if has_states(sys, RIGID_BODY_STATES):
        raise ValueError("sys holds the longitudinal states besides the lateral ones (a six-DOF "
                         f"model): {_SIX_DOF}")
    airspeed = model_airspeed(sys, airspeed, "airspeed")
    if span is None:
        raise ValueError("span must be given: the wing span [m] scales p and r (p b/(2U)); a "
                         "LateralModel knows it")
    return index, plausible(airspeed, "airspeed"), plausible(span, "wing_span", "span")


def _eigen_modes(a, scale, index):
    """``[name, eigenvalue, |lambda|, damping, tau, share, alpha-q share, u share]`` per mode.

    One row per real eigenvalue and per complex pair (its upper member);
    names are provisional: integrators, "rigid-body" or "aerodynamic lag".
    """
    values, vectors = np.linalg.eig(a)
    u, alpha, q, theta = index
    modes = []
    for lam, vec in zip(values, vectors.T, strict=True):
        if lam.imag < -EIGENVALUE_RTOL * max(1.0, abs(lam)):
            continue
        v = np.abs(vec * scale)
        v = v / np.linalg.norm(v)
        share = float(np.sum(v[index] ** 2))
        mag = abs(lam)
        if mag < EIGENVALUE_RTOL:
            name = "integrator (u)" if v[u] >= v[theta] else "integrator (theta)"
            damping, tau = float("nan"), float("inf")
        else:
            damping = float(-lam.real / mag)
            tau = float(-1.0 / lam.real) if lam.real != 0 else float("inf")
            name = "rigid-body" if share > RIGID_BODY_SHARE else "aerodynamic lag"
        modes.append([name, complex(lam) if abs(lam.imag) > EIGENVALUE_RTOL * max(1.0, mag)
                      else complex(lam.real), float(mag), damping, tau, share,
                      float(v[alpha] ** 2 + v[q] ** 2), float(v[u] ** 2)])
    return modes


def _name_oscillations(modes):
    """The oscillatory rigid-body mode with most alpha-q share is the short period, if
    alpha and q move in it more than the speed does; the others are phugoids.

    In the scaled eigenvector (u / U, q c / 2U) a short period moves at nearly
    constant speed and a phugoid at nearly constant alpha (the classical
    picture of the two modes, e.g. Etkin & Reid, *Dynamics of Flight*): the
    Navion's short period has an alpha-q share of 0.59, its phugoid 0.002.
    So where the short period is overdamped (two real roots), the one
    oscillation left is the phugoid, not a short period.
    """
    oscillatory = [m for m in modes if m[0] == "rigid-body"
                   and abs(m[1].imag) > EIGENVALUE_RTOL * max(1.0, m[2])]
    oscillatory.sort(key=lambda m: m[-2], reverse=True)
    for k, m in enumerate(oscillatory):
        m[0] = "short period" if k == 0 and m[-2] > m[-1] else "phugoid"


def _name_integrators(modes):
    """Two zero eigenvalues: one integrator of u, one of theta."""
    counts = {"integrator (u)": 0, "integrator (theta)": 0}
    for m in modes:
        if m[0] in counts:
            counts[m[0]] += 1
            if counts[m[0]] > 1:
                m[0] = "integrator (theta)" if m[0] == "integrator (u)" else "integrator (u)"


def _name_by_reference(modes, reference_modes):
    """Name each mode of the reference's by the nearest eigenvalue of the same kind.

    An oscillation `modes` name a short period or phugoid of their own keeps that name
    where the reference has no mode of the name (a short period overdamped in the
    reference, oscillating here), instead of being called a lag.
    """
    own = [m[0] for m in modes]
    for m in modes:
        if m[0] in ("rigid-body", "aerodynamic lag", "short period", "phugoid"):
            m[0] = "aerodynamic lag"
    named = set()
    for ref in reference_modes:
        if ref.name in ("short period", "phugoid", "rigid-body") and ref.natural_frequency > 0:
            candidates = [m for m in modes if m[0] == "aerodynamic lag"
                          and (abs(m[1].imag) > 0) == (abs(ref.eigenvalue.imag) > 0)]
            if candidates:
                best = min(candidates, key=lambda m: abs(m[1] - ref.eigenvalue))
                best[0] = ref.name
                named.add(ref.name)
    for m, name in zip(modes, own, strict=True):
        if m[0] == "aerodynamic lag" and name in ("short period", "phugoid") and name not in named:
            m[0] = name
