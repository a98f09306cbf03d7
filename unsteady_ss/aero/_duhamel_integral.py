"""Duhamel integrals of sampled angle-of-attack histories (Eq. 8-10).

.. math:: C(s) = \\alpha(s_0)\\,\\phi(s - s_0) +
   \\int_{s_0}^{s} \\phi(s - \\sigma)\\,\\alpha'(\\sigma)\\,d\\sigma

for an indicial function ``phi`` and samples of ``alpha`` (which is taken
as zero before the first sample, so a nonzero first sample is a step). This
is the direct O(N^2) quadrature that the state-space models of this package
are tested against.

Quadrature
----------
Between samples ``alpha`` is linear (``alpha'`` constant on each interval).

* If the indicial function has an ``integral(s)`` method (its antiderivative,
  e.g. :class:`~unsteady_ss.ExponentialModel`), each interval is
  integrated exactly (product integration): the result is exact for
  piecewise-linear ``alpha``.
* Otherwise each interval uses the midpoint rule,
  ``phi(s_n - sigma_{j+1/2}) * (alpha_{j+1} - alpha_j)``: second order in
  the sample spacing for a smooth ``phi``; a kernel that starts like
  ``sqrt(s)``, as Küssner's, converges as ``h^1.5`` (its error falls by
  2.8, not 4, per halving of the spacing).

Principal-value kernels
-----------------------
The tail downwash (Eq. 13, Eq. 16) has a simple pole
``r / (s - s*)`` where the shed vortex passes the tail. For a
:class:`~unsteady_ss.SingularIndicial` the smooth part is treated
as above and the pole part as a Cauchy principal value, with ``alpha'``
interpolated linearly between its sample values (second-order
``numpy.gradient``): the integral of each hat function against
``1/(s_n - s* - sigma)`` is exact,

.. math:: \\int \\mathrm{hat}_m(\\sigma)\\,\\frac{d\\sigma}{c - \\sigma} =
   \\frac{G(\\sigma_{m+1}) - G(\\sigma_m)}{h_m} -
   \\frac{G(\\sigma_m) - G(\\sigma_{m-1})}{h_{m-1}},\\quad
   G(\\sigma) = v\\ln|v| - v,\\ v = c - \\sigma,

which stays finite when a sample falls on the pole (``v ln|v| -> 0``)
because the interpolated ``alpha'`` is continuous. Two cases remain:

* a step in alpha at the start (``alpha(s_0) != 0``) puts the pole itself
  into the response, ``alpha(s_0) r/(s - s_0 - s*)``: nan exactly at
  ``s - s_0 = s*``, large nearby, as the model says;
* ``alpha`` starts from rest but with a slope (``alpha'(s_0) != 0``, also a
  tiny one from sampling a smooth start): the principal value diverges
  like ``alpha'(s_0) r ln|s - s_0 - s*|``. Off the samples nearest
  ``s_0 + s*`` this is what is returned; on a sample that falls exactly
  there, the log is replaced by its mean over the first half-cell,
  ``ln(h_0/2) - 1``, so the result stays finite.

The smooth part uses piecewise-linear ``alpha`` and the pole part a
piecewise-linear ``alpha'`` (from sample values): both second order for
smooth alpha on uniform or smoothly graded grids; a kink in alpha is
resolved only to first order by the pole part near ``s_kink + s*``.
"""

from __future__ import annotations

from collections.abc import Callable

import control
import numpy as np
from scipy import signal
from scipy.special import xlogy

from .._validation import as_choice, as_float_array, as_instance, as_sorted_times, uniform_step
from ..lti import RationalModel
from ._indicial import SingularIndicial, kernel_values

__all__ = ["duhamel", "DUHAMEL_METHODS"]

#: Ways :func:`duhamel` sums its convolutions on a uniform grid.
DUHAMEL_METHODS = ("direct", "fft")


def _call(function, x):
    """The indicial function's values at `x`, checked (:func:`kernel_values`)."""
    return kernel_values(function, x, "indicial",
                         complex_hint=": a frequency response such as theodorsen or R(p) is not "
                                      "an indicial function",
                         pole_hint="; a kernel with a pole must be given as a SingularIndicial "
                                   "(e.g. tail_downwash_kernel)")


def _log_at_start(v0, h0):
    """ln|v_0|, or its mean over the first half-cell when a sample hits the pole.

    The PV of alpha'(sigma)/(c - sigma) with alpha' jumping at the start
    diverges like ln|c - s_0|; exactly on a sample the mean of ln|v| over
    ``0 < |v| <= h_0/2``, ``ln(h_0/2) - 1``, is used (the cell average of
    the integrable logarithm), so one sample does not become infinite.
    """
    return np.where(v0 == 0.0, np.log(0.5 * h0) - 1.0, np.log(np.abs(np.where(v0 == 0, 1, v0))))


