"""Unsteady and quasi-steady longitudinal aircraft models (Eq. 18-28).

Perturbation equations about level flight, stability axes (Eq. 18-21):

.. math::
   \\dot u = -g\\theta + \\frac{\\rho U^2 S}{2m} C_x, \\quad
   \\dot\\alpha = q + \\frac{\\rho U S}{2m} C_z, \\quad
   \\dot q = \\frac{\\rho U^2 S c}{2 I_y} C_m, \\quad \\dot\\theta = q,

with (Eq. 22-24)

.. math::
   C_x = C_{x\\alpha}\\alpha, \\quad
   C_z = -\\Big[C_{Lw} + \\frac{S_t}{S} C_{Lt}\\Big] + C_{z\\delta_e}\\delta_e, \\quad
   C_m = -\\frac{l_t S_t}{c S} C_{Lt} + C_{mq}\\frac{q c}{2U} + C_{m\\delta_e}\\delta_e,

where the wing lift ``C_Lw``, the downwash ``eps`` and the tail lift
``C_Lt`` are the Duhamel integrals of Eq. 8-10 over ``alpha`` and
``alpha - eps``. The unsteady model realises each with the lag states of
fits made for this aircraft's own wing and tail; the quasi-steady model
replaces every indicial function with its final value (as the paper does):
``C_Lw = C_Law alpha``, ``eps = (d eps/d alpha) alpha``,
``C_Lt = C_Lat (alpha - eps)``.

**The complete small-perturbation equations.** About level (``gamma0 =
theta0 = 0``), trimmed flight, in stability axes, the linearised equations
of the rigid aircraft are (Nelson 1998, Ch. 3-4; Etkin & Reid 1996, Ch. 4)
``m u' = Delta X - m g theta``, ``m U (alpha' - q) = Delta Z`` (``w = U
alpha``; gravity's normal share is balanced by the trim lift), ``I_y q' =
Delta M``, ``theta' = q``. A force ``X = qbar S C_X`` with ``qbar = rho (U
+ u)^2/2`` changes by ``Delta X = (rho U^2 S/2) [Delta C_X + 2 C_X0 u/U]``:
the dynamic pressure's share multiplies the trim coefficient, and trim
means ``C_x0 = C_T0 - C_D0 = 0``, ``C_z0 = -C_L0 = -m g/(qbar S)``, ``C_m0
= 0``. Dividing by ``m``, ``m U`` and ``I_y`` gives Eq. 18-21 with

.. math::
   \\Delta C_x = (C_{xu} + (n - 2) C_{D0}) \\frac{u}{U} + C_{x\\alpha}\\alpha, \\quad
   \\Delta C_z = (C_{zu} - 2 C_{L0}) \\frac{u}{U} - C_{D0}\\alpha
     + C_{zq} \\frac{q c}{2U} + [\\text{Eq. 23}], \\quad
   \\Delta C_m = C_{mu} \\frac{u}{U} + C_{m\\alpha}\\alpha + [\\text{Eq. 24}]:

``-2 C_L0 u/U`` is the trim lift's dynamic-pressure term (``2 C_z0``),
``-C_D0 alpha`` the trim drag turned with the velocity, and ``(n - 2) C_D0
= C_Tu`` the speed derivative of a thrust ``T ~ U^n`` (``C_T = T/(q S)``,
``C_T0 = C_D0``); its own ``2 C_T0`` cancels the drag's ``-2 C_D0`` (trim:
``C_x0 = 0``). The thrust is fixed to the body, so it does not turn with
``alpha``. ``cx_u = -C_Du``, ``cz_u = -C_Lu``, ``cm_u``, ``cm_alpha``
(wing-body) and ``cz_q`` are the aircraft's further derivatives.
**Eq. 18-24 are the special case** ``cx_u = cz_u = cm_u = cm_alpha = cz_q
= 0``, ``lift_coefficient = drag_coefficient = 0``: every added term
vanishes and the rows above are Eq. 22-24 exactly; then ``u`` and ``theta``
are pure integrators (two zero eigenvalues, no phugoid).

**The textbook alpha-dot model** (``aerodynamics="quasisteady_alpha_dot"``)
is the quasi-steady model with the downwash at the tail lagging the wing's
``alpha`` by the tail's transport time ``tau = l_t/U``, ``eps(t) = (d eps/d
alpha) alpha(t - tau) ~ (d eps/d alpha)(alpha - tau alpha')`` (Nelson 1998,
Ch. 3; Etkin & Reid 1996, Ch. 5, the alpha-dot derivatives). The tail's
extra lift gives, per ``alpha' c/(2U)`` (:func:`alpha_dot_derivatives`),
``C_z_alphadot = -2 V_H a_t (d eps/d alpha)`` and ``C_m_alphadot = -2 V_H
a_t (l_t/c)(d eps/d alpha)``, ``V_H = l_t S_t/(c S)``, the paper's tail
(efficiency 1). Since ``alpha'`` then stands on both sides of Eq. 19 (and in
Eq. 20), the rows are solved for ``alpha'`` exactly, not truncated.
"""

