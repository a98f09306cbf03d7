"""Rotary gusts: the rolling and yawing gust velocities p_g, r_g of MIL-F-8785C, spectra and filters.

A wing of span ``b`` in turbulence feels, besides the gust velocities at its
centre, their gradients across it: the vertical gust varying along the span
rolls it, the side gust varying along the fuselage yaws it. MIL-F-8785C
(1980, sec. 3.7.2, the turbulence angular rates) and MIL-HDBK-1797 (1997,
its table of the turbulence spectra) write them as gust *rates* ``p_g``,
``r_g`` [rad/s] whose one-sided spectra (in time, the convention of Eq. T1
of :mod:`unsteady_ss.aero._turbulence`; the handbook's spatial
``Phi(Omega) = U Phi(omega)``, ``Omega = omega / U``) are:

(R1) Rolling gust (one form for the Dryden and the von Kármán models:
     MIL-F-8785C prints the same expression in both, with the model's own
     scale length ``L_w``; MIL-HDBK-1797 writes it with its ``L_w`` = half
     this ``L_w`` and ``2 L_w`` in its place, the same function):

     .. math:: \\Phi_p(\\omega) = \\frac{\\sigma_w^2}{U L_w}\\,
               \\frac{0.8\\,(\\pi L_w / 4b)^{1/3}}{1 + (\\tau_p\\omega)^2},
               \\qquad \\tau_p = \\frac{4 b}{\\pi U};

     its variance is ``sigma_p^2 = Phi_p(0) pi / (2 tau_p)`` (the integral of
     a first-order spectrum), independent of ``U``. ``p_g`` is independent of
     ``v_g`` and ``w_g`` (its own white noise).

(R2) Yawing gust, a filtered rate of the side gust (fully correlated with it):

     .. math:: r_g(s) = G_r(s)\\,v_g(s), \\qquad
               G_r(s) = \\frac{s / U}{1 + \\tau_r s}, \\qquad
               \\tau_r = \\frac{3 b}{\\pi U},

     so that ``Phi_r(omega) = (omega/U)^2 / (1 + (tau_r omega)^2) Phi_v(omega)``
     and the cross-spectrum ``Phi_vr = E[V R^*] = conj(G_r(i omega))
     Phi_v(omega)`` (``Phi_rv`` its conjugate): an output ``y = H_v v_g +
     H_r r_g`` has ``Phi_y = |H_v + H_r G_r|^2 Phi_v``, cross terms included.

(R3) Signs (the standards print ``Phi_r`` with ``-+`` and ``Phi_q`` with
     ``+-``: the sign of a gust rate is a matter of its definition; this is
     the one followed here, after Etkin 1972, sec. 13.5). Body axes, ``x``
     forward, ``y`` toward the right wing, ``z`` down; ``v_g`` the air's
     velocity along ``y`` (as the package's ``v_gust``), ``w_g`` along
     ``z``. ``p_g = dw_g/dy`` and ``r_g = dv_g/dx``: the air turns like a
     body rolling at ``p_g`` and yawing at ``r_g``, so the airplane's
     aerodynamic rates are ``p - p_g`` and ``r - r_g`` (a gust rate acts
     like minus the airplane's rate on the aerodynamic forces). In the
     frozen field the point ``dx`` ahead of the centre meets now the air
     the centre meets ``dx / U`` later: ``dv_g/dx = (1/U) dv_g/dt``, the
     ``+ s/U`` of (R2). The fin a distance ``l`` behind agrees: it sees
     ``v_g(t - l/U)``, a sideslip ``beta - v_g/U + (l/U^2) dv_g/dt``, which a
     yaw rate gives as ``beta - r l/U`` with ``r = -(1/U) dv_g/dt = -r_g``.
     The sign of ``p_g`` never meets another component (it is independent
     of them); that of ``r_g`` matters through (R2).

(R4) Shaping filters, driven by the unit-intensity white noise of Eq. T4
     (one-sided PSD 1 per rad/s):
     ``H_p(s) = sqrt(Phi_p(0)) / (1 + tau_p s)`` (``|H_p|^2 = Phi_p``
     exactly), state ``x' = (n - x)/tau_p``, ``p_g = sqrt(Phi_p(0)) x``; and
     ``G_r`` as ``x' = (v_g - x)/tau_r``, ``r_g = (v_g - x)/(U tau_r)``.

(R5) The lateral turbulence filter: noises ``noise_v``, ``noise_p`` to
     ``v_gust`` (:func:`~unsteady_ss.dryden_filter`, Eq. T5, or a von
     Kármán approximation, Eq. T6, with ``sigma_v``, ``L_v``), ``p_gust``
     (R4 with ``sigma_w``, ``L_w``) and ``r_gust`` (``G_r`` of the
     ``v_gust`` filter's output). Isotropic turbulence (MIL-F-8785C above
     2000 ft) has ``sigma_v = sigma_w`` and ``L_v = L_w``, the defaults.

References
----------
.. [1] MIL-F-8785C, *Military Specification: Flying Qualities of Piloted
   Airplanes* (1980), sec. 3.7.2: the turbulence angular rates.
.. [2] MIL-HDBK-1797, *Flying Qualities of Piloted Aircraft* (1997), the
   table of the turbulence spectra (the same forms, its ``L_w`` halved).
.. [3] B. Etkin, *Dynamics of Atmospheric Flight*, Wiley (1972), sec. 13.5
   (gust gradients as equivalent rates, ``p_g = dw_g/dy``, ``r_g = dv_g/dx``).
"""

