"""Spectral moments of a model's outputs in turbulence: adaptive quadrature of the exact spectrum.

The kernels here trust their arguments (the public faces check them).
Equations used below (numbered for the comments on the implementing lines):

(M1) Moment ``p`` of the cross-spectrum of outputs ``i`` and ``j`` driven by
     a gust of one-sided PSD ``Phi`` (convention of Eq. T1):

     .. math:: m_p(i, j) = \\int_0^\\infty \\omega^p\\,
               \\mathrm{Re}[H_i(i\\omega)\\,\\overline{H_j(i\\omega)}]\\,
               \\Phi(\\omega)\\,d\\omega;

     ``m_0(i, i)`` is the variance of output ``i``, ``m_0(i, j)`` the
     covariance of two outputs, ``m_2(i, i)`` the variance of its rate.

(M2) Pieces. The integrand varies on the scales of the model's modes and
     of the spectrum's corner ``1/tau = U/L``: break points at ``1/tau``, at
     the magnitude of each overdamped eigenvalue, and, for each
     underdamped pair ``-zeta w_n +- i w_d``, at ``w_d`` and
     ``w_d +- k zeta w_n`` (``k`` = 1, 3, 10), so that a resonance of any
     damping is a piece of its own. ``[0, w_1]`` is integrated in
     ``omega``, each later piece in ``ln omega`` (``d omega = omega du``),
     the last from the largest break point to :data:`TAIL_START` times it.

(M3) Tail. Beyond ``Omega`` the integrand falls like ``K omega^-e``, with
     ``e = q + r_i + r_j - p``: ``q`` the spectrum's decay (2 Dryden, 5/3
     von Kármán, Eq. T2-T3), ``r = 0`` for an output with feedthrough from
     the gust and at least 1 without. For ``e > 1`` the substitution
     ``s = (Omega / omega)^(e - 1)`` maps ``[Omega, inf)`` onto ``(0, 1]``,
     ``d omega = Omega s^(-e/(e-1)) ds / (e - 1)``, and the integrand onto a
     bounded function that tends to ``K Omega^(1-e) / (e - 1)`` at
     ``s = 0``: no truncation and no closed form for the tail. For
     ``e <= 1`` the moment is infinite (the caller says so).

(M4) Accuracy. Every piece by ``scipy.integrate.quad`` (QUADPACK, adaptive
     Gauss-Kronrod) to the relative tolerance :data:`QUADRATURE_RTOL` of
     the piece's value, or to an absolute tolerance given by the caller
     (for a cross moment, whose pieces may cancel); the pieces' error
     estimates are summed and returned beside the value.
"""

from __future__ import annotations

import numpy as np
from scipy import integrate, linalg

from .._defaults import FEEDTHROUGH_RTOL

__all__ = [
    "QUADRATURE_RTOL",
    "TAIL_START",
    "GustChannels",
    "break_frequencies",
    "moment",
    "observed_and_driven",
    "spectral_moment",
]

#: Relative tolerance asked of each piece of Eq. M1 (the piece's value, or
#: the caller's absolute tolerance): 1e-11 on a variance, so that the RMS
#: values it gives are good to 1e-8 with a margin for QUADPACK's error
#: estimate (checked against mpmath and Lyapunov in the tests).
QUADRATURE_RTOL = 1e-11
#: The last finite piece ends at this multiple of the largest break point
#: (Eq. M2); the tail substitution (Eq. M3) takes it from there.
TAIL_START = 10.0
# Multiples k of the half-width zeta w_n of a resonance at w_d (Eq. M2).
_RESONANCE_WIDTHS = (1.0, 3.0, 10.0)
# Break points closer than this ratio are merged (Eq. M2).
_MERGE_RATIO = 1.0 + 1e-6
# Subintervals QUADPACK may use per piece.
_QUAD_LIMIT = 200


class GustChannels:
    """The responses ``H_i(i omega)`` of chosen outputs to the gust, at one frequency at a time.

    Parameters
    ----------
    a, b, c, d : ndarray
        ``A (n, n)``, ``B (n,)`` of the gust input, ``C (k, n)``, ``D (k,)``
        of the outputs, in seconds (the states already reduced to those the
        outputs see and the gust reaches). ``A`` is balanced here (an exact
        similarity: Padé delays put entries of 1e8 beside 1 in it).
    """

    def __init__(self, a, b, c, d):
        self.a, t = linalg.matrix_balance(a) if a.size else (a, np.eye(0))
        self.b, self.c, self.d = np.linalg.solve(t, b) if a.size else b, c @ t, d
        self.eye = np.eye(a.shape[0])

    def __call__(self, omega):
        """``H(i omega)`` of every output, shape (k,)."""
        if not self.eye.size:
            return self.d.astype(complex)
        x = np.linalg.solve(1j * omega * self.eye - self.a, self.b)
        return self.c @ x + self.d


def break_frequencies(a, corner):
    """Ascending break points [rad/s] of Eq. M2 for the eigenvalues of `a` and a corner."""
    points = [corner]
    for lam in np.linalg.eigvals(a) if a.size else ():
        sigma, w_d = abs(lam.real), abs(lam.imag)
        if w_d > sigma:  # underdamped: a peak of half-width ~ sigma at w_d (M2)
            points += [w_d] + [w_d + s * k * sigma for k in _RESONANCE_WIDTHS for s in (-1, 1)]
        else:
            points.append(abs(lam))
    points = np.unique(np.array([p for p in points if p > 0.0]))
    keep = np.concatenate(([True], points[1:] / points[:-1] > _MERGE_RATIO))
    return points[keep]