from __future__ import annotations

import copy
import functools
import warnings
from dataclasses import dataclass

import control
import numpy as np

from .._defaults import EI_BAND, EI_RTOL, FIT_GRID_POINTS, FIT_WINDOW, WING_TERMS
from .._timebase import TimeBase, mark_airspeed, mark_time_base, model_airspeed, require_seconds
from .._validation import as_choice, as_flag, as_int, as_positive_scalar
from ..aero import downwash_tail_blocks
from ..aero import ei_fit_options, fit_ei_term
from ..aero import wing_lift_indicial
from ..aero import fit_wing_tail_constants
from ..lti import connect_blocks, gain_block, signal_name
from ..lti import ExponentialModel, fit_exponentials
from ._aircraft import Aircraft, plausible
from ._atmosphere import CompressibilityWarning
from ._gust_model import gust_inputs

__all__ = [
    "AerodynamicFits",
    "FIT_WARNING_ERROR",
    "FitQualityWarning",
    "alpha_dot_derivatives",
    "check_fits",
    "fit_aerodynamics",
    "longitudinal_model",
    "Mode",
    "modes_table",
    "RIGID_BODY_STATES",
    "ACCELERATIONS",
    "AERODYNAMICS",
]

RIGID_BODY_STATES = ("u", "alpha", "q", "theta")
#: An eigenvalue below this magnitude [1/s] is zero (an integrator), and an
#: imaginary part below this fraction of max(1, |lambda|) is rounding (a real
#: mode): eigenvalues of these models are computed to ~1e-14.
EIGENVALUE_RTOL = 1e-9
#: The aerodynamics options of :func:`longitudinal_model`, in the order the comparisons list them.
AERODYNAMICS = ("unsteady", "quasisteady", "quasisteady_alpha_dot")
#: Accelerometer outputs of the longitudinal models: specific force at the
#: cg, a_x positive forward and a_z positive down [m/s^2], n_z = -a_z/g [g].
ACCELERATIONS = ("a_x", "a_z", "n_z")
_OUTPUTS = ["u", "alpha", "q", "theta", "a_x", "a_z", "n_z", "CL_w", "CL_t", "eps"]
#: Mach number above which :func:`longitudinal_model` warns: the indicial
#: functions are incompressible, and the Prandtl-Glauert factor
#: ``1/sqrt(1 - M^2)`` of compressible flow reaches 1.05 there (5 % more
#: lift slope than the model has), the usual limit of incompressible theory.
INCOMPRESSIBLE_MACH_LIMIT = 0.3
#: Fits kept by :func:`fit_aerodynamics`, per geometry and options (the fit
#: is deterministic and costs about 0.2 s; a Monte-Carlo study, the main
#: job and a notebook ask for the same aircraft's fits again and again).
FIT_CACHE_SIZE = 32


#: :func:`fit_aerodynamics` warns (:class:`FitQualityWarning`) when a fitted
#: indicial function misses the exact one (Eq. 12-14) by more than this,
#: relative to its final value, anywhere on the fit window: the wing's
#: exponentials, or the paper's one-lag forms of the tail lift (Eq. 15) and
#: the downwash (Eq. 16). The Navion's: 0.007, 0.042 and 0.023; a 3 m span
#: or a 40 m tail arm gives 0.29-0.30 for the downwash.
FIT_WARNING_ERROR = 0.1


class FitQualityWarning(UserWarning):
    """A fitted indicial function is far from the exact one for this geometry.

    The unsteady model built with such fits realises the fitted functions,
    not Eq. 12-14: its lag dynamics are then only as good as the fit's
    recorded error (:attr:`AerodynamicFits.constants_errors`,
    :attr:`AerodynamicFits.wing_max_error`).
    """


@dataclass(frozen=True)
class AerodynamicFits:
    """The indicial-function fits of one aircraft, in half-chord time.

    Attributes
    ----------
    wing : ExponentialModel
        Eq. 12 fit, normalised (final value 1).
    wing_max_error : float
        Its max error against Eq. 12 on the fit window.
    constants : WingTailConstants
        ``a, b, f, g, h`` of Eq. 15-16 for this aircraft's geometry.
    constants_errors : dict
        Their errors against Eq. 13-14.
    ei : EiTermFit
        Rational model of the Ei term (delay ``s* = l_t/(c/2) - 1 - x0``).
    geometry : WingTailGeometry or None
        The geometry the fits were made for; :func:`longitudinal_model`
        refuses them for an aircraft of another geometry.
    """

    wing: ExponentialModel
    wing_max_error: float
    constants: object
    constants_errors: dict
    ei: object
    geometry: object = None


