"""Continuous turbulence: the Dryden and von Kármán vertical-gust spectra and filters.

A frozen turbulence field ``w_g(x)`` (vertical gust velocity, positive up)
is flown through at the airspeed ``U``: the time signal ``w_g(U t)`` has the
temporal frequency ``omega = U Omega`` for the spatial frequency ``Omega``
[rad/m]. The spectra are the vertical-gust forms of MIL-F-8785C (1980),
sec. 3.7 (the same spectra as MIL-HDBK-1797, whose ``L_w`` is
half the ``L`` used here: its forms carry ``2 L_w``).

Equations used below (numbered for the comments on the implementing lines):

(T1) One-sided PSD convention. ``Phi(omega)`` [(m/s)^2 per rad/s] is
     defined for ``omega >= 0`` and normalised so that

     .. math:: \\int_0^\\infty \\Phi(\\omega)\\,d\\omega = \\sigma^2,

     the variance of ``w_g``. (The spatial spectrum of the handbook is
     ``Phi(Omega) = U Phi(omega)``, with the same integral over
     ``Omega >= 0``.) With ``tau = L / U``:

(T2) Dryden (MIL-F-8785C, sec. 3.7):

     .. math:: \\Phi_D(\\omega) = \\frac{\\sigma^2 \\tau}{\\pi}
               \\frac{1 + 3 (\\tau\\omega)^2}{[1 + (\\tau\\omega)^2]^2};

     ``int_0^inf (1 + 3x^2)/(1 + x^2)^2 dx = pi/4 + 3 pi/4 = pi``, so (T1)
     holds exactly.

(T3) von Kármán (MIL-F-8785C, sec. 3.7):

     .. math:: \\Phi_K(\\omega) = \\frac{\\sigma^2 \\tau}{\\pi}
               \\frac{1 + \\frac83 (a\\tau\\omega)^2}{[1 + (a\\tau\\omega)^2]^{11/6}},
               \\qquad a = \\frac{\\Gamma(1/3)}{\\sqrt\\pi\\,\\Gamma(5/6)}
               = 1.338982...,

     the value of ``a`` that makes (T1) exact (with Beta integrals the
     integral of (T3) is ``sigma^2 Gamma(1/3) / (a sqrt(pi) Gamma(5/6))``);
     the handbook prints it rounded, 1.339.

(T4) Unit-intensity white noise. The filters are driven by a white noise
     ``n(t)`` whose one-sided PSD in the convention (T1) is 1 for every
     ``omega >= 0``: its autocorrelation is
     ``E[n(t) n(t + t')] = pi delta(t')`` (:data:`NOISE_INTENSITY`), so the
     output of a filter ``H`` has the one-sided PSD ``|H(i omega)|^2`` and,
     for a strictly proper stable ``H = C (sI - A)^-1 B``, the variance
     ``C P C^T`` with ``A P + P A^T + pi B B^T = 0``. (A sampled version
     with step ``dt`` has independent samples of variance ``pi / dt``.)

(T5) Dryden shaping filter (MIL-F-8785C, sec. 3.7; spectral factor of T2):

     .. math:: H_D(s) = \\sigma\\sqrt{\\frac{\\tau}{\\pi}}
               \\frac{1 + \\sqrt3\\,\\tau s}{(1 + \\tau s)^2}
               = \\sigma\\sqrt{\\frac{\\tau}{\\pi}}\\Big[
               \\frac{\\sqrt3}{1 + \\tau s} + \\frac{1 - \\sqrt3}{(1 + \\tau s)^2}\\Big],

     ``|H_D(i omega)|^2 = Phi_D(omega)`` exactly; realised as two cascaded
     first-order lags.

(T6) von Kármán: (T3) is irrational (it falls like ``omega^(-5/3)``) and has
     no finite-dimensional spectral factor. ``method="handbook"``: the
     third-order approximation of MIL-HDBK-1797 (as used by the MATLAB
     Aerospace Blockset's von Kármán block), in this module's ``tau``:

     .. math:: H_K(s) = \\sigma\\sqrt{\\frac{\\tau}{\\pi}}
               \\frac{1 + 2.7478\\,\\tau s + 0.3398\\,(\\tau s)^2}
               {1 + 2.9958\\,\\tau s + 1.9754\\,(\\tau s)^2 + 0.1539\\,(\\tau s)^3}.

     ``method="fit"``: ``n`` real poles and ``n - 1`` real zeros,
     ``|H|^2 = Phi_K(0) prod(1 + (x/z_i)^2) / prod(1 + (x/p_j)^2)``,
     ``x = tau omega``, fitted to ``ln |H|^2 - ln Phi_K`` at log-spaced
     ``x`` on :data:`VON_KARMAN_BAND` (least squares, then towards the
     smallest largest error; exact at ``omega = 0``); the stable
     minimum-phase factor is then taken. Largest errors on the band (dB):
     1.22, 0.82, 0.15, 0.027, 0.0037, 0.0005 for orders 1-6; the handbook
     filter: 0.48.
     Both roll off like ``omega^-2`` (Campbell 1986 on why an integer power
     is needed), so the relative error grows outside the band.

References
----------
.. [1] MIL-F-8785C, *Military Specification: Flying Qualities of Piloted
   Airplanes*, U.S. Department of Defense (5 November 1980), sec. 3.7 (atmospheric disturbances).
.. [2] MIL-HDBK-1797, *Flying Qualities of Piloted Aircraft*, U.S.
   Department of Defense (1997), the atmospheric-disturbance models.
.. [3] C. W. Campbell, "Monte Carlo turbulence simulation using rational
   approximations to von Karman spectra", AIAA J. 24(1), 62-66 (1986).
.. [4] F. M. Hoblit, *Gust Loads on Aircraft: Concepts and Applications*,
   AIAA (1988), ch. 2-4.
"""