def _uniform_step(s):
    """The sample spacing if `s` (3 samples or more) is uniform, else None.

    Uniform means within :data:`unsteady_ss._defaults.UNIFORM_SPACING_RTOL`
    of the mean spacing; treating such a grid as uniform changes the result
    by that relative amount only.
    """
    return uniform_step(s) if s.size >= 3 else None


def _convolve(x, y, method):
    return np.convolve(x, y) if method == "direct" else signal.fftconvolve(x, y)


def _smooth_part(indicial, s, alpha, method="direct"):
    """alpha_0 phi(s_n - s_0) + sum_j int phi(s_n - sigma) alpha' over each interval."""
    n_samples = s.size
    out = alpha[0] * _call(indicial, s - s[0])
    if n_samples < 2:
        return out
    dalpha = np.diff(alpha)
    h = np.diff(s)
    integral = getattr(indicial, "integral", None)
    step = _uniform_step(s)
    if step is not None:
        # Uniform grid: the weight of interval j at sample n depends on n - j
        # only, so the sum is one (direct, O(N^2)) discrete convolution.
        lags = step * np.arange(n_samples)
        if integral is not None:
            big_phi = _call(integral, lags)
            kernel = (big_phi[1:] - big_phi[:-1]) / step  # (Phi((m+1)h) - Phi(mh)) / h
        else:
            kernel = _call(indicial, lags[:-1] + 0.5 * step)  # midpoint rule
        out[1:] += _convolve(dalpha, kernel, method)[: n_samples - 1]
        return out
    for n in range(1, n_samples):
        lags = s[n] - s[: n + 1]  # s_n - sigma_j, j = 0..n, decreasing to 0
        if integral is not None:
            big_phi = _call(integral, lags)
            # int_{sigma_j}^{sigma_j+1} phi(s_n - sigma) dsigma = Phi(lag_j) - Phi(lag_j+1)
            out[n] += np.dot(dalpha[:n] / h[:n], big_phi[:-1] - big_phi[1:])
        else:
            mid = 0.5 * (lags[:-1] + lags[1:])
            out[n] += np.dot(dalpha[:n], _call(indicial, mid))  # midpoint rule
    return out


def _pole_part(location, s, alpha, method="direct"):
    """PV of int_{s_0}^{s_n} alpha'(sigma) / (s_n - location - sigma) dsigma, alpha' hat-interpolated."""
    n_samples = s.size
    slope = np.gradient(alpha, s, edge_order=2) if n_samples > 2 else np.full(
        n_samples, (alpha[-1] - alpha[0]) / (s[-1] - s[0]))
    h = np.diff(s)
    out = np.zeros(n_samples)
    step = _uniform_step(s)
    if step is not None:
        # Uniform grid: with k = n - m, v_m = k h - location and the interior
        # hat weight (G_{k-1} - 2 G_k + G_{k+1}) / h depends on k only.
        v = step * np.arange(n_samples + 1) - location
        big_g = xlogy(v, np.abs(v)) - v
        with np.errstate(divide="ignore"):
            g1 = -np.log(np.abs(v))
        g1_start = -_log_at_start(v, step)
        second = np.zeros(n_samples)
        second[1:] = (big_g[:-2][: n_samples - 1] - 2 * big_g[1:n_samples] + big_g[2:n_samples + 1]) / step
        conv = _convolve(slope, second, method)[:n_samples]  # sum_m slope_m second[n - m]
        n = np.arange(1, n_samples)
        first = (big_g[n - 1] - big_g[n]) / step  # (G(v_1) - G(v_0)) / h at node 0
        last = g1[0] - (big_g[0] - big_g[1]) / step  # G1(v_n) - (G(v_n) - G(v_{n-1})) / h
        out[1:] = conv[1:] - slope[0] * second[n] + slope[0] * first + slope[1:] * last
        if slope[0] != 0.0:
            out[1:] -= slope[0] * g1_start[n]  # boundary term -G1(sigma_0) alpha'_0
        return out
    for n in range(1, n_samples):
        v = s[n] - location - s[: n + 1]  # v_m = c - sigma_m
        big_g = xlogy(v, np.abs(v)) - v  # G = v ln|v| - v, G'' = 1/v (in sigma)
        g1_first = -float(_log_at_start(v[0], h[0]))  # G1 = -ln|c - sigma| at sigma_0
        g1_last = -np.log(np.abs(v[-1]))
        diff = (big_g[1:] - big_g[:-1]) / h[:n]  # (G(m+1) - G(m)) / h_m
        weights = np.empty(n + 1)
        weights[1:-1] = diff[1:] - diff[:-1]
        weights[0] = diff[0]
        weights[-1] = g1_last - diff[-1]
        total = np.dot(weights, slope[: n + 1])
        if slope[0] != 0.0:
            total -= slope[0] * g1_first  # boundary term -G1(sigma_0) alpha'_0
        out[n] = total
    return out