def fit_aerodynamics(aircraft, *, wing_terms=WING_TERMS, ei_rtol=EI_RTOL, band=EI_BAND,
                     s_max=None):
    """Fit the indicial functions of `aircraft`'s wing and tail.

    Parameters
    ----------
    aircraft : Aircraft
    wing_terms : int
        Exponentials for Eq. 12 (default 2).
    ei_rtol : float
        Tolerance of the Ei-term model on `band`.
    band : (float, float)
        Reduced-frequency band (per wing half-chord) of the Ei-term model.
    s_max : float, optional
        Fit window in half-chords (default ``max(FIT_WINDOW, 3 s*)``, 30
        half-chords or three times the downwash pole's location).

    Returns
    -------
    AerodynamicFits
        A copy of the fits kept for this geometry and these options (the
        last :data:`FIT_CACHE_SIZE` are kept: the fit is deterministic).

    Warns
    -----
    FitQualityWarning
        When a fit misses its exact function by more than
        :data:`FIT_WARNING_ERROR` of the final value.
    """
    _check_aircraft(aircraft)
    wing_terms = as_int(wing_terms, "wing_terms", minimum=1, maximum=6)
    options = ei_fit_options(band, ei_rtol, names={"rtol": "ei_rtol"})
    geometry = aircraft.wing_tail_geometry()
    if s_max is None:
        s_max = max(FIT_WINDOW, 3.0 * geometry.singularity_location)
    s_max = as_positive_scalar(s_max, "s_max")
    # a copy of the kept fits: nothing the caller does to them reaches the cache
    fits = copy.deepcopy(_fitted(geometry, float(aircraft.x0), wing_terms, options["band"],
                                 options["rtol"], s_max))
    errors = {"wing lift (Eq. 12)": fits.wing_max_error,
              "tail lift (Eq. 15 against Eq. 14)": fits.constants_errors["tail_lift"]["max"],
              "downwash (Eq. 16 against Eq. 13)": fits.constants_errors["downwash"]["max"]}
    poor = {k: v for k, v in errors.items() if not v <= FIT_WARNING_ERROR}
    if poor:  # each call warns, the kept fits too
        warnings.warn("the fitted indicial functions miss the exact ones for this geometry: "
                      + ", ".join(f"{k} by {v:.3g}" for k, v in poor.items())
                      + f" of the final value (above {FIT_WARNING_ERROR:g}); the unsteady model "
                      "realises the fits", FitQualityWarning, stacklevel=2)
    return fits


@functools.lru_cache(maxsize=FIT_CACHE_SIZE)
def _fitted(geometry, x0, wing_terms, band, rtol, s_max):
    """The fits of :func:`fit_aerodynamics` for validated, hashable arguments (kept)."""
    s = np.linspace(0.0, s_max, FIT_GRID_POINTS)
    wing = fit_exponentials(s, wing_lift_indicial(s, geometry.aspect_ratio, x0), wing_terms,
                            final_value=1.0)
    if not wing.success:
        raise ValueError(f"the wing-lift fit failed: {wing.message}")
    constants = fit_wing_tail_constants(geometry, s_max=s_max)
    if not constants.success:
        raise ValueError(f"the wing-tail constants could not be fitted: {constants.message}")
    try:
        ei = fit_ei_term(geometry.singularity_location, band=band, rtol=rtol)
    except ValueError as exc:  # the tolerance cannot be met
        raise ValueError(f"ei_rtol: {exc}") from exc
    return AerodynamicFits(wing.model, wing.max_error, constants.constants, constants.errors, ei,
                           geometry)


def _check_aircraft(aircraft):
    if not isinstance(aircraft, Aircraft):
        raise TypeError(f"aircraft must be an Aircraft; got {type(aircraft).__name__}")


def _unsteady_switches(quasi, switches):
    """The four switches as booleans (default True), refused for the quasi-steady model."""
    given = [k for k, v in switches.items() if v is not None]
    if quasi and given:
        raise TypeError(f"{given[0]} applies only to the unsteady model; the quasi-steady model "
                        "has every element at its final value")
    return tuple(True if v is None else as_flag(v, k) for k, v in switches.items())