from __future__ import annotations

import control
import numpy as np

from .._timebase import AIRSPEED_RANGE, SECONDS, mark_time_base
from .._validation import as_choice, as_float_array, as_in_interval, as_positive_scalar
from ..lti import signal_name
from ._turbulence import (
    LENGTH_SCALE_RANGE,
    MAX_SIGMA,
    TURBULENCE_MODELS,
    checked_scalars,
    dryden_filter,
    psd_kernel,
    von_karman_filter,
)

__all__ = [
    "LATERAL_GUST_OUTPUTS",
    "ROLL_GUST_COEFFICIENT",
    "checked_roll_scales",
    "checked_span",
    "lateral_gust_filter",
    "roll_gust_filter",
    "roll_gust_kernel",
    "roll_gust_psd",
    "rotary_gust_lags",
    "yaw_gust_filter",
    "yaw_gust_psd",
]

#: The factor 0.8 of MIL-F-8785C's rolling-gust spectrum (Eq. R1).
ROLL_GUST_COEFFICIENT = 0.8
#: The outputs of :func:`lateral_gust_filter`, in order (Eq. R5).
LATERAL_GUST_OUTPUTS = ("v_gust", "p_gust", "r_gust")


def checked_span(span):
    """Return the wing span `span` [m] checked: a float in ``LENGTH_SCALE_RANGE``.

    Parameters
    ----------
    span : float
        Wing span ``b`` [m].

    Returns
    -------
    float

    See Also
    --------
    roll_gust_psd : a face that takes it.

    Examples
    --------
    >>> from unsteady_ss.aero import checked_span
    >>> checked_span(10.18)
    10.18
    """
    return as_in_interval(as_positive_scalar(span, "span"), "span", *LENGTH_SCALE_RANGE, "m")


