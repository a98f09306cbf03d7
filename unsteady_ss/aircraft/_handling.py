"""Short-period reduction, handling-qualities figures, static margins, the alpha-dot comparison.

:func:`short_period_model` reduces any longitudinal model to its short
period; :func:`static_margins` gives the stick-fixed static and manoeuvre
margins of an aircraft's total derivatives; :func:`handling_qualities` gives the short-period frequency and
damping, ``n_z`` per ``alpha`` and the control anticipation parameter (CAP)
of one aerodynamics option, with the reduction's error against the full
model; :func:`alpha_dot_recovery` says how much of the unsteady model's
difference from the paper's quasi-steady model the textbook alpha-dot terms
recover.
"""

from __future__ import annotations

import control
import numpy as np

from .._record import Record
from .._timebase import airspeed_of, mark_airspeed, mark_time_base, time_base_of
from .._validation import as_instance
from ._aerodynamics import AERODYNAMICS
from ._aircraft import Aircraft
from ._model import LongitudinalModel, system_name
from ._modes import modes_of, rigid_body_indices
from ._responses import checked_system

__all__ = ["short_period_model", "HandlingQualities", "handling_qualities",
           "AlphaDotRecovery", "alpha_dot_recovery", "StaticMargins", "static_margins"]

#: States that the short-period reduction drops (constant speed; the pitch
#: attitude enters only the speed equation, through gravity).
DROPPED_STATES = ("u", "theta")


def short_period_model(sys, *, name=None):
    """Reduce a longitudinal model to its short period (constant speed).

    The classical constant-speed approximation (Nelson 1998, Ch. 4; Etkin &
    Reid 1996, Ch. 6): the speed perturbation is held at zero and its
    equation dropped; the pitch attitude ``theta``, which enters only that
    equation (through ``-g theta``), goes with it. Kept are ``alpha``, ``q``
    and every lag state (they are all driven by ``alpha`` or ``alpha - eps``
    and drive ``alpha'`` and ``q'``). The error is the coupling of the
    dropped speed to ``alpha`` and ``q`` (``C_zu - 2 C_L0``, ``C_mu``) and of
    ``alpha`` to the speed (``C_xa``): small when the short period and the
    phugoid are far apart in frequency; :func:`handling_qualities` reports it.
    Without speed derivatives (the paper's preset) ``u`` and ``theta`` do not
    couple back, and the reduction is exact for the short period.

    Parameters
    ----------
    sys : LongitudinalModel or control.StateSpace
        A model, or a continuous-time state space with the states ``u,
        alpha, q, theta`` (or, in a closed loop, names ending so) and any
        lag states.
    name : str, optional
        System name (default ``"<sys.name> short period"``), through
        :func:`~unsteady_ss.aircraft.system_name`.

    Returns
    -------
    control.StateSpace
        States ``alpha, q`` and the lag states; the inputs of `sys`; its
        outputs except ``u`` and ``theta``; the time base
        (:func:`~unsteady_ss.time_base_of`) and the airspeed [m/s] that
        `sys` records (attributes ``time_base``, ``airspeed``), if any.

    Raises
    ------
    ValueError
        For a discrete-time `sys` (its states cannot be dropped so), or
        one without the states ``u, alpha, q, theta``.

    See Also
    --------
    handling_qualities

    Examples
    --------
    >>> import unsteady_ss as us
    >>> full = us.longitudinal_model(us.navion("complete"), "quasisteady")
    >>> us.short_period_model(full).state_labels
    ['alpha', 'q']
    """
    sys = (sys.statespace() if isinstance(sys, LongitudinalModel)
           else checked_system(sys, seconds=False))
    return _reduced(sys, system_name(f"{sys.name} short period" if name is None else name))


def _reduced(sys, name):
    """:func:`short_period_model` of a checked continuous-time `sys`, named `name`."""
    index = rigid_body_indices(sys)
    dropped = {index[0], index[3]}  # u and theta
    keep = [k for k in range(sys.nstates) if k not in dropped]
    gone = {sys.state_labels[k] for k in dropped}
    rows = [k for k, o in enumerate(sys.output_labels) if o not in DROPPED_STATES and o not in gone]
    if not rows:
        raise ValueError("sys has no output other than u and theta")
    a = np.asarray(sys.A)[np.ix_(keep, keep)]
    c = np.asarray(sys.C)[np.ix_(rows, keep)]
    reduced = control.ss(a, np.asarray(sys.B)[keep], c, np.asarray(sys.D)[rows],
                         states=[sys.state_labels[k] for k in keep],
                         inputs=list(sys.input_labels),
                         outputs=[sys.output_labels[k] for k in rows], name=name, dt=0)
    if time_base_of(sys) is not None:  # the reduction keeps the time base and airspeed
        mark_time_base(reduced, time_base_of(sys))
    if airspeed_of(sys) is not None:
        mark_airspeed(reduced, airspeed_of(sys))
    return reduced