def _rigid_body(ac, alpha_dot=False, gust=False):
    """Eq. 18-24 (with the complete equations' terms) without the lift terms:
    states u, alpha, q, theta; inputs elevator, CL_w, CL_t (the aerodynamic
    blocks close the loop). With `alpha_dot`, the alpha-dot derivatives of
    :func:`alpha_dot_derivatives` enter Eq. 19-20, solved for alpha'. With
    `gust`, a fourth input ``alpha_g_w`` (the wing's effective gust angle):
    every entry of the alpha column of A is aerodynamic (``C_x_alpha``,
    ``-C_D0``, the wing-body ``C_m_alpha``; Eq. 19's ``q`` and gravity are
    in other columns), so the gust raises the aerodynamic angle in them by
    the same column, and a steady gust changes alpha by ``-w/U`` only."""
    kx = ac.density * ac.airspeed**2 * ac.wing_area / (2.0 * ac.mass)  # Eq. 18
    kz = ac.density * ac.airspeed * ac.wing_area / (2.0 * ac.mass)  # Eq. 19
    km = ac.density * ac.airspeed**2 * ac.wing_area * ac.wing_chord / (2.0 * ac.pitch_inertia)  # Eq. 20
    qc = ac.wing_chord / (2.0 * ac.airspeed)
    inv_u = 1.0 / ac.airspeed
    tail_ratio = ac.tail_area / ac.wing_area
    tail_moment = ac.tail_arm * ac.tail_area / (ac.wing_chord * ac.wing_area)
    cx_u = ac.cx_u + (ac.thrust_speed_exponent - 2.0) * ac.drag_coefficient  # C_xu + C_Tu
    cz_u = ac.cz_u - 2.0 * ac.lift_coefficient  # C_zu + 2 C_z0: trim lift's dynamic pressure
    a = np.array([
        [kx * cx_u * inv_u, kx * ac.cx_alpha, 0.0, -ac.gravity],  # Eq. 18, 22 (25)
        [kz * cz_u * inv_u, -kz * ac.drag_coefficient, 1.0 + kz * ac.cz_q * qc, 0.0],  # Eq. 19, 23 (26)
        [km * ac.cm_u * inv_u, km * ac.cm_alpha, km * ac.cm_q * qc, 0.0],  # Eq. 20, 24 (27)
        [0.0, 0.0, 1.0, 0.0],  # Eq. 21 (28)
    ])
    b = np.array([
        [0.0, 0.0, 0.0],
        [kz * ac.cz_delta_e, -kz, -kz * tail_ratio],  # C_z = -[C_Lw + (St/S) C_Lt] + C_zde de
        [km * ac.cm_delta_e, 0.0, -km * tail_moment],  # C_m = -(lt St/(c S)) C_Lt + C_mde de
        [0.0, 0.0, 0.0],
    ])
    inputs = ["elevator", "CL_w", "CL_t"]
    if gust:  # aerodynamic angle alpha + alpha_g_w in the alpha terms of Eq. 22-24 (25-27)
        b = np.hstack([b, a[:, 1:2]])
        inputs.append("alpha_g_w")
    if alpha_dot:
        cz_ad, cm_ad = alpha_dot_derivatives(ac)
        e = np.eye(4)  # E x' = A x + B u: alpha' on the right of Eq. 19 and 20, moved left
        e[1, 1] = 1.0 - kz * cz_ad * qc
        e[2, 1] = -km * cm_ad * qc
        a, b = np.linalg.solve(e, a), np.linalg.solve(e, b)
    c, d = _acceleration_outputs(a, b, ac)
    return control.ss(a, b, c, d, states=list(RIGID_BODY_STATES),
                      inputs=inputs,
                      outputs=list(RIGID_BODY_STATES) + list(ACCELERATIONS),
                      name="rigid_body")


def alpha_dot_derivatives(aircraft):
    """``C_z_alphadot``, ``C_m_alphadot`` of the downwash lag, per ``alpha' c/(2U)``.

    The downwash at the tail lags the wing's angle of attack by the time
    the flow takes from wing to tail, ``tau = l_t/U``: ``eps(t) = (d eps/d
    alpha) alpha(t - tau) ~ (d eps/d alpha)(alpha - tau alpha')``. The tail
    then sees ``(d eps/d alpha) tau alpha'`` more angle of attack, whose lift
    ``(S_t/S) a_t (d eps/d alpha) (l_t/U) alpha'`` (on the wing area) and
    moment ``-(l_t/c)`` times it give, with ``V_H = l_t S_t/(c S)`` and the
    tail efficiency 1 of Eq. 23-24 (Nelson 1998, Ch. 3; Etkin & Reid 1996,
    Ch. 5; per ``alpha' c/(2U)``, hence the factor 2):

    .. math::
       C_{z\\dot\\alpha} = -C_{L\\dot\\alpha}
         = -2 V_H a_t \\frac{d\\varepsilon}{d\\alpha}, \\qquad
       C_{m\\dot\\alpha} = -2 V_H a_t \\frac{l_t}{c}\\frac{d\\varepsilon}{d\\alpha}.

    Parameters
    ----------
    aircraft : Aircraft
        Its ``tail_arm``, ``tail_area``, ``wing_area``, ``wing_chord``,
        ``tail_lift_slope`` (``a_t``) and ``downwash_gradient``.

    Returns
    -------
    (float, float)
        ``(C_z_alphadot, C_m_alphadot)``, nondimensional (per ``alpha'
        c/(2U)``, ``alpha'`` in rad/s).
    """
    _check_aircraft(aircraft)
    volume = aircraft.tail_arm * aircraft.tail_area / (aircraft.wing_chord * aircraft.wing_area)
    lift = 2.0 * volume * aircraft.tail_lift_slope * aircraft.downwash_gradient  # C_L_alphadot
    return -lift, -lift * aircraft.tail_arm / aircraft.wing_chord