from __future__ import annotations

import functools

import control
import numpy as np
from scipy import optimize, special

from .._record import Record
from .._timebase import AIRSPEED_RANGE, SECONDS, mark_time_base
from .._validation import as_choice, as_float_array, as_in_interval, as_int, as_positive_scalar
from ..lti import signal_name

__all__ = [
    "LENGTH_SCALE_RANGE",
    "MAX_SIGMA",
    "NOISE_INTENSITY",
    "TURBULENCE_MODELS",
    "VON_KARMAN_BAND",
    "VON_KARMAN_CONSTANT",
    "VON_KARMAN_HANDBOOK_DENOMINATOR",
    "VON_KARMAN_HANDBOOK_NUMERATOR",
    "VON_KARMAN_METHODS",
    "VonKarmanError",
    "checked_scalars",
    "dryden_filter",
    "psd_kernel",
    "turbulence_psd",
    "von_karman_error",
    "von_karman_filter",
]

#: Spectra accepted by :func:`turbulence_psd`.
TURBULENCE_MODELS = ("dryden", "von_karman")
#: Rational approximations accepted by :func:`von_karman_filter` (Eq. T6).
VON_KARMAN_METHODS = ("handbook", "fit")
#: ``a = Gamma(1/3) / (sqrt(pi) Gamma(5/6))`` of Eq. T3 (the handbook's 1.339).
VON_KARMAN_CONSTANT = special.gamma(1.0 / 3.0) / (np.sqrt(np.pi) * special.gamma(5.0 / 6.0))
#: Autocorrelation ``E[n(t) n(t + t')] = NOISE_INTENSITY delta(t')`` of the
#: unit-intensity white noise that drives the filters (Eq. T4): one-sided
#: PSD 1 per rad/s in the convention of Eq. T1.
NOISE_INTENSITY = np.pi
#: Band of ``x = tau omega = L omega / U`` on which the von Kármán
#: approximations are fitted and their error is stated: from about a
#: fifteenth of the corner ``x = 1 / a`` to forty times it, the band that carries 90 % of
#: the variance of Eq. T3 (below it 1.6 %, above it 8.1 %).
VON_KARMAN_BAND = (0.05, 30.0)
#: Numerator of the handbook approximation (Eq. T6), ascending powers of ``tau s``.
VON_KARMAN_HANDBOOK_NUMERATOR = (1.0, 2.7478, 0.3398)
#: Its denominator, ascending powers of ``tau s``.
VON_KARMAN_HANDBOOK_DENOMINATOR = (1.0, 2.9958, 1.9754, 0.1539)
#: Scale lengths ``L`` [m] accepted (a millimetre to 1000 km; MIL-F-8785C's
#: run from about 0.5 m to 760 m): with :data:`unsteady_ss._timebase.AIRSPEED_RANGE`
#: they keep ``tau = L / U`` and ``1 / tau`` finite and normal (a ``tau`` that
#: under- or overflows gives a zero PSD or a filter of zero rates).
LENGTH_SCALE_RANGE = (1e-3, 1e6)
#: Largest RMS gust velocity accepted [m/s]: far above any atmospheric value
#: (MIL-F-8785C's severe turbulence has sigma_w below 8 m/s); keeps sigma^2 finite.
MAX_SIGMA = 1000.0
# Largest order of a fitted von Kármán filter (0.0005 dB on the band at 6).
_MAX_FIT_ORDER = 6
# Starts of the fit (T6): first corner, last corners tried, and the p-norms.
_START_LOW = 0.4
_START_SPANS = (5.0, 10.0, 20.0, 40.0, 80.0)
_FIT_POWERS = (4, 8, 16)
# Samples of the band for the fit and for the stated error.
_BAND_SAMPLES = 400