def duhamel(indicial, s, alpha, method="direct"):
    """Return the Duhamel integral of a sampled alpha history (Eq. 8-10).

    Parameters
    ----------
    indicial : callable or SingularIndicial or ExponentialModel
        The indicial function ``phi(s)`` (a callable of an array of
        half-chord times >= 0). An object with an ``integral`` method is
        integrated exactly between samples; a
        :class:`~unsteady_ss.SingularIndicial` has its pole
        integrated as a principal value (see the module notes).
    s : array_like, shape (N,)
        Sample times in wing half-chords (Eq. 11), strictly increasing,
        >= 0; the motion starts at ``s[0]``.
    alpha : array_like, shape (N,)
        Input at the sample times [rad] (or any signal: ``alpha - eps`` for
        the tail of Eq. 10). Taken as 0 before ``s[0]``.
    method : {"direct", "fft"}
        On a uniform grid the quadrature is a discrete convolution: summed
        directly (``numpy.convolve``, O(N^2)) or by FFT
        (``scipy.signal.fftconvolve``, O(N log N), equal to rounding).
        Non-uniform grids always use the direct per-sample sum.

    Returns
    -------
    ndarray, shape (N,)
        ``C(s_n)``. Second-order accurate in the sample spacing (exact for
        piecewise-linear alpha when `indicial` has ``integral``); nan only
        on a pole after a step in alpha (see the module notes).

    Raises
    ------
    TypeError
        If `indicial` is not callable or is a function of ``p`` (a
        RationalModel, a ``control.StateSpace``), returns complex values, or
        `s` or `alpha` is not real numbers.
    ValueError
        If `s` is not 1-D, strictly increasing, finite and >= 0, `alpha` is
        not finite or not of the shape of `s`, `indicial` returns values of
        another shape or non-finite values (a pole not given as a
        SingularIndicial), or `method` is not one of :data:`DUHAMEL_METHODS`.

    Notes
    -----
    The cost is O(N^2) time (O(N log N) with ``method="fft"`` on a uniform
    grid) and O(N) memory: it is the independent reference, not the fast
    path (use the lag-state models for that).

    See Also
    --------
    unsteady_ss.ExponentialModel : indicial functions integrated exactly, and as lag states.
    unsteady_ss.tail_downwash_kernel : a kernel with a pole (Eq. 13).
    unsteady_ss.integrate_longitudinal : the aircraft's equations by this quadrature.

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> s = np.linspace(0, 20, 201)
    >>> lift = us.duhamel(us.wagner, s, np.ones_like(s))  # a step in alpha: Wagner's function
    >>> bool(np.allclose(lift, us.wagner(s)))
    True
    """
    as_choice(method, "method", DUHAMEL_METHODS)
    s = as_sorted_times(s, "s", min_length=1)
    alpha = as_float_array(alpha, "alpha", shape=s.shape, shape_of="s")
    as_instance(indicial, "indicial", Callable, "callable")
    if isinstance(indicial, (RationalModel, control.StateSpace)):  # callables of p, not s
        raise TypeError(f"indicial must be a function of half-chord time s; got a "
                        f"{type(indicial).__name__}, whose call is its transfer function of p "
                        "(use RationalModel.step_response or ExponentialModel for lag states)")
    if isinstance(indicial, SingularIndicial):
        smooth = _smooth_part(indicial.regular, s, alpha, method)
        if indicial.strength == 0.0:
            return smooth
        with np.errstate(divide="ignore", invalid="ignore"):
            step_pole = alpha[0] * indicial.strength / (s - s[0] - indicial.location)
        step_pole = np.where(
            (s - s[0] == indicial.location) & (alpha[0] != 0.0), np.nan, step_pole)
        if s.size > 1:
            pole = indicial.strength * _pole_part(indicial.location, s, alpha, method)
        else:
            pole = np.zeros(1)
        return smooth + np.where(alpha[0] == 0.0, 0.0, step_pole) + pole
    return _smooth_part(indicial, s, alpha, method)