def _acceleration_outputs(a, b, ac):
    """Output rows: the states, then ``a_x``, ``a_z`` [m/s^2] and ``n_z`` [g].

    Specific forces at the cg (what an accelerometer there measures, gravity
    excluded), stability axes. From Eq. 18, ``u' = -g theta + (rho U^2 S /
    2m) C_x``, so ``a_x = (rho U^2 S / 2m) C_x = u' + g theta``; from Eq. 19,
    ``alpha' = q + (rho U S / 2m) C_z``, so ``a_z = (rho U^2 S / 2m) C_z =
    U (alpha' - q)`` (positive down); ``n_z = -a_z / g`` (positive up).
    """
    n_in = b.shape[1]
    c = np.vstack([np.eye(4), a[0] + ac.gravity * np.eye(4)[3],  # a_x = u' + g theta
                   ac.airspeed * (a[1] - np.eye(4)[2])])  # a_z = U (alpha' - q)
    d = np.vstack([np.zeros((4, n_in)), b[0], ac.airspeed * b[1]])
    c = np.vstack([c, -c[5] / ac.gravity])  # n_z = -a_z / g
    d = np.vstack([d, -d[5] / ac.gravity])
    return c, d


def longitudinal_model(aircraft, aerodynamics="unsteady", *, unsteady_wing=None,
                       unsteady_tail=None, unsteady_downwash=None, downwash_pole=None,
                       fits=None, name=None, outputs=None, gust=False, **fit_options):
    """Longitudinal ``control.StateSpace`` of `aircraft`, in seconds.

    Parameters
    ----------
    aircraft : Aircraft
    aerodynamics : {"unsteady", "quasisteady", "quasisteady_alpha_dot"}
        The paper's unsteady equations (Eq. 25-28 with lag states), their
        quasi-steady twin (every indicial function at its final value), or
        that plus the downwash lag's alpha-dot terms (module docstring).
    unsteady_wing, unsteady_tail, unsteady_downwash : bool, optional
        Switch each unsteady element (wing lift Eq. 12, tail lift Eq. 14,
        downwash Eq. 13/16) on or off (off: its final value). Default on
        for ``"unsteady"``; they do not apply to ``"quasisteady"`` (given
        there, a TypeError).
    downwash_pole : bool, optional
        Keep the Ei term (the pole of Eq. 16) in the unsteady downwash
        (default on; unsteady model only).
        Without it the remaining lag ``1 - g e^{-h s}`` was fitted with the
        pole present, so the early downwash is not a consistent model: use
        it to see the pole's share, not as a model of its own.
    fits : AerodynamicFits, optional
        Reuse fits from :func:`fit_aerodynamics` (else made here, with
        `fit_options`).
    name : str, optional
        System name, no ``.`` (default ``"<aircraft> <aerodynamics>"``, the
        aircraft's name with ``. [ ] :`` and control characters as ``_``).
    outputs : list of str, optional
        Outputs to keep, in order (default all; see Returns).
    gust : bool, optional
        Add the input ``w_gust`` [m/s, positive up] after ``elevator``
        (default False); see :func:`unsteady_ss.aircraft._gust_model.add_gust`.
        The gust raises the aerodynamic angle in every alpha term (lift, and
        ``C_x_alpha``, ``-C_D0 alpha``, wing-body ``C_m_alpha`` by ``alpha_g_w``).
        The paper's ``"quasisteady"`` gust downwash ``(d eps/d alpha) w/U``
        acts at once; the alpha-dot model lags it by ``tau = l_t/U`` like its
        alpha downwash: the tail sees ``(1 - d eps/d alpha) w(t - tau)/U``.
    **fit_options
        Passed to :func:`fit_aerodynamics` (only when it is called: some
        element unsteady and no `fits`; otherwise a TypeError).

    Returns
    -------
    control.StateSpace
        States ``u, alpha, q, theta`` then the lag states (``CL_w_lag*``,
        ``ei_*``, ``eps_lag1``, ``CL_t_lag1``); input ``elevator`` [rad];
        outputs ``u`` [m/s], ``alpha``, ``q`` [rad/s], ``theta`` [rad], the
        accelerometer outputs ``a_x``, ``a_z`` [m/s^2] (specific force at the
        cg, positive forward / down: ``a_x = u' + g theta`` from Eq. 18,
        ``a_z = U (alpha' - q)`` from Eq. 19) and ``n_z = -a_z / g`` [g], and
        ``CL_w``, ``CL_t`` (tail lift on the tail area), ``eps`` [rad].
        Attributes ``time_base`` (``TimeBase.seconds(airspeed, wing_chord)``)
        and ``airspeed`` (the
        aircraft's true airspeed [m/s], which the gust analyses check),
        kept by ``pickle``.

    Warns
    -----
    CompressibilityWarning
        Once per call if the aircraft's Mach number (known when its
        ``altitude`` is) exceeds 0.3 (:data:`INCOMPRESSIBLE_MACH_LIMIT`):
        the theory (Wagner, Jones, Eq. 12-16) is incompressible, so the
        model is built but its aerodynamics are doubtful there.
    """
    _check_aircraft(aircraft)
    as_choice(aerodynamics, "aerodynamics", AERODYNAMICS)
    quasi = aerodynamics != "unsteady"
    switches = _unsteady_switches(quasi, {"unsteady_wing": unsteady_wing,
                                          "unsteady_tail": unsteady_tail,
                                          "unsteady_downwash": unsteady_downwash,
                                          "downwash_pole": downwash_pole})
    unsteady_wing, unsteady_tail, unsteady_downwash, downwash_pole = switches
    name = _model_name(aircraft, aerodynamics, name)
    outputs = _selected_outputs(outputs)
    if aircraft.mach is not None and aircraft.mach > INCOMPRESSIBLE_MACH_LIMIT:
        warnings.warn(f"{aircraft.name} flies at Mach {aircraft.mach:.3g} > "
                      f"{INCOMPRESSIBLE_MACH_LIMIT}: the unsteady aerodynamics of this model "
                      "are incompressible theory", CompressibilityWarning, stacklevel=2)
    time_base = TimeBase.seconds(aircraft.airspeed, aircraft.wing_chord)
    need_fits = not quasi and (unsteady_wing or unsteady_tail or unsteady_downwash)
    fits = _resolved_fits(aircraft, fits, need_fits, fit_options)
    gust = as_flag(gust, "gust")
    blocks = [_rigid_body(aircraft, alpha_dot=aerodynamics == "quasisteady_alpha_dot",
                          gust=gust)]
    blocks.append(_wing_block(aircraft, fits, not quasi and unsteady_wing, time_base))
    # Downwash at the tail (Eq. 9 / 13 / 16) and tail lift (Eq. 10 / 14 / 15)
    blocks += downwash_tail_blocks(
        None if fits is None else fits.constants, None if fits is None else fits.ei.model,
        aircraft.tail_lift_slope, aircraft.downwash_gradient,
        unsteady_downwash=not quasi and unsteady_downwash, downwash_pole=downwash_pole,
        unsteady_tail=not quasi and unsteady_tail, time_base=time_base)
    blocks, inputs = gust_inputs(blocks, aircraft, gust, quasi=quasi, switches=switches,
                                 delayed_downwash=aerodynamics == "quasisteady_alpha_dot")
    return _finish(connect_blocks(blocks, inputs, _OUTPUTS, name), aircraft, aerodynamics,
                   outputs, time_base)