#: The scalars of the spectra and filters: name -> (smallest, largest, unit). sigma may
#: be 0, still air (a zero PSD, a filter of zero gain): MIL-F-8785C Fig. 7 gives
#: sigma_w = 0 for light turbulence above 45000 ft (unsteady_ss.turbulence_scales).
_SCALAR_RANGES = {"sigma": (0.0, MAX_SIGMA, "m/s"), "length_scale": (*LENGTH_SCALE_RANGE, "m"),
                  "airspeed": (*AIRSPEED_RANGE, "m/s")}


def checked_scalars(sigma, length_scale, airspeed):
    """Return the validated ``sigma`` [m/s] and ``tau = L / U`` [s] (Eq. T2), each in range.

    Parameters
    ----------
    sigma, length_scale, airspeed : float
        As for :func:`turbulence_psd`.

    Returns
    -------
    sigma, tau : float

    See Also
    --------
    turbulence_psd : the face whose scalars these are.

    Examples
    --------
    >>> from unsteady_ss.aero import checked_scalars
    >>> checked_scalars(3.0, 533.0, 73.2)[1] == 533.0 / 73.2
    True
    """
    sigma, length_scale, airspeed = (
        as_in_interval(as_positive_scalar(value, name, allow_zero=name == "sigma"), name,
                       *_SCALAR_RANGES[name])
        for name, value in (("sigma", sigma), ("length_scale", length_scale),
                            ("airspeed", airspeed)))
    return sigma, length_scale / airspeed


def _von_karman_shape(x):
    """``Phi_K / Phi_K(0)`` of Eq. T3 at ``x = tau omega``.

    As ``(8/3) r^(5/6) - (5/3) r^(11/6)`` with ``r = 1 / (1 + (a x)^2)``,
    which stays finite (0) where ``(a x)^2`` overflows.
    """
    with np.errstate(over="ignore"):
        r = 1.0 / (1.0 + (VON_KARMAN_CONSTANT * x) ** 2)
    return 8.0 / 3.0 * r ** (5.0 / 6.0) - 5.0 / 3.0 * r ** (11.0 / 6.0)  # (T3)


def _dryden_shape(x):
    """``Phi_D / Phi_D(0)`` of Eq. T2 as ``r (3 - 2 r)``, ``r = 1 / (1 + x^2)``."""
    with np.errstate(over="ignore"):
        r = 1.0 / (1.0 + x * x)
    return r * (3.0 - 2.0 * r)  # (T2): (1 + 3x^2)/(1 + x^2)^2