def checked_roll_scales(sigma_w, length_scale_w, sigma, length_scale):
    """Return ``(sigma_w, L_w)`` checked by their names; None takes `sigma`, `length_scale`.

    Parameters
    ----------
    sigma_w, length_scale_w : float or None
        The rolling gust's ``sigma_w`` [m/s] and ``L_w`` [m] (Eq. R1).
    sigma, length_scale : float
        The side gust's (already checked): the isotropic defaults.

    Returns
    -------
    sigma_w, length_scale_w : float

    See Also
    --------
    lateral_gust_filter : a face that takes them.

    Examples
    --------
    >>> from unsteady_ss.aero import checked_roll_scales
    >>> checked_roll_scales(None, 300.0, 3.0, 533.0)
    (3.0, 300.0)
    """
    sigma_w = sigma if sigma_w is None else as_in_interval(sigma_w, "sigma_w", 0.0, MAX_SIGMA,
                                                           "m/s")
    length_scale_w = length_scale if length_scale_w is None else as_in_interval(
        as_positive_scalar(length_scale_w, "length_scale_w"), "length_scale_w",
        *LENGTH_SCALE_RANGE, "m")
    return float(sigma_w), float(length_scale_w)


def rotary_gust_lags(airspeed, span):
    """Return the rotary gusts' time constants ``(tau_p, tau_r)`` [s] (Eqs. R1, R2).

    ``tau_p = 4 b / (pi U)`` of the rolling gust's spectrum, ``tau_r = 3 b /
    (pi U)`` of the yawing gust's filter ``G_r``.

    Parameters
    ----------
    airspeed, span : float
        ``U`` [m/s] and ``b`` [m], checked (not checked again).

    Returns
    -------
    tau_p, tau_r : float

    See Also
    --------
    roll_gust_kernel, yaw_gust_filter : the spectrum and the filter they shape.

    Examples
    --------
    >>> from unsteady_ss.aero import rotary_gust_lags
    >>> [round(tau, 4) for tau in rotary_gust_lags(53.6, 10.18)]  # the Navion: 4 b, 3 b / (pi U)
    [0.2418, 0.1814]
    """
    return 4.0 * span / (np.pi * airspeed), 3.0 * span / (np.pi * airspeed)  # (R1), (R2)

def roll_gust_kernel(omega, sigma, length_scale, airspeed, span):
    """Return Eq. R1 of checked arguments, ``Phi_p(omega)`` [(rad/s)^2 per rad/s]: the kernel.

    Parameters
    ----------
    omega : float or ndarray
        Frequencies [rad/s], >= 0 (not checked).
    sigma, length_scale, airspeed, span : float
        ``sigma_w`` [m/s], ``L_w`` [m], ``U`` [m/s], ``b`` [m] (not checked).

    Returns
    -------
    float or ndarray

    See Also
    --------
    roll_gust_psd : the checked face.

    Examples
    --------
    >>> from unsteady_ss.aero import roll_gust_kernel
    >>> round(float(roll_gust_kernel(0.0, 1.0, 4.0 / np.pi, 1.0, 1.0)), 6)  # 0.8 pi / 4
    0.628319
    """
    tau_p = rotary_gust_lags(airspeed, span)[0]  # (R1)
    level = sigma**2 / (airspeed * length_scale) * ROLL_GUST_COEFFICIENT * (
        np.pi * length_scale / (4.0 * span)) ** (1.0 / 3.0)  # (R1): Phi_p(0)
    with np.errstate(over="ignore"):
        return level / (1.0 + (tau_p * omega) ** 2)  # (R1)