#: Characters of python-control's signal syntax (``sys.signal``, ``y[0:2]``)
#: that a system name must not carry; python-control 0.10 refuses ``.``.
_NAME_RESERVED = ".[]:"


def _model_name(aircraft, aerodynamics, name):
    """The given system name (checked), or one made from the aircraft's name."""
    if name is not None:
        name = signal_name(name, "name")
        if "." in name:
            raise ValueError(f"name must not contain '.' (python-control's signal "
                             f"separator); got {name!r}")
        return name
    clean = "".join("_" if ch in _NAME_RESERVED or not (ch.isprintable() or ch == " ")
                    or (ch.isspace() and ch != " ") else ch for ch in aircraft.name)
    return f"{clean.strip() or '_'} {aerodynamics}"


def _selected_outputs(outputs):
    """`outputs` as a list of known output names (default all)."""
    if outputs is None:
        return list(_OUTPUTS)
    if isinstance(outputs, str) or not isinstance(outputs, (list, tuple)):
        raise TypeError(f"outputs must be a list of output names; got {outputs!r}")
    unknown = [o for o in outputs if not isinstance(o, str) or o not in _OUTPUTS]
    if unknown or not outputs or len(set(outputs)) != len(outputs):
        raise ValueError(f"outputs must be distinct names among {_OUTPUTS}; got {list(outputs)!r}")
    return list(outputs)


def _wing_block(aircraft, fits, unsteady, time_base):
    """Wing lift ``alpha -> CL_w``: Eq. 12's lag states, or its final value (Eq. 8)."""
    if not unsteady:
        return gain_block(aircraft.wing_lift_slope, "alpha", "CL_w", "wing")
    return fits.wing.scaled(aircraft.wing_lift_slope).to_statespace(
        input_name="alpha", output_name="CL_w", name="wing", time_base=time_base)