def turbulence_psd(omega, sigma, length_scale, airspeed, model="dryden"):
    """Return the one-sided PSD of the vertical gust velocity (Dryden or von Kármán).

    Parameters
    ----------
    omega : array_like
        Temporal frequencies [rad/s], >= 0.
    sigma : float
        RMS gust velocity ``sigma_w`` [m/s], >= 0 (at most :data:`MAX_SIGMA`; 0:
        still air, a zero PSD).
    length_scale : float
        Scale length ``L`` [m] of MIL-F-8785C's forms (twice MIL-HDBK-1797's
        ``L_w``), in :data:`LENGTH_SCALE_RANGE`.
    airspeed : float
        True airspeed ``U`` [m/s], in ``AIRSPEED_RANGE`` (1e-3 to 1e4; frozen
        field: ``omega = U Omega``).
    model : {"dryden", "von_karman"}
        Eq. T2 or Eq. T3.

    Returns
    -------
    ndarray
        ``Phi(omega)`` [(m/s)^2 / (rad/s)], same shape as `omega`; its
        integral over ``0 <= omega < inf`` is ``sigma^2`` (Eq. T1).

    Raises
    ------
    TypeError
        If `omega` is not real numbers, or a scalar is not a real number.
    ValueError
        For a negative or non-finite `omega`, a scalar out of its range or
        an unknown `model`.

    See Also
    --------
    dryden_filter : the shaping filter whose output has the Dryden PSD.
    von_karman_filter : rational approximations of the von Kármán PSD.
    unsteady_ss.turbulence_scales : sigma and L of MIL-F-8785C by altitude.
    unsteady_ss.response_psd : an aircraft's response to this PSD.

    Examples
    --------
    >>> float(turbulence_psd(0.0, 1.0, np.pi, 1.0))  # sigma^2 tau / pi
    1.0

    Moderate turbulence at low altitude (``sigma = 3`` m/s, ``L = 533`` m),
    flown through at 73.2 m/s:

    >>> turbulence_psd([0.0, 0.1, 1.0], 3.0, 533.0, 73.2).round(4)
    array([20.8597, 23.0788,  1.1442])
    >>> turbulence_psd([0.0, 0.1, 1.0], 3.0, 533.0, 73.2, model="von_karman").round(4)
    array([20.8597, 21.6629,  1.2312])
    """
    omega = as_float_array(omega, "omega", allow_empty=True, nonnegative=True)
    sigma, tau = checked_scalars(sigma, length_scale, airspeed)
    as_choice(model, "model", TURBULENCE_MODELS)
    return psd_kernel(omega, sigma, tau, model)


def psd_kernel(omega, sigma, tau, model):
    """Return :func:`turbulence_psd` of checked arguments: the kernel for the other layers.

    Parameters
    ----------
    omega : float or ndarray
        Temporal frequencies [rad/s], >= 0 (not checked).
    sigma : float
        RMS gust velocity [m/s] (not checked).
    tau : float
        ``L / U`` [s], > 0 (not checked).
    model : {"dryden", "von_karman"}
        Eq. T2 or Eq. T3 (not checked).

    Returns
    -------
    float or ndarray
        ``Phi(omega)`` [(m/s)^2 / (rad/s)] (Eq. T1-T3).

    See Also
    --------
    turbulence_psd : the checked face.

    Examples
    --------
    >>> from unsteady_ss.aero import psd_kernel
    >>> float(psd_kernel(0.0, 1.0, np.pi, "dryden"))  # sigma^2 tau / pi
    1.0
    """
    with np.errstate(over="ignore"):
        x = tau * omega
    shape = _dryden_shape(x) if model == "dryden" else _von_karman_shape(x)  # (T2), (T3)
    return sigma**2 * tau / np.pi * shape


def _filter(numerator, denominator, gain, tau, name):
    """``gain N(tau s) / D(tau s)`` (ascending coefficients) as named state space.

    Realised for ``tau = 1`` and then time-scaled, ``(A / tau, B / tau, C,
    D)``, so that no power of ``tau`` is formed (it could overflow).
    """
    unit = control.tf2ss(control.tf(np.asarray(numerator)[::-1], np.asarray(denominator)[::-1]))
    return _gust_filter(np.asarray(unit.A) / tau, np.asarray(unit.B) / tau,
                        gain * np.asarray(unit.C), gain * np.asarray(unit.D), name)


def _gust_filter(a, b, c, d, name, output="w_gust"):
    """A shaping filter's matrices as ``noise -> output``, states ``<output>_lag1 ...``, in
    seconds.

    Its rates are per second (``tau = L / U`` [s]): recorded as its time base.
    """
    return mark_time_base(control.ss(a, b, c, d, inputs=["noise"], outputs=[output],
                                     states=[f"{output}_lag{i + 1}" for i in range(a.shape[0])],
                                     name=name), SECONDS)