class HandlingQualities(Record):
    """Short-period handling-qualities figures of one longitudinal model.

    Attributes
    ----------
    aerodynamics : str
        The model's aerodynamics option.
    frequency, damping : float
        Short period of :func:`short_period_model`: ``omega_sp`` [rad/s],
        ``zeta_sp``.
    n_alpha : float
        Steady normal load factor per angle of attack at constant speed,
        elevator input [g/rad] (MIL-F-8785C Sec. 3.2.2.1.1): the ratio of the
        reduced model's steady ``n_z`` and ``alpha``.
    cap : float
        Control anticipation parameter ``omega_sp^2 / n_alpha`` [1/(g s^2)]
        (Bihrle 1966; MIL-F-8785C Fig. 1).
    full_frequency, full_damping : float
        The short period of the full model.
    frequency_error, damping_error : float
        ``frequency / full_frequency - 1`` and ``damping - full_damping``:
        the reduction's error.

    See Also
    --------
    handling_qualities : computes them.
    short_period_model : the reduced model they are of.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> hq = us.handling_qualities(us.navion("complete"), "quasisteady")
    >>> round(hq.n_alpha, 2), f"{hq.frequency_error:.1e}"
    (10.41, '-7.5e-04')
    """

    aerodynamics: str
    frequency: float
    damping: float
    n_alpha: float
    cap: float
    full_frequency: float
    full_damping: float
    frequency_error: float
    damping_error: float


def _short_period(model, sys, reference=None):
    """The short-period eigenvalue of `model`'s state space `sys` (`reference`: its
    quasi-steady twin's state space, built here when needed and not given)."""
    frame, condition = model.aircraft.airframe, model.aircraft.condition
    if sys.nstates <= 4:
        reference = None
    elif reference is None:
        reference = model.quasisteady.statespace(["q"])
    modes = modes_of(sys, condition.airspeed, frame.wing_chord, reference)
    found = [m for m in modes if m.name == "short period"]
    if not found:
        raise ValueError(f"{model.aircraft.name}: the model has no oscillatory short period")
    return found[0].eigenvalue


def handling_qualities(aircraft, aerodynamics="quasisteady", *, fits=None):
    """Return the short-period frequency, damping, ``n_z`` per ``alpha`` and CAP.

    Parameters
    ----------
    aircraft : Aircraft or LongitudinalModel
        An aircraft (with `aerodynamics` and `fits`), or a model.
    aerodynamics : Aerodynamics or str
        As for :class:`~unsteady_ss.LongitudinalModel` (default the paper's
        quasi-steady model); not with a model.
    fits : AerodynamicFits, optional
        For a variant with an unsteady element (else fitted here); checked
        against the airframe's geometry. Not with a model.

    Returns
    -------
    HandlingQualities
        Figures of the reduced model (:func:`short_period_model`), with the
        reduction's error against the full model's short period.

    See Also
    --------
    short_period_model, alpha_dot_recovery

    Examples
    --------
    >>> import unsteady_ss as us
    >>> hq = us.handling_qualities(us.navion("complete"), "quasisteady")
    >>> round(hq.frequency, 2), round(hq.damping, 2), round(hq.cap, 2)
    (3.57, 0.57, 1.22)
    """
    model = _model_of(aircraft, aerodynamics, fits)
    full = model.statespace(["alpha", "q", "n_z"])
    full_sp = _short_period(model, full)
    reduced = _reduced(full, f"{full.name} short period")
    eig = np.linalg.eigvals(reduced.A)
    sp = eig[np.argmin(np.abs(eig - full_sp))]  # the reduced model's short period
    dc = dict(zip(reduced.output_labels, np.ravel(control.dcgain(reduced)), strict=True))
    n_alpha = float(dc["n_z"] / dc["alpha"])  # steady pull-up: n_z = U q / g
    omega, zeta = abs(sp), -sp.real / abs(sp)
    return HandlingQualities(
        model.aerodynamics.name, float(omega), float(zeta), n_alpha, float(omega**2 / n_alpha),
        float(abs(full_sp)), float(-full_sp.real / abs(full_sp)),
        float(omega / abs(full_sp) - 1.0), float(zeta + full_sp.real / abs(full_sp)))