def check_fits(aircraft, fits):
    """Refuse `fits` that are not :class:`AerodynamicFits` of `aircraft`'s wing-tail geometry.

    Parameters
    ----------
    aircraft : Aircraft
    fits : AerodynamicFits or None
        None passes (nothing to check).

    Returns
    -------
    AerodynamicFits or None
        `fits`.

    Raises
    ------
    TypeError
        If `fits` is not AerodynamicFits.
    ValueError
        If they were made for another wing-tail geometry.
    """
    if fits is None:
        return None
    if not isinstance(fits, AerodynamicFits):
        raise TypeError(f"fits must be AerodynamicFits; got {type(fits).__name__}")
    if fits.geometry is not None and fits.geometry != aircraft.wing_tail_geometry():
        raise ValueError(
            "fits were made for another wing-tail geometry "
            f"({fits.geometry}); this aircraft has {aircraft.wing_tail_geometry()}: "
            "refit with fit_aerodynamics(aircraft)")
    return fits


def _resolved_fits(aircraft, fits, need_fits, fit_options):
    """The fits the model uses: `fits` checked against the geometry, or made here."""
    if fit_options and (fits is not None or not need_fits):
        raise TypeError(f"options {sorted(fit_options)} are options of fit_aerodynamics: they "
                        "apply only when the model fits its own aerodynamics (unsteady "
                        "elements and fits=None)")
    check_fits(aircraft, fits)
    if need_fits and fits is None:
        fits = fit_aerodynamics(aircraft, **fit_options)
    return fits


def _finish(sys, aircraft, aerodynamics, outputs, time_base):
    """`sys` with the alpha-dot model's lagged downwash outputs and only `outputs`."""
    if aerodynamics == "quasisteady_alpha_dot":
        sys = _lagged_downwash_outputs(sys, aircraft)
    rows = [list(sys.output_labels).index(o) for o in outputs]
    sys = control.ss(sys.A, sys.B, np.asarray(sys.C)[rows], np.asarray(sys.D)[rows],
                     states=list(sys.state_labels), inputs=list(sys.input_labels),
                     outputs=outputs, name=sys.name, dt=0)
    return mark_airspeed(mark_time_base(sys, time_base), aircraft.airspeed)


def _lagged_downwash_outputs(sys, aircraft):
    """The ``eps`` and ``CL_t`` outputs of the alpha-dot model with the lag.

    The alpha-dot derivatives are in the rigid body; the outputs of the
    quasi-steady blocks lack the lagged downwash ``-(d eps/d alpha) tau
    alpha'`` (``tau = l_t/U``), added here with ``alpha' = A[1] x + B[1] u``.
    """
    labels = list(sys.output_labels)
    a, b = np.asarray(sys.A), np.asarray(sys.B)
    c, d = np.array(sys.C), np.array(sys.D)
    lag = aircraft.downwash_gradient * aircraft.tail_arm / aircraft.airspeed  # (d eps/d a) tau
    for output, gain in (("eps", -lag), ("CL_t", aircraft.tail_lift_slope * lag)):
        k = labels.index(output)
        c[k] += gain * a[1]
        d[k] += gain * b[1]
    return control.ss(a, b, c, d, states=list(sys.state_labels), inputs=list(sys.input_labels),
                      outputs=labels, name=sys.name, dt=0)


@dataclass(frozen=True)
class Mode:
    """One mode of a linear model.

    Attributes
    ----------
    name : str
        ``"short period"``, ``"phugoid"``, ``"integrator (u)"``,
        ``"integrator (theta)"``, ``"aerodynamic lag"`` or ``"rigid-body"``.
    eigenvalue : complex
        Upper-half-plane member for a pair [1/s].
    natural_frequency : float
        ``|lambda|`` [rad/s].
    damping_ratio : float
        ``-Re(lambda)/|lambda|`` (1 for a real stable pole, nan at 0).
    time_constant : float
        ``-1/Re(lambda)`` [s] (inf at 0).
    rigid_body_share : float
        Fraction of the eigenvector (2-norm) in ``u/U, alpha, q c/(2U), theta``.
    """

    name: str
    eigenvalue: complex
    natural_frequency: float
    damping_ratio: float
    time_constant: float
    rigid_body_share: float