def dryden_filter(sigma, length_scale, airspeed, *, name="dryden", output="w_gust"):
    """Build the Dryden shaping filter, unit-intensity white noise to ``w_gust``.

    Parameters
    ----------
    sigma : float
        RMS gust velocity [m/s], >= 0 (at most :data:`MAX_SIGMA`; 0: still air).
    length_scale : float
        Scale length ``L`` [m] (MIL-F-8785C's form, Eq. T2), in
        :data:`LENGTH_SCALE_RANGE`.
    airspeed : float
        True airspeed [m/s], in ``AIRSPEED_RANGE`` (1e-3 to 1e4).
    name : str
        System name (nonempty).
    output : str
        The output's name (default ``"w_gust"``; ``"v_gust"`` for the side
        gust, whose Dryden spectrum has the same form, MIL-F-8785C).

    Returns
    -------
    control.StateSpace
        Input ``noise`` (white, autocorrelation ``pi delta(t)``, one-sided
        PSD 1: Eq. T4), output `output` [m/s], states ``<output>_lag1``
        (``n / (1 + tau s)``) and ``<output>_lag2`` (``n / (1 + tau s)^2``).
        ``|H(i omega)|^2`` equals :func:`turbulence_psd` (``"dryden"``)
        exactly (Eq. T5); no feedthrough. In seconds: its attribute
        ``time_base`` is ``TimeBase("seconds")`` (made in seconds, so
        without the airspeed and chord of a half-chord rate;
        :func:`unsteady_ss.time_base_of`).

    Raises
    ------
    TypeError
        If a scalar is not a real number or `name` not a string.
    ValueError
        If a scalar is out of its range.

    See Also
    --------
    turbulence_psd : the spectrum it realises (Eq. T2).
    von_karman_filter : the same for the von Kármán spectrum.
    unsteady_ss.turbulence_rms : an aircraft's RMS response to it.

    Examples
    --------
    The output variance from the Lyapunov equation (noise intensity ``pi``)
    is ``sigma^2``:

    >>> import control
    >>> f = dryden_filter(3.0, 533.0, 73.2)
    >>> x = control.lyap(f.A, np.pi * f.B @ f.B.T)
    >>> round(float(np.sqrt((f.C @ x @ f.C.T)[0, 0])), 6)
    3.0
    """
    sigma, tau = checked_scalars(sigma, length_scale, airspeed)
    name, output = signal_name(name, "name"), signal_name(output, "output")
    gain = sigma * np.sqrt(tau / np.pi)  # (T5)
    a = np.array([[-1.0, 0.0], [1.0, -1.0]]) / tau  # two cascaded lags 1/(1 + tau s)
    b = np.array([[1.0 / tau], [0.0]])
    c = gain * np.array([[np.sqrt(3.0), 1.0 - np.sqrt(3.0)]])  # (T5), partial fractions
    return _gust_filter(a, b, c, np.zeros((1, 1)), name, output)


def _fit_residual(params, x, target, order):
    """``ln |H|^2 / Phi_K(0) - ln(Phi_K / Phi_K(0))`` for log poles / zeros (T6)."""
    poles, zeros = np.exp(params[:order]), np.exp(params[order:])
    log_h2 = (np.sum(np.log1p((x[:, None] / zeros) ** 2), axis=1)
              - np.sum(np.log1p((x[:, None] / poles) ** 2), axis=1))
    return log_h2 - target


@functools.lru_cache(maxsize=_MAX_FIT_ORDER)
def _fitted_factor(order):
    """Poles and zeros (in ``x = tau omega``) of the fitted filter of `order` (T6).

    Least squares on the log ratio, then the ``p``-norms ``p = 4, 8, 16`` of
    it (BFGS), which move the fit towards the smallest largest error; from a
    few interlaced starts (poles and zeros alternating, geometrically spaced
    from ``x = 0.4`` to each of :data:`_START_SPANS`), the best kept.
    """
    x = np.geomspace(*VON_KARMAN_BAND, _BAND_SAMPLES)
    target = np.log(_von_karman_shape(x))
    best, best_error = None, np.inf
    # A bad trial step may overflow; its residual is then inf and is refused.
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        for span in _START_SPANS:
            edges = np.geomspace(_START_LOW, span, 2 * order - 1)
            params = np.log(np.concatenate([edges[0::2], edges[1::2]]))
            params = optimize.least_squares(_fit_residual, params, args=(x, target, order),
                                            method="lm").x
            for power in _FIT_POWERS:
                params = optimize.minimize(
                    lambda v, p=power: np.sum(_fit_residual(v, x, target, order) ** p),
                    params, method="BFGS").x
            error = np.max(np.abs(_fit_residual(params, x, target, order)))
            if error < best_error:
                best, best_error = params, error
    return np.sort(np.exp(best[:order])), np.sort(np.exp(best[order:]))