def roll_gust_psd(omega, sigma, length_scale, airspeed, span):
    """Return the one-sided PSD of the rolling gust ``p_g`` of MIL-F-8785C (Eq. R1).

    Parameters
    ----------
    omega : array_like
        Temporal frequencies [rad/s], >= 0.
    sigma : float
        RMS vertical gust velocity ``sigma_w`` [m/s], >= 0 (0: still air).
    length_scale : float
        The vertical gust's scale length ``L_w`` [m] (MIL-F-8785C's, as for
        :func:`~unsteady_ss.turbulence_psd`; the same form for Dryden and von
        Kármán, each with its own ``L_w``).
    airspeed : float
        True airspeed ``U`` [m/s].
    span : float
        Wing span ``b`` [m].

    Returns
    -------
    ndarray
        ``Phi_p(omega)`` [(rad/s)^2 per rad/s], the shape of `omega`; its
        integral over ``omega >= 0`` is ``Phi_p(0) pi / (2 tau_p)``,
        ``tau_p = 4 b / (pi U)``.

    Raises
    ------
    TypeError, ValueError
        As for :func:`~unsteady_ss.turbulence_psd`, and for a `span` out of
        ``LENGTH_SCALE_RANGE``.

    See Also
    --------
    roll_gust_filter : its shaping filter.
    yaw_gust_psd : the yawing gust.
    unsteady_ss.lateral_turbulence_rms : a lateral model's RMS response to both.

    Examples
    --------
    The Navion (span 10.18 m, 53.6 m/s) in moderate turbulence above 2000 ft:

    >>> import unsteady_ss as us
    >>> (us.roll_gust_psd([0.0, 1.0, 10.0], 3.18, 533.4, 53.6, 10.18) * 1e4).round(3)
    array([9.769, 9.229, 1.427])
    """
    omega = as_float_array(omega, "omega", allow_empty=True, nonnegative=True)
    sigma, tau = checked_scalars(sigma, length_scale, airspeed)
    span = checked_span(span)
    return roll_gust_kernel(omega, sigma, length_scale, length_scale / tau, span)


def yaw_gust_psd(omega, sigma, length_scale, airspeed, span, model="dryden"):
    """Return the one-sided PSD of the yawing gust ``r_g`` of MIL-F-8785C (Eq. R2).

    Parameters
    ----------
    omega : array_like
        Temporal frequencies [rad/s], >= 0.
    sigma, length_scale : float
        RMS side gust velocity ``sigma_v`` [m/s] and its scale length ``L_v``
        [m] (as for :func:`~unsteady_ss.turbulence_psd`).
    airspeed : float
        True airspeed ``U`` [m/s].
    span : float
        Wing span ``b`` [m].
    model : {"dryden", "von_karman"}
        The side gust's spectrum (Eq. T2 or T3).

    Returns
    -------
    ndarray
        ``Phi_r(omega) = (omega/U)^2 / (1 + (3 b omega / (pi U))^2)
        Phi_v(omega)`` [(rad/s)^2 per rad/s].

    Raises
    ------
    TypeError, ValueError
        As for :func:`roll_gust_psd`, or an unknown `model`.

    See Also
    --------
    yaw_gust_filter : the filter from ``v_gust`` to ``r_gust`` (Eq. R2).
    roll_gust_psd : the rolling gust.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> (us.yaw_gust_psd([0.0, 1.0, 10.0], 3.18, 533.4, 53.6, 10.18) * 1e4).round(3)
    array([0.   , 3.216, 0.787])
    """
    omega = as_float_array(omega, "omega", allow_empty=True, nonnegative=True)
    sigma, tau = checked_scalars(sigma, length_scale, airspeed)
    span = checked_span(span)
    as_choice(model, "model", TURBULENCE_MODELS)
    airspeed = length_scale / tau
    tau_r = rotary_gust_lags(airspeed, span)[1]  # (R2)
    with np.errstate(over="ignore", invalid="ignore"):
        ratio = (omega / airspeed) ** 2 / (1.0 + (tau_r * omega) ** 2)  # (R2): |G_r|^2
    ratio = np.where(np.isfinite(ratio), ratio, 1.0 / (airspeed * tau_r) ** 2)  # omega -> inf
    return ratio * psd_kernel(omega, sigma, tau, model)  # (R2)