def _quad(f, low, high, epsabs):
    """``(value, error estimate)`` of one piece (M4), QUADPACK's messages kept quiet.

    ``full_output`` stops QUADPACK's warnings; a piece that did not converge
    shows in its error estimate, which is returned.
    """
    value, error, *_ = integrate.quad(f, low, high, epsabs=epsabs, epsrel=QUADRATURE_RTOL,
                                      limit=_QUAD_LIMIT, full_output=1)
    return value, error


def spectral_moment(channels, rows, psd, power, decay, points, epsabs=0.0, upper=None):
    """Eq. M1 for the outputs ``rows = (i, j)`` of `channels`: ``(value, error estimate)``.

    Parameters
    ----------
    channels : GustChannels
        The outputs' responses.
    rows : tuple of int
        ``(i, j)`` rows of `channels` (``i == j``: the auto-moment).
    psd : callable
        ``Phi(omega)`` [(m/s)^2 per rad/s] at a float ``omega >= 0``.
    power : int
        ``p`` of Eq. M1 (0 or 2).
    decay : float
        ``e`` of Eq. M3, > 1: the power by which the integrand falls.
    points : ndarray
        The break points of Eq. M2, ascending, > 0.
    epsabs : float
        Absolute tolerance per piece (0: relative only, Eq. M4).
    upper : float, optional
        Integrate to this frequency only (the pieces of Eq. M2 below it, no
        tail); default to infinity.
    """
    i, j = rows

    def g(omega):  # (M1)
        h = channels(omega)
        return omega**power * (h[i] * np.conj(h[j])).real * psd(omega)

    def in_log(u):  # (M2): d omega = omega du
        omega = np.exp(u)
        return omega * g(omega)

    omega_end = TAIL_START * points[-1]

    def tail(s):  # (M3): omega = Omega s^(-1/(e-1))
        omega = omega_end * s ** (-1.0 / (decay - 1.0))
        return g(omega) * omega_end * s ** (-decay / (decay - 1.0)) / (decay - 1.0)

    if upper is not None:  # the pieces below it, the last ending there
        points = points[points < upper]
        omega_end = upper
    edges = np.log(np.append(points, omega_end))
    pieces = [_quad(g, 0.0, points[0] if points.size else omega_end, epsabs)]
    pieces += [_quad(in_log, lo, hi, epsabs) for lo, hi in zip(edges[:-1], edges[1:])]
    if upper is None:
        pieces.append(_quad(tail, 0.0, 1.0, epsabs))
    return sum(p[0] for p in pieces), sum(p[1] for p in pieces)


def observed_and_driven(a, b, c):
    """Indices of the states that the outputs see and the inputs reach.

    By the sparsity pattern of the matrices: the transfer function of the
    subsystem on these states equals that of the whole (every state left
    out either stays zero or feeds nothing that is kept).

    Parameters
    ----------
    a, b, c : ndarray
        ``A (n, n)``, ``B (n, m)``, ``C (k, n)``.

    Returns
    -------
    ndarray
        The kept state indices, ascending.
    """
    coupled = a != 0.0
    seen = np.any(c != 0.0, axis=0)
    reached = np.any(b != 0.0, axis=1)
    while True:  # grow both sets to their closures
        more_seen = seen | np.any(coupled[seen], axis=0)
        more_reached = reached | np.any(coupled[:, reached], axis=1)
        if np.array_equal(more_seen, seen) and np.array_equal(more_reached, reached):
            return np.flatnonzero(seen & reached)
        seen, reached = more_seen, more_reached


def moment(a, b, c, d, rows, psd, corner, spectrum_decay, power, epsabs=0.0, upper=None):
    """Eq. M1 for two outputs of a single-input gust channel: ``(value, error estimate)``.

    Parameters
    ----------
    a, b, c, d : ndarray
        ``A (n, n)``, ``B (n, 1)``, ``C (k, n)``, ``D (k, 1)`` of the gust
        channel, in seconds (stable on the states kept).
    rows : tuple of int
        ``(i, j)``, rows of `c`.
    psd : callable
        ``Phi(omega)`` at a float ``omega``.
    corner : float
        ``U / L`` [rad/s] (Eq. M2).
    spectrum_decay : float
        ``q`` of Eq. M3 (2 Dryden, 5/3 von Kármán).
    power : int
        ``p`` of Eq. M1.
    epsabs : float
        Absolute tolerance per piece (Eq. M4).
    upper : float, optional
        Integrate to this frequency [rad/s] only (default to infinity).

    Returns
    -------
    value, error : float
        The moment and QUADPACK's estimate of its error; ``(inf, 0)`` when
        the integrand falls no faster than ``1 / omega`` (``e <= 1``, Eq. M3)
        and no `upper` bounds it.
    """
    rows = list(dict.fromkeys(rows))  # one row for an auto-moment
    keep = observed_and_driven(a, b, c[rows])
    ak = a[np.ix_(keep, keep)]
    channels = GustChannels(ak, b[keep, 0], c[rows][:, keep], d[rows, 0].copy())
    points = break_frequencies(ak, corner)
    gains = np.max([np.abs(channels(w)) for w in points], axis=0)
    # a feedthrough below FEEDTHROUGH_RTOL of the largest gain is rounding (Eq. M3): it
    # would make the moment of the rates diverge
    channels.d[np.abs(channels.d) <= FEEDTHROUGH_RTOL * gains] = 0.0
    decay = spectrum_decay - power + sum(0.0 if channels.d[k] else 1.0 for k in (0, -1))
    if decay <= 1.0 and upper is None:  # (M3): a divergent integral
        return np.inf, 0.0
    return spectral_moment(channels, (0, len(rows) - 1), psd, power, decay, points, epsabs,
                           upper)