def _model_of(aircraft, aerodynamics, fits):
    """A :class:`LongitudinalModel` from a model, or from an aircraft and its options."""
    if isinstance(aircraft, LongitudinalModel):
        if aerodynamics != "quasisteady" or fits is not None:
            raise TypeError("a LongitudinalModel brings its aerodynamics and fits: give neither")
        return aircraft
    as_instance(aircraft, "aircraft", Aircraft, "an Aircraft or a LongitudinalModel")
    return LongitudinalModel(aircraft, aerodynamics, fits)


class AlphaDotRecovery(Record):
    """How much of the unsteady effect the alpha-dot terms recover (:func:`alpha_dot_recovery`).

    Attributes
    ----------
    values : Mapping
        ``{quantity: {aerodynamics: value}}`` for the quantities
        ``"short period frequency"`` [rad/s], ``"short period damping"`` and
        ``"|q/elevator| at omega_sp [dB]"`` (at the unsteady model's
        short-period frequency).
    fraction : Mapping
        ``{quantity: (alpha_dot - quasisteady) / (unsteady - quasisteady)}``:
        1 recovers the unsteady model's difference from the paper's
        quasi-steady model, 0 none; negative goes the other way.

    See Also
    --------
    alpha_dot_recovery : computes it.
    unsteady_ss.alpha_dot_derivatives : the terms of the alpha-dot model.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> recovery = us.alpha_dot_recovery(us.navion())
    >>> {k: round(v, 3) for k, v in recovery.values["short period frequency"].items()}
    {'unsteady': 6.397, 'quasisteady': 6.334, 'quasisteady_alpha_dot': 6.289}
    """

    values: dict[str, dict[str, float]]
    fraction: dict[str, float]


def alpha_dot_recovery(aircraft, *, fits=None):
    """Return the share of the unsteady effect that the textbook alpha-dot model recovers.

    The short period's frequency and damping and the pitch-rate gain at the
    unsteady short-period frequency, of the three presets (unsteady,
    quasi-steady, alpha-dot): how far the alpha-dot model moves from the
    paper's quasi-steady model towards the unsteady one.

    Parameters
    ----------
    aircraft : Aircraft or LongitudinalModel
        The aircraft (its three models are built), or a model: its aircraft
        and fits (whatever its aerodynamics; a model without fits, as a
        quasi-steady one, has them fitted here).
    fits : AerodynamicFits, optional
        For the unsteady model (else fitted here); checked against the
        aircraft's geometry as :func:`~unsteady_ss.longitudinal_model` does.
        Not with a model.

    Returns
    -------
    AlphaDotRecovery

    Raises
    ------
    TypeError
        If `aircraft` is neither, `fits` not
        :class:`~unsteady_ss.AerodynamicFits`, or `fits` is given with a
        model.
    ValueError
        For `fits` of another geometry, or a model without an oscillatory
        short period.

    See Also
    --------
    handling_qualities : the short-period figures of one model.
    unsteady_ss.alpha_dot_derivatives : the alpha-dot terms.

    Examples
    --------
    For the Navion the alpha-dot terms move the damping the right way, six
    times too far:

    >>> import unsteady_ss as us
    >>> recovery = us.alpha_dot_recovery(us.navion())
    >>> round(recovery.fraction["short period damping"], 2)
    6.46
    >>> model = us.LongitudinalModel(us.navion(), "unsteady")     # its aircraft and fits
    >>> round(us.alpha_dot_recovery(model).fraction["short period damping"], 2)
    6.46
    """
    if isinstance(aircraft, LongitudinalModel):
        if fits is not None:
            raise TypeError("a LongitudinalModel brings its fits: give no fits")
        aircraft, fits = aircraft.aircraft, aircraft.fits
    as_instance(aircraft, "aircraft", Aircraft, "an Aircraft or a LongitudinalModel")
    built = {a: LongitudinalModel(aircraft, a, fits) for a in AERODYNAMICS}
    models = {a: m.statespace(["q"]) for a, m in built.items()}
    poles = {a: _short_period(built[a], m, models["quasisteady"]) for a, m in models.items()}
    omega_sp = abs(poles["unsteady"])
    values = {
        "short period frequency": {a: float(abs(p)) for a, p in poles.items()},
        "short period damping": {a: float(-p.real / abs(p)) for a, p in poles.items()},
        "|q/elevator| at omega_sp [dB]": {
            a: float(20.0 * np.log10(abs(complex(np.ravel(m(1j * omega_sp))[0]))))
            for a, m in models.items()},
    }
    fraction = {k: (v["quasisteady_alpha_dot"] - v["quasisteady"])
                / (v["unsteady"] - v["quasisteady"]) for k, v in values.items()}
    return AlphaDotRecovery(values, fraction)