def modes_table(sys, *, airspeed, chord, reference=None):
    """Classify the eigenvalues of a longitudinal model into modes.

    Eigenvectors are scaled so that states are comparable (``u/U``,
    ``q c/(2U)``, angles and lag states in radians); a mode is "rigid-body"
    when most of its eigenvector lies in ``u, alpha, q, theta``. Of the
    oscillatory rigid-body modes the one with the largest ``alpha``-``q``
    share is the short period, the other the phugoid.

    In an unsteady model the lag states follow alpha, so the short period's
    eigenvector also lies largely in them; give the quasi-steady twin as
    `reference` and each of its named modes is matched to the nearest
    eigenvalue of `sys` instead.

    Parameters
    ----------
    sys : control.StateSpace
        From :func:`longitudinal_model` (states ``u, alpha, q, theta`` first).
    airspeed, chord : float
        For the scaling [m/s], [m]; `airspeed` must be the one `sys` (and
        `reference`) record, if they record one.
    reference : control.StateSpace, optional
        The quasi-steady model of the same aircraft.

    Returns
    -------
    list of Mode
        One per real eigenvalue and per complex pair, sorted by frequency.

    Raises
    ------
    ValueError
        For a discrete-time or half-chord-time model, an `airspeed` other
        than the recorded one, or states other than ``u, alpha, q, theta``
        first.
    """
    for name, model in (("sys", sys), ("reference", reference)):
        if (model is not None or name == "sys") and not isinstance(model, control.StateSpace):
            raise TypeError(f"{name} must be a control.StateSpace; got {type(model).__name__}")
    for name, model in (("sys", sys), ("reference", reference)):
        if model is not None:
            if not model.isctime(strict=True):  # eigenvalues of e^{A T} are no rates
                raise ValueError(f"{name} must be a continuous-time model; got dt = "
                                 f"{model.dt!r}")
            require_seconds(model, name)
            model_airspeed(model, airspeed, "airspeed")  # the one it was built at, if recorded
    if reference is not None and list(reference.state_labels) != list(RIGID_BODY_STATES):
        raise ValueError(f"reference must be the quasi-steady model (states "
                         f"{list(RIGID_BODY_STATES)}); got the states {reference.state_labels}")
    if list(sys.state_labels[:4]) != list(RIGID_BODY_STATES):
        raise ValueError("sys must have the states u, alpha, q, theta first")
    if sys.nstates > 4 and reference is None:
        raise ValueError(
            "sys has lag states: give reference= (its quasi-steady twin) so that the short "
            "period and phugoid can be named; lag states carry most of their eigenvectors")
    airspeed = plausible(airspeed, "airspeed")
    chord = plausible(chord, "wing_chord", "chord")
    scale = np.ones(sys.nstates)
    scale[0] = 1.0 / airspeed
    scale[2] = chord / (2.0 * airspeed)
    modes = _eigen_modes(np.asarray(sys.A), scale)
    _name_oscillations(modes)
    _name_integrators(modes)
    if reference is not None:
        _name_by_reference(modes, modes_table(reference, airspeed=airspeed, chord=chord))
    modes.sort(key=lambda m: m[2])
    return [Mode(*m[:-1]) for m in modes]


def _eigen_modes(a, scale):
    """``[name, eigenvalue, |lambda|, damping, tau, share, alpha-q share]`` per mode.

    One row per real eigenvalue and per complex pair (its upper member);
    names are provisional: integrators, "rigid-body" or "aerodynamic lag".
    """
    values, vectors = np.linalg.eig(a)
    modes = []
    for lam, vec in zip(values, vectors.T, strict=True):
        if lam.imag < -EIGENVALUE_RTOL * max(1.0, abs(lam)):
            continue
        v = np.abs(vec * scale)
        v = v / np.linalg.norm(v)
        share = float(np.sum(v[:4] ** 2))
        mag = abs(lam)
        if mag < EIGENVALUE_RTOL:
            name = "integrator (u)" if v[0] >= v[3] else "integrator (theta)"
            damping, tau = float("nan"), float("inf")
        else:
            damping = float(-lam.real / mag)
            tau = float(-1.0 / lam.real) if lam.real != 0 else float("inf")
            name = "rigid-body" if share > 0.5 else "aerodynamic lag"
        modes.append([name, complex(lam) if abs(lam.imag) > EIGENVALUE_RTOL * max(1.0, mag)
                      else complex(lam.real), float(mag), damping, tau, share,
                      float(v[1] ** 2 + v[2] ** 2)])
    return modes


def _name_oscillations(modes):
    """The oscillatory rigid-body mode with most alpha-q share is the short period."""
    oscillatory = [m for m in modes if m[0] == "rigid-body"
                   and abs(m[1].imag) > EIGENVALUE_RTOL * max(1.0, m[2])]
    oscillatory.sort(key=lambda m: m[-1], reverse=True)
    for k, m in enumerate(oscillatory):
        m[0] = "short period" if k == 0 else "phugoid"


def _name_integrators(modes):
    """Two zero eigenvalues: one integrator of u, one of theta."""
    counts = {"integrator (u)": 0, "integrator (theta)": 0}
    for m in modes:
        if m[0] in counts:
            counts[m[0]] += 1
            if counts[m[0]] > 1:
                m[0] = "integrator (theta)" if m[0] == "integrator (u)" else "integrator (u)"


def _name_by_reference(modes, reference_modes):
    """Name each mode of the reference's by the nearest eigenvalue of the same kind."""
    for m in modes:
        if m[0] in ("rigid-body", "aerodynamic lag", "short period", "phugoid"):
            m[0] = "aerodynamic lag"
    for ref in reference_modes:
        if ref.name in ("short period", "phugoid", "rigid-body") and ref.natural_frequency > 0:
            candidates = [m for m in modes if m[0] == "aerodynamic lag"
                          and (abs(m[1].imag) > 0) == (abs(ref.eigenvalue.imag) > 0)]
            if candidates:
                best = min(candidates, key=lambda m: abs(m[1] - ref.eigenvalue))
                best[0] = ref.name