def roll_gust_filter(sigma, length_scale, airspeed, span, *, name="roll_gust"):
    """Build the shaping filter of the rolling gust: unit-intensity white noise to ``p_gust``.

    Parameters
    ----------
    sigma, length_scale, airspeed, span : float
        As for :func:`roll_gust_psd`.
    name : str
        System name (nonempty).

    Returns
    -------
    control.StateSpace
        Input ``noise`` (one-sided PSD 1, autocorrelation ``pi delta``: Eq.
        T4), output ``p_gust`` [rad/s], state ``p_gust_lag``; ``|H(i
        omega)|^2`` equals :func:`roll_gust_psd` exactly (Eq. R4). In seconds.

    Raises
    ------
    TypeError, ValueError
        As for :func:`roll_gust_psd`, or a `name` that is not a nonempty string.

    See Also
    --------
    roll_gust_psd : the spectrum it realises.
    lateral_gust_filter : with the side gust and the yawing gust.

    Examples
    --------
    Its variance (Lyapunov, noise intensity ``pi``) is ``Phi_p(0) pi / (2 tau_p)``:

    >>> import control, unsteady_ss as us
    >>> f = us.roll_gust_filter(3.18, 533.4, 53.6, 10.18)
    >>> x = control.lyap(f.A, np.pi * f.B @ f.B.T)
    >>> tau_p = 4 * 10.18 / (np.pi * 53.6)
    >>> phi0 = us.roll_gust_psd(0.0, 3.18, 533.4, 53.6, 10.18)
    >>> bool(np.isclose((f.C @ x @ f.C.T)[0, 0], phi0 * np.pi / (2 * tau_p), rtol=1e-12))
    True
    """
    sigma, tau = checked_scalars(sigma, length_scale, airspeed)
    span, name = checked_span(span), signal_name(name, "name")
    airspeed = length_scale / tau
    gain = np.sqrt(roll_gust_kernel(0.0, sigma, length_scale, airspeed, span))  # (R4)
    tau_p = rotary_gust_lags(airspeed, span)[0]  # (R1)
    return mark_time_base(control.ss([[-1.0 / tau_p]], [[1.0 / tau_p]], [[gain]], [[0.0]],
                                     inputs=["noise"], outputs=["p_gust"], states=["p_gust_lag"],
                                     name=name), SECONDS)  # (R4)


def yaw_gust_filter(airspeed, span, *, name="yaw_gust"):
    """Build the filter ``G_r`` from the side gust ``v_gust`` to the yawing gust ``r_gust``.

    Parameters
    ----------
    airspeed : float
        True airspeed ``U`` [m/s], in ``AIRSPEED_RANGE``.
    span : float
        Wing span ``b`` [m].
    name : str
        System name (nonempty).

    Returns
    -------
    control.StateSpace
        Input ``v_gust`` [m/s], output ``r_gust`` [rad/s], state
        ``r_gust_lag``: ``G_r(s) = (s/U) / (1 + 3 b s / (pi U))`` (Eq. R2,
        R4), with its sign of Eq. R3 (``r_g = dv_g/dx``). In seconds.

    Raises
    ------
    TypeError, ValueError
        For a scalar out of its range, or a `name` that is not a nonempty string.

    See Also
    --------
    yaw_gust_psd : the spectrum of its output.
    lateral_gust_filter : the side gust and both gust rates from white noise.

    Examples
    --------
    At low frequency ``r_g`` is ``+(1/U) dv_g/dt`` (Eq. R3):

    >>> import unsteady_ss as us
    >>> g = us.yaw_gust_filter(53.6, 10.18)
    >>> round(complex(g(1e-4j) / (1e-4j / 53.6)).real, 6)
    1.0
    """
    airspeed = as_in_interval(as_positive_scalar(airspeed, "airspeed"), "airspeed", *AIRSPEED_RANGE,
                              "m/s")
    span, name = checked_span(span), signal_name(name, "name")
    tau_r = rotary_gust_lags(airspeed, span)[1]  # (R2)
    gain = 1.0 / (airspeed * tau_r)
    return mark_time_base(control.ss([[-1.0 / tau_r]], [[1.0 / tau_r]], [[-gain]], [[gain]],
                                     inputs=["v_gust"], outputs=["r_gust"],
                                     states=["r_gust_lag"], name=name), SECONDS)  # (R4)