def _coefficients(order, method):
    """Ascending numerator and denominator coefficients in ``tau s`` (T6)."""
    if method == "handbook":
        if order != 3:
            raise ValueError(f"order must be 3 for method='handbook' (MIL-HDBK-1797's "
                             f"third-order filter); got {order}")
        return VON_KARMAN_HANDBOOK_NUMERATOR, VON_KARMAN_HANDBOOK_DENOMINATOR
    poles, zeros = _fitted_factor(order)
    # prod(1 + tau s / z) / prod(1 + tau s / p): stable, minimum phase
    num = np.polynomial.polynomial.polyfromroots(-zeros) / np.prod(zeros)
    den = np.polynomial.polynomial.polyfromroots(-poles) / np.prod(poles)
    return tuple(num), tuple(den)


def von_karman_filter(sigma, length_scale, airspeed, *, order=3, method="handbook",
                      name="von_karman"):
    """Build a rational shaping filter approximating the von Kármán spectrum (Eq. T6).

    Parameters
    ----------
    sigma : float
        RMS gust velocity [m/s], >= 0 (at most :data:`MAX_SIGMA`; 0: still air).
    length_scale : float
        Scale length ``L`` [m] (MIL-F-8785C's form, Eq. T3), in
        :data:`LENGTH_SCALE_RANGE`.
    airspeed : float
        True airspeed [m/s], in ``AIRSPEED_RANGE`` (1e-3 to 1e4).
    order : int
        States of the filter: 3 for ``"handbook"``; 1 to 6 for ``"fit"``.
    method : {"handbook", "fit"}
        MIL-HDBK-1797's third-order approximation, or a least-squares fit of
        `order` real poles and ``order - 1`` real zeros on
        :data:`VON_KARMAN_BAND` (see the module notes).
    name : str
        System name (nonempty).

    Returns
    -------
    control.StateSpace
        Input ``noise`` (unit intensity, Eq. T4), output ``w_gust`` [m/s],
        states ``w_gust_lag1 ...``; ``|H(0)|^2`` equals ``Phi_K(0)``. Its
        error against :func:`turbulence_psd` is :func:`von_karman_error`.
        In seconds (attribute ``time_base``, :func:`unsteady_ss.time_base_of`).

    Raises
    ------
    TypeError
        If a scalar is not a real number, `order` not an integer or `name`
        not a string.
    ValueError
        If a scalar is out of its range, `method` unknown, or `order` not 3
        for ``"handbook"`` or not 1 to 6 for ``"fit"``.

    See Also
    --------
    von_karman_error : how closely each approximation follows the spectrum.
    dryden_filter : the exact shaping filter of the Dryden spectrum.
    turbulence_psd : the spectrum (Eq. T3).

    Examples
    --------
    The handbook filter: three states, exact at ``omega = 0``:

    >>> import unsteady_ss as us
    >>> f = us.von_karman_filter(3.0, 533.0, 73.2)
    >>> f.state_labels
    ['w_gust_lag1', 'w_gust_lag2', 'w_gust_lag3']
    >>> exact = us.turbulence_psd(0.0, 3.0, 533.0, 73.2, model="von_karman")
    >>> round(abs(complex(f(0j))) ** 2 / float(exact), 9)
    1.0
    """
    sigma, tau = checked_scalars(sigma, length_scale, airspeed)
    as_choice(method, "method", VON_KARMAN_METHODS)
    order = as_int(order, "order", minimum=1, maximum=_MAX_FIT_ORDER)
    name = signal_name(name, "name")
    num, den = _coefficients(order, method)
    return _filter(num, den, sigma * np.sqrt(tau / np.pi), tau, name)  # (T6)