class StaticMargins(Record):
    """Stick-fixed static and manoeuvre margins of an aircraft (:func:`static_margins`).

    Attributes
    ----------
    static_margin : float
        ``h_n - h = -C_ma / C_La`` [mean aerodynamic chords]: the neutral
        point's distance behind the centre of gravity; positive is
        statically stable (Etkin & Reid 1996, Ch. 2).
    manoeuvre_margin : float
        ``h_m - h = -(C_ma / C_La) (1 - C_Lq / (2 mu)) - C_mq / (2 mu)``
        [mean aerodynamic chords]: the stick-fixed manoeuvre point's
        distance behind the centre of gravity, ``-dC_m/dC_L`` in a steady
        pull-up at fixed elevator (Etkin & Reid 1996, Ch. 3, manoeuvring
        flight; ``C_Lq`` kept).
    relative_density : float
        ``mu = 2 m / (rho S c)`` of the pull-up's pitch rate
        ``q c / (2 U) = Delta C_L / (2 mu)``.
    cl_alpha, cm_alpha, cm_q, cl_q : float
        The total derivatives the margins are of
        (:meth:`~unsteady_ss.LongitudinalDerivatives.totals`).

    See Also
    --------
    static_margins : computes them.
    handling_qualities : the short-period figures.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> margins = us.static_margins(us.navion("complete"))
    >>> round(margins.static_margin, 4), round(margins.manoeuvre_margin, 4)
    (0.1538, 0.2222)
    """

    static_margin: float
    manoeuvre_margin: float
    relative_density: float
    cl_alpha: float
    cm_alpha: float
    cm_q: float
    cl_q: float


def static_margins(aircraft):
    """Return the stick-fixed static and manoeuvre margins of an aircraft.

    Of the airplane's total derivatives (those of its quasi-steady model,
    :meth:`~unsteady_ss.LongitudinalDerivatives.totals`) at its flight
    condition. In a steady pull-up the pitch rate is ``q c/(2 U) = Delta
    C_L / (2 mu)``; the manoeuvre point is where the elevator to hold it
    does not change with the load factor (``C_m_alphadot`` does not enter:
    ``alpha`` is steady).

    Parameters
    ----------
    aircraft : Aircraft or LongitudinalModel
        The aircraft (a model's own).

    Returns
    -------
    StaticMargins

    Raises
    ------
    TypeError
        If `aircraft` is neither.

    See Also
    --------
    handling_qualities : the short-period frequency, damping and CAP.
    unsteady_ss.LongitudinalDerivatives.totals : the totals used.

    Notes
    -----
    Etkin & Reid (1996, Ch. 2-3). The quasi-steady model's ``alpha``-``q``
    block, with ``Z_alpha = -q S C_La / m`` (``C_D0 = 0``) and the
    ``C_Lq`` term of ``alpha'``, has the determinant ``(q S c / I_y) C_La
    (h_m - h)``: the manoeuvre margin is the short period's stiffness.

    Examples
    --------
    The Navion of Nelson (1998), App. B, at sea level and 176 ft/s:

    >>> import unsteady_ss as us
    >>> margins = us.static_margins(us.navion("complete"))
    >>> round(margins.static_margin, 3), round(margins.relative_density, 1)
    (0.154, 68.6)
    """
    if isinstance(aircraft, LongitudinalModel):
        aircraft = aircraft.aircraft
    as_instance(aircraft, "aircraft", Aircraft, "an Aircraft or a LongitudinalModel")
    frame = aircraft.airframe
    totals = aircraft.longitudinal.totals(frame)
    mu = 2.0 * frame.mass / (aircraft.condition.density * frame.wing_area * frame.wing_chord)
    static = -totals.cm_alpha / totals.cl_alpha  # h_n - h
    manoeuvre = static * (1.0 - totals.cl_q / (2.0 * mu)) - totals.cm_q / (2.0 * mu)  # h_m - h
    return StaticMargins(float(static), float(manoeuvre), float(mu), totals.cl_alpha,
                         totals.cm_alpha, totals.cm_q, totals.cl_q)