def lateral_gust_filter(sigma, length_scale, airspeed, span, *, sigma_w=None,
                        length_scale_w=None, model="dryden", approximation="handbook", order=3,
                        name="lateral_gust"):
    """Build the lateral turbulence filter: two white noises to ``v_gust``, ``p_gust``, ``r_gust``.

    Parameters
    ----------
    sigma, length_scale : float
        ``sigma_v`` [m/s] and ``L_v`` [m] of the side gust.
    airspeed : float
        True airspeed [m/s].
    span : float
        Wing span ``b`` [m].
    sigma_w, length_scale_w : float, optional
        ``sigma_w`` [m/s] and ``L_w`` [m] of the rolling gust (Eq. R1); default
        `sigma` and `length_scale` (isotropic turbulence, MIL-F-8785C above
        2000 ft).
    model : {"dryden", "von_karman"}
        The side gust's filter: :func:`~unsteady_ss.dryden_filter` (exact) or
        :func:`~unsteady_ss.von_karman_filter` (an approximation).
    approximation : {"handbook", "fit"}
        The von Kármán filter's ``method``.
    order : int
        Its states (3 for ``"handbook"``).
    name : str
        System name (nonempty).

    Returns
    -------
    control.StateSpace
        Inputs ``noise_v``, ``noise_p`` (independent, each of unit intensity,
        Eq. T4); outputs :data:`LATERAL_GUST_OUTPUTS` (``v_gust`` [m/s],
        ``p_gust``, ``r_gust`` [rad/s]; Eq. R5, signs Eq. R3); states
        ``v_gust_lag1 ...``, ``p_gust_lag``, ``r_gust_lag``; no feedthrough.
        In seconds.

    Raises
    ------
    TypeError, ValueError
        As for the filters it is made of.

    See Also
    --------
    roll_gust_filter, yaw_gust_filter : its parts.
    unsteady_ss.lateral_turbulence_rms : a lateral model driven by it.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> f = us.lateral_gust_filter(3.18, 533.4, 53.6, 10.18)
    >>> f.input_labels, f.output_labels
    (['noise_v', 'noise_p'], ['v_gust', 'p_gust', 'r_gust'])
    >>> f.state_labels
    ['v_gust_lag1', 'v_gust_lag2', 'p_gust_lag', 'r_gust_lag']
    """
    as_choice(model, "model", TURBULENCE_MODELS)
    if model == "dryden":
        side = dryden_filter(sigma, length_scale, airspeed)
    else:
        side = von_karman_filter(sigma, length_scale, airspeed, order=order, method=approximation)
    roll = roll_gust_filter(*checked_roll_scales(sigma_w, length_scale_w, sigma, length_scale),
                            airspeed, span)
    yaw = yaw_gust_filter(airspeed, span)
    name = signal_name(name, "name")
    av, bv, cv = (np.asarray(m) for m in (side.A, side.B, side.C))
    n = av.shape[0]
    a = np.zeros((n + 2, n + 2))
    a[:n, :n], a[n, n] = av, roll.A[0, 0]
    a[n + 1, :n], a[n + 1, n + 1] = yaw.B[0, 0] * cv[0], yaw.A[0, 0]  # (R4): x' = (v_g - x)/tau_r
    b = np.zeros((n + 2, 2))
    b[:n, 0], b[n, 1] = bv[:, 0], roll.B[0, 0]
    c = np.zeros((3, n + 2))
    c[0, :n], c[1, n] = cv[0], roll.C[0, 0]
    c[2, :n], c[2, n + 1] = yaw.D[0, 0] * cv[0], yaw.C[0, 0]  # (R4): r_g = (v_g - x)/(U tau_r)
    states = [f"v_gust_lag{i + 1}" for i in range(n)] + ["p_gust_lag", "r_gust_lag"]
    return mark_time_base(control.ss(a, b, c, np.zeros((3, 2)), inputs=["noise_v", "noise_p"],
                                     outputs=list(LATERAL_GUST_OUTPUTS), states=states,
                                     name=name), SECONDS)  # (R5)