class VonKarmanError(Record):
    """How closely a von Kármán shaping filter's PSD follows Eq. T3 on a band.

    Attributes
    ----------
    order : int
        States of the filter.
    method : str
        ``"handbook"`` or ``"fit"`` (:func:`von_karman_filter`).
    band : tuple of float
        ``(x_low, x_high)``, the band of ``x = L omega / U`` (dimensionless).
    max_db : float
        ``max |10 log10(|H|^2 / Phi_K)|`` on the band [dB].
    max_relative : float
        ``max ||H|^2 / Phi_K - 1|`` on the band.
    variance_ratio : float
        The filter's output variance (Lyapunov, Eq. T4) over ``sigma^2``.

    All independent of ``sigma``, ``L`` and ``U``.

    See Also
    --------
    von_karman_error : makes it.
    von_karman_filter : the filter it describes.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> error = us.von_karman_error()
    >>> error.method, error.order, round(error.max_db, 2), round(error.variance_ratio, 3)
    ('handbook', 3, 0.48, 0.962)
    """

    order: int
    method: str
    band: tuple[float, ...]
    max_db: float
    max_relative: float
    variance_ratio: float


def von_karman_error(*, order=3, method="handbook", band=VON_KARMAN_BAND):
    """Return the error of a von Kármán filter's PSD on a band of ``x = L omega / U``.

    Parameters
    ----------
    order : int
        As for :func:`von_karman_filter`.
    method : {"handbook", "fit"}
        As for :func:`von_karman_filter`.
    band : (float, float)
        ``(x_low, x_high)``, ``0 < x_low < x_high``: the band of the
        nondimensional frequency ``tau omega`` (default
        :data:`VON_KARMAN_BAND`).

    Returns
    -------
    VonKarmanError
        ``.max_db``, ``max |10 log10(|H|^2 / Phi_K)|`` on the band [dB];
        ``.max_relative``, ``max ||H|^2 / Phi_K - 1|`` there;
        ``.variance_ratio``, the filter's output variance (Lyapunov, Eq. T4)
        over ``sigma^2``; and the `order`, `method` and `band` it is for.
        All independent of ``sigma``, ``L`` and ``U``.

    Raises
    ------
    TypeError
        If `order` is not an integer or `band` not real numbers.
    ValueError
        As for :func:`von_karman_filter`, or for a `band` that is not
        ``(x_low, x_high)`` with ``0 < x_low < x_high``.

    See Also
    --------
    von_karman_filter : the filter.
    turbulence_psd : the spectrum it is compared with.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> round(us.von_karman_error().max_db, 3)  # the handbook filter, 3 states
    0.478
    >>> round(us.von_karman_error(order=4, method="fit").max_db, 3)
    0.027
    """
    as_choice(method, "method", VON_KARMAN_METHODS)
    order = as_int(order, "order", minimum=1, maximum=_MAX_FIT_ORDER)
    band = as_float_array(band, "band", ndim=1)
    if band.shape != (2,) or not 0.0 < band[0] < band[1]:
        raise ValueError(f"band must be (x_low, x_high) with 0 < x_low < x_high; got {band}")
    num, den = _coefficients(order, method)
    sys = _filter(num, den, np.sqrt(1.0 / np.pi), 1.0, "von_karman")  # sigma = L = U = 1 (T6)
    x = np.geomspace(band[0], band[1], _BAND_SAMPLES)
    h2 = np.abs(np.asarray(sys(1j * x)).ravel()) ** 2
    ratio = h2 / (1.0 / np.pi * _von_karman_shape(x))  # Phi_K of (T3) with sigma = tau = 1
    p = control.lyap(sys.A, NOISE_INTENSITY * sys.B @ sys.B.T)  # (T4)
    return VonKarmanError(order=order, method=method, band=(float(band[0]), float(band[1])),
                          max_db=float(np.max(np.abs(10.0 * np.log10(ratio)))),
                          max_relative=float(np.max(np.abs(ratio - 1.0))),
                          variance_ratio=float((sys.C @ p @ sys.C.T)[0, 0]))
