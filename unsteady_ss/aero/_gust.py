"""Sears's function and Küssner's indicial gust-lift function.

Time is the package's half-chord time ``s`` (wing half-chords travelled,
defined once in :func:`~unsteady_ss.reduced_time`, Eq. 11); frequencies are
the matching reduced frequency ``k = omega b / U`` per half-chord ``b = c/2``.
A gust is a vertical velocity ``w(x - U t)`` frozen in the air and convected
past the aerofoil; ``x`` runs from the leading edge ``x = -b`` to the
trailing edge ``x = b``.

Equations used below (numbered for the comments on the implementing lines):

(G1) Sears's function (Sears 1941): the lift of a thin aerofoil in the
     sinusoidal gust ``w = w_0 exp(i k (s - x/b))``, divided by
     ``2 pi rho U b w_0`` (its quasi-steady value) and referred to the gust
     velocity at **mid-chord** at the same instant,

     .. math:: S(k) = [J_0(k) - i J_1(k)]\\,C(k) + i J_1(k)
               = \\frac{2}{\\pi k\\,[H_0^{(2)}(k) - i H_1^{(2)}(k)]},

     with ``C`` Theodorsen's function (W1 of
     :mod:`~unsteady_ss.aero._wagner_function`).

(G2) Referred to the gust velocity at the **leading edge**, which the gust
     reaches one half-chord earlier, ``S_0(k) = exp(-i k) S(k)``. With
     ``H_nu^(2)(k) = (2/pi) i^(nu+1) K_nu(i k)`` both continue to the Laplace
     variable ``p`` of half-chord time (``p = i k``):

     .. math:: S(p) = \\frac{1}{p\\,[K_0(p) + K_1(p)]}, \\qquad
               S_0(p) = \\frac{e^{-p}}{p\\,[K_0(p) + K_1(p)]}
               = \\frac{1}{p\\,[\\tilde K_0(p) + \\tilde K_1(p)]},

     ``K~_nu = exp(p) K_nu`` (scipy's ``kve``), e.g. Palacios & Cesnik (2023).

(G3) Their expansions. Small ``k`` (``K_0 ~ -L``, ``p K_1 ~ 1``,
     ``L = ln(p/2) + gamma``): ``S(p) = 1 + p L + O(p^2 L^2)``, i.e.
     ``S(k) = 1 - pi k/2 + i k (ln(k/2) + gamma)`` and
     ``S_0(k) = S(k) - i k``, to ``O(k^2 ln^2 k)``. Large ``|p|`` (Hankel
     asymptotics of ``K_nu``):

     .. math:: S_0(p) = (2 \\pi p)^{-1/2}\\left[1 - \\frac{1}{8p}
               + \\frac{5}{128 p^2} - \\frac{23}{1024 p^3}
               + O(p^{-4})\\right].

(G4) Küssner's function ``psi(s)`` (Küssner 1936; Sears & Sparks 1941) is
     the lift growth, normalised to ``psi(inf) = 1``, after a sharp-edged
     gust front reaches the leading edge at ``s = 0``. The gust is a step
     in ``w`` at the leading edge, so its Laplace transform is

     .. math:: \\bar\\psi(p) = \\frac{S_0(p)}{p}
               = \\frac{e^{-p}}{p^2\\,[K_0(p) + K_1(p)]}.

     Causality: by (G3) ``|psi_bar(p)| ~ |2 pi p|^(-1/2) / |p|`` uniformly in
     ``Re p >= 0``, so for ``s < 0`` the Bromwich contour closes to the
     right and ``psi(s) = 0``: no lift before the gust arrives. (With the
     mid-chord reference, ``S(p)/p = e^{p} psi_bar(p)`` grows like ``e^p``
     and its inverse is ``psi(s + 1)``, nonzero from ``s = -1`` on.)

(G5) Branch-cut inversion of (G4). ``psi_bar`` is analytic in the plane
     cut along the negative real axis, except for the pole at ``p = 0``
     (residue ``S_0(0) = 1``), and ``O(|p|^(-3/2))`` there, so for
     ``s > 0`` the contour folds onto the cut. With
     ``K_nu(x e^{i pi}) = e^{-i nu pi} K_nu(x) - i pi I_nu(x)``,
     ``Im psi_bar(-x + i0) = pi g(x)`` and

     .. math:: \\psi(s) = 1 - \\int_0^\\infty e^{-x s}\\,g(x)\\,dx, \\quad
               g(x) = \\frac{e^{x}\\,(I_0(x) + I_1(x))}{x^2\\left[(K_0(x)
               - K_1(x))^2 + \\pi^2 (I_0(x) + I_1(x))^2\\right]}
               = \\frac{\\tilde I}{x^2\\,[e^{-4x} \\tilde K^2
               + \\pi^2 \\tilde I^2]},

     ``I~ = e^{-x}(I_0 + I_1)``, ``K~ = e^{x}(K_0 - K_1)``. ``g(0+) = 1``
     and, unlike Wagner's integrand (W3), ``g`` decays only algebraically:
     ``g(x) = c_inf x^(-3/2) (1 + 1/(8x) + O(x^-2))``,
     ``c_inf = 1 / (pi sqrt(2 pi))``.

(G6) The slow tail is taken out in closed form with
     ``h(x) = (1 - e^{-x})^2 x^(-3/2)`` (``~ x^(1/2)`` at 0), whose Laplace
     transform is a second difference of ``Gamma(-1/2) sqrt(s)``:

     .. math:: \\int_0^\\infty e^{-x s} h(x)\\,dx
               = 2\\sqrt{\\pi}\\,(2\\sqrt{s+1} - \\sqrt{s} - \\sqrt{s+2})
               = \\frac{4\\sqrt{\\pi}}{(\\sqrt{s} + \\sqrt{s+1})
               (\\sqrt{s} + \\sqrt{s+2})(\\sqrt{s+1} + \\sqrt{s+2})},

     so ``psi(s) = 1 - c_inf H(s) - int_0^inf e^{-xs} (g - c_inf h) dx``
     with ``H`` the right-hand side (free of cancellation) and a remainder
     ``g - c_inf h = O(x^(-5/2))``.

(G7) Small ``s``, from (G3) term by term
     (``L^-1[p^(-n-3/2)] = s^(n+1/2) / Gamma(n + 3/2)``):
     ``psi(s) = (sqrt(2 s)/pi) (1 - s/12 + s^2/96 - 23 s^3/13440 + ...)``.

(G8) Large ``s``, from ``psi_bar(p) = 1/p + (L - 1) + p (L^2 - 3L/2 + 3/4)
     + ...`` at small ``p``: ``psi(s) = 1 - 1/s + (1/2 - 2 ln 2s)/s^2
     + O(ln(s)^2 / s^3)``.

(G9) Exponential approximations ``psi(s) ~ 1 - sum a_i exp(-b_i s)``:
     Sears & Sparks (1941), ``1 - 0.5 e^{-0.13 s} - 0.5 e^{-s}``, and
     R. T. Jones's, ``1 - 0.236 e^{-0.058 s} - 0.513 e^{-0.364 s}
     - 0.171 e^{-2.42 s}`` (as quoted by Bisplinghoff, Ashley & Halfman,
     sec. 5-7, and Leishman, ch. 8).

(G10) The gust's effective angle of attack. Theodorsen's function in the
      Laplace variable is ``C(p) = K_1(p) / (K_0(p) + K_1(p))``, so (G2)
      factors as ``S_0(p) = C(p) E(p)`` with

      .. math:: E(p) = \\frac{S_0(p)}{C(p)} = \\frac{e^{-p}}{p\\,K_1(p)}.

      The gust lift is the Wagner (Duhamel) response to an effective angle
      of attack whose Laplace transform is ``E(p) w/U``: for a sharp-edged
      gust ``alpha_g(s) = L^-1[E(p)/p]``, which rises from 0 like
      ``(2 sqrt 2 / pi) sqrt(s) (1 - s/4 + ...)`` (large-``p`` Hankel
      expansion ``E ~ sqrt(2/(pi p)) (1 - 3/(8p) + ...)``) to 1 like
      ``1 - 1/(2 s^2)``. ``E(p)`` is ``O(|p|^(1/2))`` in ``Re p >= 0``, so
      ``alpha_g`` is causal (zero before the gust reaches the leading edge).
      ``K_1`` has no zeros in the cut plane, and the branch-cut inversion
      of (G5) gives, with ``K_1(x e^{i pi}) = -K_1(x) - i pi I_1(x)``,

      .. math:: \\alpha_g(s) = 1 - \\int_0^\\infty e^{-x s}\\,g_e(x)\\,dx, \\quad
                g_e(x) = \\frac{e^{x} I_1(x)}{x^2\\,[K_1(x)^2 + \\pi^2 I_1(x)^2]}
                = \\frac{\\tilde I_1}{x^2\\,[e^{-4x}\\tilde K_1^2 + \\pi^2 \\tilde I_1^2]},

      ``g_e(x) ~ x/2`` at 0 and ``~ 2 c_inf x^(-3/2)`` at infinity, so the
      tail subtraction (G6) applies with ``2 c_inf``.

(G11) Check: ``psi(s) = phi_W(0) alpha_g(s) + int_0^s phi_W'(t)
      alpha_g(s - t) dt`` with Wagner's ``phi_W`` is Küssner's function
      exactly (it is ``S_0 = C E`` in the time domain); to second order,
      ``(1/2 + s/8) * (2 sqrt 2/pi) sqrt s (1 - s/4)`` convolved gives
      ``sqrt(2 s)/pi (1 - s/12)``, (G7).

(G12) A finite wing's gust function (lifting line). With the induced
      downwash of the trailing vortices uniform along the chord (lifting
      line), the wing's lift obeys ``C_L = 2 pi [S_0 w/U - C w_i/U]`` for a
      gust and ``C_L = 2 pi C [alpha - w_i/U]`` for a change of angle of
      attack, with the same induced downwash ``w_i`` (a linear functional of
      the wing's circulation history, whatever raised it). Eliminating
      ``w_i`` gives, for any wake model, ``C_L,gust(p) = Phi_A(p) E(p) w/U``,
      ``Phi_A`` the finite wing's transfer function for alpha: the finite
      wing's gust function is its indicial lift for alpha (Eq. 2 / 12, the
      paper's one-vortex ring) driven by the effective angle (G10),

      .. math:: \\psi_A(s) = \\phi_A(0)\\,\\alpha_g(s)
                + \\int_0^s \\phi_A'(t)\\,\\alpha_g(s - t)\\,dt,

      normalised by the finite wing's steady lift slope ``(C_La)_inf``.
      Assumptions: thin wing, incompressible potential flow, a gust front
      normal to the flight path reaching the whole span at once (straight,
      unswept wing), chordwise penetration that of the 2-D aerofoil (strip
      theory inside the lifting line), and the wake correction of Eq. 2
      (one shed vortex, convected at ``U/2``, a distance ``x0`` behind the
      3/4-chord line at the start). As ``A -> inf`` (G12) tends to (G11)
      with Eq. 2's two-dimensional limit ``(x0 + s/2)/(1 + x0 + s/2)`` in
      place of Wagner's function, not to Küssner's function exactly.

References
----------
.. [1] H. G. Küssner, "Zusammenfassender Bericht über den instationären
   Auftrieb von Flügeln", Luftfahrtforschung 13(12), 410-424 (1936).
.. [2] W. R. Sears, "Some Aspects of Non-Stationary Airfoil Theory and Its
   Practical Application", J. Aeronaut. Sci. 8(3), 104-108 (1941).
.. [3] W. R. Sears and B. O. Sparks, "On the Reaction of an Elastic Wing to
   Vertical Gusts", J. Aeronaut. Sci. 9(2), 64-67 (1941).
.. [4] I. E. Garrick, "On Some Reciprocal Relations in the Theory of
   Nonstationary Flows", NACA TR 629 (1938).
.. [5] R. L. Bisplinghoff, H. Ashley and R. L. Halfman, *Aeroelasticity*,
   Addison-Wesley (1955), sec. 5-7.
.. [6] J. G. Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed.,
   Cambridge University Press (2006), ch. 8.
.. [7] R. Palacios and C. E. S. Cesnik, *Dynamics of Flexible Aircraft*,
   Cambridge University Press (2023), ch. 3.
"""

from __future__ import annotations

import functools

import numpy as np
from scipy import special

from .._quadrature import geometric_gauss_rule
from .._defaults import SHED_VORTEX_X0
from .._threads import single_blas_thread
from .._validation import as_choice, as_float_array, as_in_interval
from ..lti import ExponentialModel
from ._indicial import ASPECT_RATIO_RANGE, X0_RANGE, finite_wing_factor, kernel_values

__all__ = [
    "GUST_S_MAX",
    "JONES_KUSSNER",
    "JONES_KUSSNER_AMPLITUDES",
    "JONES_KUSSNER_RATES",
    "KUSSNER_METHODS",
    "LIFT_WAKE_SPEED_RATIO",
    "SEARS_REFERENCES",
    "SEARS_SPARKS_KUSSNER",
    "SEARS_SPARKS_KUSSNER_AMPLITUDES",
    "SEARS_SPARKS_KUSSNER_RATES",
    "WAKE_SPEED_RANGE",
    "finite_wing_kussner",
    "gust_effective_angle",
    "gust_indicial_from_alpha",
    "kussner",
    "sears",
]

#: Methods accepted by :func:`kussner`.
KUSSNER_METHODS = ("exact", "sears_sparks", "jones")
#: Gust reference points accepted by :func:`sears` (Eq. G1, G2).
SEARS_REFERENCES = ("midchord", "leading_edge")

#: Sears & Sparks's (1941) approximation of Küssner's function,
#: ``psi(s) ~ 1 - sum(a_i exp(-b_i s))`` (Eq. G9): the amplitudes ``a_i`` ...
SEARS_SPARKS_KUSSNER_AMPLITUDES = (0.5, 0.5)
#: ... and the rates ``b_i`` [per half-chord travelled].
SEARS_SPARKS_KUSSNER_RATES = (0.13, 1.0)
#: ... and as an :class:`~unsteady_ss.ExponentialModel`
#: (``1 - 0.5 exp(-0.13 s) - 0.5 exp(-s)``), for fits and lag states.
SEARS_SPARKS_KUSSNER = ExponentialModel(
    1.0, SEARS_SPARKS_KUSSNER_AMPLITUDES, SEARS_SPARKS_KUSSNER_RATES
)
#: R. T. Jones's three-exponential approximation of Küssner's function
#: (Eq. G9): the amplitudes ``a_i`` (they add up to 0.92: ``psi(0) = 0.08``) ...
JONES_KUSSNER_AMPLITUDES = (0.236, 0.513, 0.171)
#: ... and the rates ``b_i`` [per half-chord travelled].
JONES_KUSSNER_RATES = (0.058, 0.364, 2.42)
#: ... and as an :class:`~unsteady_ss.ExponentialModel`
#: (``1 - 0.236 exp(-0.058 s) - 0.513 exp(-0.364 s) - 0.171 exp(-2.42 s)``).
JONES_KUSSNER = ExponentialModel(1.0, JONES_KUSSNER_AMPLITUDES, JONES_KUSSNER_RATES)

#: Shed-vortex speeds over ``U`` that :func:`finite_wing_kussner` accepts.
WAKE_SPEED_RANGE = (1e-3, 10.0)
#: Speed of the shed vortex over ``U`` in the wing's lift, Eq. 2 / Eq. 12
#: (the one-vortex wake moves away at ``U/2``).
LIFT_WAKE_SPEED_RATIO = 0.5

# Below this reduced frequency the small-k expansion (G3) replaces kve: its
# error O(k^2 ln^2 k) is < 5e-16 there, while the kve form loses the
# relative accuracy of S - 1 ~ k ln k (as for Theodorsen's function).
_SMALL_K = 1e-9
# Above this one the large-|p| expansion (G3) replaces kve (which returns NaN
# from k ~ 1e10 on); its relative error ~ 707 / (32768 k^4) < 3e-18 there.
_LARGE_K = 1e4
# Coefficients of (G3), powers 0..3 of 1/p, in the bracket of S_0(p).
_LARGE_P_SERIES = (1.0, -1.0 / 8.0, 5.0 / 128.0, -23.0 / 1024.0)

# c_inf of (G5): g(x) ~ c_inf x^(-3/2) as x -> inf.
_TAIL_COEFFICIENT = 1.0 / (np.pi * np.sqrt(2.0 * np.pi))
# Quadrature for (G6): panels [x_j, 4 x_j] from _X_LOW to past _X_HIGH. The
# remainder's integral beyond _X_HIGH is ~ c_inf X^(-3/2) / 12 < 1e-16.
_X_LOW = 1e-14
_X_HIGH = 1e10
_PANEL_RATIO = 4.0
_PANEL_NODES = 16
# Nodes with x s beyond this are left out of the sum (e^-50 ~ 2e-22).
_EXP_CUTOFF = 50.0
# Nodes with x s_max below this enter the sum of a block by their moments,
# a Taylor polynomial of this order in s: remainder < 1/21! ~ 2e-20 of the
# weights (whose magnitudes add up to ~1).
_TAYLOR_REACH = 1.0
_TAYLOR_ORDER = 20
# A block's points span at most this ratio s_max/s_min (so ~5 panels remain
# between the Taylor reach and the cutoff) ...
_BLOCK_RATIO = 2.0
# ... and at most this many elements of one panel's exp(-outer(s, x)).
_BLOCK_ELEMENTS = 1 << 19


def _sears_leading_edge(k):
    """``S_0(k)`` (G2) for validated ``k >= 0``, with the expansions (G3)."""
    small = k < _SMALL_K
    large = k > _LARGE_K
    p = 1j * np.where(small | large, 1.0, k)  # keeps kve finite
    values = np.array(1.0 / (p * (special.kve(0, p) + special.kve(1, p))), dtype=complex)  # (G2)
    if np.any(small):
        ks = k[small]
        with np.errstate(divide="ignore", invalid="ignore"):
            log_term = np.where(ks > 0, np.log(ks) - np.log(2.0) + np.euler_gamma, 0.0)
        # S_0 = 1 - pi k/2 + i k (ln(k/2) + gamma - 1) (G3), in real arithmetic
        # (a complex product of subnormal k gives nan)
        low = np.empty(ks.shape, dtype=complex)
        low.real = 1.0 - 0.5 * np.pi * ks
        low.imag = ks * (log_term - 1.0)
        values[small] = low
    if np.any(large):
        kl = k[large]
        inv_p = -1j / kl
        with np.errstate(under="ignore"):
            bracket = np.polynomial.polynomial.polyval(inv_p, _LARGE_P_SERIES)  # (G3)
            # (2 pi p)^(-1/2) = (2 pi k)^(-1/2) exp(-i pi/4)
            values[large] = np.exp(-0.25j * np.pi) / np.sqrt(2.0 * np.pi * kl) * bracket
    return values


def sears(k, reference="midchord"):
    """Return Sears's function, the lift of a thin aerofoil in a sinusoidal gust.

    Parameters
    ----------
    k : array_like
        Reduced frequency ``k = omega b / U`` per half-chord ``b`` (the
        frequency conjugate to the half-chord time ``s`` of
        :func:`~unsteady_ss.reduced_time`; the gust's wavelength is
        ``2 pi b / k``), >= 0.
    reference : {"midchord", "leading_edge"}
        Where the gust velocity the lift is referred to is taken.
        ``"midchord"`` (Sears 1941, Eq. G1): ``S(k) = [J0 - i J1] C + i J1``.
        ``"leading_edge"`` (Eq. G2): ``S_0(k) = exp(-i k) S(k)``, the
        frequency response whose indicial function is Küssner's
        (:func:`kussner`, Eq. G4).

    Returns
    -------
    ndarray of complex
        The lift divided by ``2 pi rho U b w`` with ``w`` the gust velocity
        at the reference point, same shape as `k` (0-d for a scalar);
        1 at ``k = 0``.

    Raises
    ------
    TypeError
        If `k` is not real numbers.
    ValueError
        If `k` is negative, NaN or infinite, or `reference` is not one of
        :data:`SEARS_REFERENCES`.

    Notes
    -----
    Computed from the modified-Bessel form ``S_0(ik) = 1 / (ik (K~0 + K~1))``
    (Eq. G2, scipy's exponentially scaled ``kve``) for
    ``1e-9 <= k <= 1e4`` and from the expansions (G3) outside that range.
    ``|S| = |S_0|`` falls from 1 to ``(2 pi k)^(-1/2)`` as ``k -> inf``;
    the phase of ``S_0`` tends to ``-pi/4``, that of ``S`` turns like
    ``k - pi/4``.

    See Also
    --------
    kussner : its indicial counterpart (with the leading-edge reference).
    unsteady_ss.theodorsen : the lift deficiency for a change of angle of attack.

    Examples
    --------
    >>> complex(sears(0.0))
    (1+0j)
    >>> k = np.array([0.5, 2.0])
    >>> bool(np.allclose(sears(k, reference="leading_edge"), np.exp(-1j * k) * sears(k)))
    True
    """
    as_choice(reference, "reference", SEARS_REFERENCES)
    k = as_float_array(k, "k", allow_empty=True, nonnegative=True)
    values = _sears_leading_edge(k)
    if reference == "midchord":
        values = values * np.exp(1j * k)  # S = exp(i k) S_0 (G2)
    return values


def _branch_cut_density(x):
    """``g(x)`` of (G5), via exponentially scaled Bessel functions."""
    k_diff = special.k0e(x) - special.k1e(x)  # e^{x} (K0 - K1)
    i_sum = special.i0e(x) + special.i1e(x)  # e^{-x} (I0 + I1)
    with np.errstate(under="ignore"):
        e4 = np.exp(-4.0 * x)
    return i_sum / (x * x * (e4 * k_diff * k_diff + np.pi**2 * i_sum * i_sum))  # (G5)


def _tail_density(x):
    """``h(x) = (1 - e^{-x})^2 x^(-3/2)`` of (G6)."""
    return np.expm1(-x) ** 2 / (x * np.sqrt(x))  # (G6)


def _tail_transform(s):
    """``int_0^inf e^{-xs} h(x) dx`` of (G6), without cancellation, for s >= 0."""
    r0, r1, r2 = np.sqrt(s), np.sqrt(s + 1.0), np.sqrt(s + 2.0)
    with np.errstate(under="ignore"):
        return 4.0 * np.sqrt(np.pi) / (r0 + r1) / (r0 + r2) / (r1 + r2)  # (G6)


@functools.lru_cache(maxsize=2)
def _branch_cut_rule(density, tail_coefficient):
    """Nodes ``x``, weights ``w * (density - c h)(x)`` and moments of the fixed rule for (G6).

    One builder for both branch-cut densities: Küssner's ``g`` (G5) with
    ``c = c_inf`` and the effective angle's ``g_e`` (G10) with
    ``c = 2 c_inf``; each rule is built once and cached (read-only arrays).

    Composite 16-point Gauss-Legendre on geometrically graded panels
    ``[x_j, 4 x_j]`` from ``1e-14`` to beyond ``1e10``: the panels resolve
    the scale ``1/s`` of ``exp(-x s)`` for every ``s`` up to ~1e13, the
    ``x ln x`` behaviour of ``g`` near 0, and the ``x^(1/2)`` of ``h``.
    ``[0, 1e-14]`` is one midpoint node. Beyond ``1e10`` the remainder
    ``~ c_inf x^(-5/2) / 8`` integrates to below 1e-16.

    Parameters
    ----------
    density : callable
        ``x -> g(x)``, the branch-cut density (:func:`_branch_cut_density`
        or :func:`_angle_density`).
    tail_coefficient : float
        ``c`` of its ``x^(-3/2)`` tail, taken out in closed form.

    Returns
    -------
    (ndarray, ndarray, ndarray)
        Nodes (ascending), weights times the remainder density, and their
        prefix moments (:func:`_taylor_moments`).
    """
    x, weights = geometric_gauss_rule(_X_LOW, _X_HIGH, _PANEL_RATIO, _PANEL_NODES)
    remainder = density(x) - tail_coefficient * _tail_density(x)  # (G6)
    wf = weights * remainder
    moments = _taylor_moments(x, wf)
    for array in (x, wf, moments):
        array.setflags(write=False)
    return x, wf, moments


def _taylor_moments(x, wf):
    """Prefix moments ``M[i, k] = sum_{j<i} wf_j (-x_j)^k / k!``, ``k <= _TAYLOR_ORDER``.

    ``sum_{j<i} wf_j e^{-x_j s} = sum_k M[i, k] s^k`` to below ``1e-19``
    while ``x_{i-1} s <= _TAYLOR_REACH``. Summed in extended precision
    (``numpy.longdouble``), then rounded once: each moment is exact to
    rounding; ``x^k`` stays below ``1e213``.
    """
    k = np.arange(_TAYLOR_ORDER + 1)
    wide = np.longdouble
    factorials = np.cumprod(np.maximum(k, 1).astype(wide))  # k!
    terms = wf.astype(wide)[:, None] * (-x.astype(wide)[:, None]) ** k / factorials
    moments = np.zeros((x.size + 1, k.size), dtype=wide)
    moments[1:] = np.cumsum(terms, axis=0)
    return moments.astype(float)


def _branch_cut_sum(s, rule, tail_coefficient):
    """``1 - c T(s) - sum_j w_j e^{-x_j s}`` (G6) for validated 1-D ``s > 0``.

    The points are taken in ascending order, in blocks spanning at most a
    ratio :data:`_BLOCK_RATIO`. In a block of points ``s_min .. s_max``:

    * the nodes with ``x s_max < _TAYLOR_REACH``, up to the start of a
      panel, are summed at once by their Taylor moments (Horner's rule);
    * those with ``x s_min > _EXP_CUTOFF``, beyond the end of a panel, are
      skipped (their terms are below ``e^-50`` times the weights, whose
      magnitudes add up to ~1);
    * the ~5 panels between take 16 exponentials per point, those of the
      first: the nodes of a panel are exactly 4 times those of the one
      below (``_PANEL_RATIO = 2^2``), so ``e^{-4 x s}``, the next panel's
      terms, is the square of the square. The relative error of
      ``e^{-X}`` so made grows like ``X / X_0`` from its first panel's
      ``X_0 >= _TAYLOR_REACH / 8``: its absolute error stays below
      ``8 max(X e^{-X}) eps ~ 3 eps``.

    Equal to the direct sum of every term to rounding (tested against it
    in extended precision); some 16 exponentials per point instead of ~400.

    Parameters
    ----------
    s : ndarray
        Reduced times [half-chords], > 0.
    rule : (ndarray, ndarray, ndarray)
        Nodes ``x`` (ascending: a midpoint node, then panels of
        ``_PANEL_NODES``), weights times the remainder density, and their
        prefix moments (:func:`_branch_cut_rule`).
    tail_coefficient : float
        ``c``, the coefficient of the closed-form ``x^{-3/2}`` tail ``T(s)``.

    Returns
    -------
    ndarray
    """
    x, wf, moments = rule
    n = _PANEL_NODES
    order = np.argsort(s, kind="stable")
    ascending = s[order]
    values = np.empty_like(ascending)
    start = 0
    with np.errstate(over="ignore", under="ignore"):
        while start < ascending.size:
            stop = int(np.searchsorted(ascending, _BLOCK_RATIO * ascending[start], side="right"))
            chunk = ascending[start : min(stop, start + _BLOCK_ELEMENTS // n)]
            used = int(np.searchsorted(x, _EXP_CUTOFF / chunk[0]))  # nodes before the cutoff
            first = int(np.searchsorted(x, _TAYLOR_REACH / chunk[-1]))
            panel = max(first - 1, 0) // n  # the panel of node `first`
            taylor = 1 + panel * n if first else 0  # nodes [0, taylor) by their moments
            lag = np.full(chunk.size, moments[taylor, -1])
            for moment in moments[taylor, -2::-1]:
                lag = lag * chunk + moment  # sum_{j < taylor} w_j e^{-x_j s}
            if taylor == 0 and used:
                lag += np.exp(-chunk * x[0]) * wf[0]  # s > 1e14: the midpoint node too
            terms = None
            for low in range(1 + panel * n, used, n):
                if terms is None:
                    terms = np.exp(-np.outer(chunk, x[low : low + n]))
                else:
                    terms *= terms
                    terms *= terms  # e^{-4 x s}: this panel's nodes are 4 x the last's
                lag += terms @ wf[low : low + n]
            values[start : start + chunk.size] = (
                1.0 - tail_coefficient * _tail_transform(chunk) - lag  # (G6)
            )
            start += chunk.size
    out = np.empty_like(values)
    out[order] = values
    return out


@single_blas_thread  # one BLAS thread: 2-4 times faster on 2 cores
def _kussner_exact(s):
    """Küssner's function from (G6) for ``s > 0``; `s` validated, 1-D."""
    rule = _branch_cut_rule(_branch_cut_density, _TAIL_COEFFICIENT)  # (G5)
    return _branch_cut_sum(s, rule, _TAIL_COEFFICIENT)  # (G6)


def kussner(s, method="exact"):
    """Return Küssner's indicial gust-lift function ``psi(s)``.

    The growth of the lift of a thin aerofoil after a sharp-edged gust
    front reaches its leading edge, relative to its steady value:
    ``psi(s) = 0`` for ``s <= 0``, ``psi(inf) = 1`` (Küssner 1936).

    Parameters
    ----------
    s : array_like
        Half-chord time since the gust front reached the leading edge (the
        number of half-chords travelled, see
        :func:`~unsteady_ss.reduced_time`); any finite value (the
        response is 0 before the gust arrives).
    method : {"exact", "sears_sparks", "jones"}
        ``"exact"``: the branch-cut inversion (Eq. G5, G6) of the Laplace
        transform ``S_0(p)/p`` of Sears's function referred to the leading
        edge, evaluated with a fixed quadrature; absolute error below
        1e-14 for every ``s``.
        ``"sears_sparks"``: ``1 - 0.5 exp(-0.13 s) - 0.5 exp(-s)``
        (Sears & Sparks 1941; :data:`SEARS_SPARKS_KUSSNER`); error below
        0.095 (largest near ``s = 0.2``, where the exact function rises
        like ``sqrt(2 s)/pi``), 0.034 for ``s >= 5`` (near ``s = 26``).
        ``"jones"``: ``1 - 0.236 exp(-0.058 s) - 0.513 exp(-0.364 s)
        - 0.171 exp(-2.42 s)`` (R. T. Jones; :data:`JONES_KUSSNER`);
        it jumps to 0.08 at ``s = 0``, its largest error there; error
        below 0.016 for ``s >= 0.2``, 0.0125 for ``s >= 1`` (near ``s = 66``).
        Both approximations approach 1 exponentially, not like ``1 - 1/s``.

    Returns
    -------
    ndarray
        ``psi(s)``, float, same shape as `s` (0-d for a scalar).

    Raises
    ------
    TypeError
        If `s` is not real numbers (a string, complex values, ...).
    ValueError
        If `s` is NaN or infinite, or `method` is not one of
        :data:`KUSSNER_METHODS`.

    Notes
    -----
    The Laplace transform of ``psi`` is ``e^{-p} / (p^2 (K0(p) + K1(p)))``
    (Eq. G4); it is ``O(|p|^(-3/2))`` in the right half-plane, which makes
    ``psi`` causal. ``psi(s) ~ sqrt(2 s)/pi (1 - s/12 + ...)`` as
    ``s -> 0`` (Eq. G7) and ``psi(s) = 1 - 1/s + (1/2 - 2 ln 2s)/s^2 + ...``
    as ``s -> inf`` (Eq. G8). Exponential fits and lag states: pass samples
    to :func:`unsteady_ss.fit_exponentials` (with ``final_value=1.0``,
    ``initial_value=0.0``) and realise ``fit.model.to_statespace(...)``.

    References
    ----------
    Küssner (1936); Sears (1941); Sears & Sparks (1941); Bisplinghoff,
    Ashley & Halfman (1955), sec. 5-7. Full entries in the module docstring.

    See Also
    --------
    sears : its frequency response.
    finite_wing_kussner : the gust function of a finite wing.
    gust_effective_angle : the effective angle of attack of the same gust.
    SEARS_SPARKS_KUSSNER, JONES_KUSSNER : the approximations as ExponentialModels.

    Examples
    --------
    >>> float(kussner(0.0)), float(kussner(-3.0))
    (0.0, 0.0)
    >>> round(float(kussner(10.0)), 6)
    0.856137
    >>> kussner([0.0, 1.0], method="sears_sparks").round(4)
    array([0.   , 0.377])
    """
    as_choice(method, "method", KUSSNER_METHODS)
    s = as_float_array(s, "s", allow_empty=True)
    out = np.zeros(s.shape)
    after = s > 0 if method == "exact" else s >= 0
    if method == "exact":
        out[after] = _kussner_exact(s[after])
    else:
        model = SEARS_SPARKS_KUSSNER if method == "sears_sparks" else JONES_KUSSNER
        # s * rate may overflow for huge s; exp(-inf) = 0 is then right.
        with np.errstate(over="ignore", under="ignore"):
            out[after] = model(s[after])  # (G9)
    return out


# ---------------------------------------------------------------------------
# The gust's effective angle of attack (G10) and a finite wing's gust
# function (G12).

# g_e(x) ~ 2 c_inf x^(-3/2) as x -> inf (G10).
_ANGLE_TAIL_COEFFICIENT = 2.0 * _TAIL_COEFFICIENT
# Gauss-Legendre nodes per panel of the convolution (G12); the panels are
# graded by halving down to _FINEST half-chords (in t near t = 0, in
# w = sqrt(s - t) near w = 0), at least _MIN_PANELS of them.
_CONVOLUTION_NODES = 10
_FINEST = 0.01
_MIN_PANELS = 8
# Points per block of the convolution (bounds its memory to ~10 MB).
_CONVOLUTION_BLOCK = 2048
#: Largest half-chord time ``gust_indicial_from_alpha`` and
#: :func:`finite_wing_kussner` accept (there ``1 - psi`` is ~1e-12).
GUST_S_MAX = 1e6


def _angle_density(x):
    """``g_e(x)`` of (G10), via exponentially scaled Bessel functions."""
    k1 = special.k1e(x)  # e^{x} K1
    i1 = special.i1e(x)  # e^{-x} I1
    with np.errstate(under="ignore"):
        e4 = np.exp(-4.0 * x)
    return i1 / (x * x * (e4 * k1 * k1 + np.pi**2 * i1 * i1))  # (G10)


@single_blas_thread  # as _kussner_exact
def _effective_angle(s):
    """``alpha_g(s)`` (G10) for validated 1-D ``s > 0``, by the sum of (G6)."""
    rule = _branch_cut_rule(_angle_density, _ANGLE_TAIL_COEFFICIENT)  # (G10)
    return _branch_cut_sum(s, rule, _ANGLE_TAIL_COEFFICIENT)  # (G6), (G10)


def gust_effective_angle(s):
    """Return the effective angle of attack of a sharp-edged gust, ``alpha_g(s)``.

    A thin aerofoil entering a sharp-edged gust of vertical velocity ``w``
    has the lift of Wagner's (Duhamel) response to the angle of attack
    ``alpha_g(s) w / U``: the gust's penetration of the chord, without the
    wake's lag (Eq. G10, G11 of the module docstring). Its Laplace
    transform is ``e^{-p} / (p^2 K_1(p))``.

    Parameters
    ----------
    s : array_like
        Half-chord time since the gust front reached the leading edge (any
        finite value; 0 before arrival).

    Returns
    -------
    ndarray
        ``alpha_g(s)``, same shape as `s`: 0 for ``s <= 0``, rising like
        ``(2 sqrt 2/pi) sqrt(s)``, tending to 1 like ``1 - 1/(2 s^2)``.

    Raises
    ------
    TypeError
        If `s` is not real numbers.
    ValueError
        If `s` is NaN or infinite.

    Notes
    -----
    Branch-cut inversion (Eq. G10) with the slow tail taken out in closed
    form and the fixed quadrature of :func:`kussner` (Eq. G6).

    See Also
    --------
    kussner : Wagner's response to this angle (Eq. G11).
    finite_wing_kussner : a finite wing's response to it (Eq. G12).
    unsteady_ss.fit_gust_penetration : its exponential fit in the gust blocks.

    Examples
    --------
    >>> from unsteady_ss import gust_effective_angle
    >>> float(gust_effective_angle(0.0))
    0.0
    >>> bool(0.9 < float(gust_effective_angle(5.0)) < 1.0)
    True
    """
    s = as_float_array(s, "s", allow_empty=True)
    out = np.zeros(s.shape)
    after = s > 0
    out[after] = _effective_angle(s[after])
    return out


def _half_rule(n_panels, nodes):
    """Gauss-Legendre nodes/weights on [0, 1] in panels [2^-j-1, 2^-j] and [0, 2^-n]."""
    t, w = np.polynomial.legendre.leggauss(nodes)
    edges = np.concatenate(([0.0], 2.0 ** -np.arange(n_panels, -1, -1.0)))
    lo, hi = edges[:-1, None], edges[1:, None]
    return ((lo + hi + (hi - lo) * t) / 2.0).ravel(), ((hi - lo) / 2.0 * w).ravel()


def gust_indicial_from_alpha(s, indicial, indicial_derivative):
    """A wing's gust function from its indicial lift for angle of attack (Eq. G12).

    ``psi(s) = phi(0) alpha_g(s) + int_0^s phi'(t) alpha_g(s - t) dt``, the
    Duhamel response of `indicial` to the gust's effective angle
    :func:`gust_effective_angle`. With Wagner's function this is Küssner's
    (Eq. G11); with a finite wing's it is that wing's lifting-line gust
    function (:func:`finite_wing_kussner`).

    Parameters
    ----------
    s : array_like
        Half-chord time since the gust front reached the leading edge,
        finite and <= :data:`GUST_S_MAX` (0 before arrival).
    indicial, indicial_derivative : callable
        ``phi(t)`` and ``phi'(t)`` of an array of ``t >= 0`` (smooth: the
        quadrature is Gauss-Legendre on graded panels). The caller's own
        functions (:func:`finite_wing_kussner`'s), trusted to be callable;
        the values of ``phi'`` are checked (by ``kernel_values``).

    Returns
    -------
    ndarray
        ``psi(s)``, same shape as `s`, normalised as `indicial` is.

    Notes
    -----
    ``[0, s/2]`` is integrated in ``t`` on panels graded towards ``t = 0``
    (where ``phi'`` varies on the scale of one half-chord), ``[s/2, s]`` in
    ``w = sqrt(s - t)``, which removes the ``sqrt`` of ``alpha_g`` at
    ``t = s``; panels halving down to 0.01, 10 nodes each (error ~1e-10
    with Wagner's function on ``s <= 200``, tested against :func:`kussner`).
    """
    s = as_float_array(s, "s", allow_empty=True)
    if s.size and float(np.max(s)) > GUST_S_MAX:
        raise ValueError(f"s must be <= {GUST_S_MAX:g} half-chords; got {float(np.max(s))!r}")
    out = np.zeros(s.shape)
    after = s > 0
    sa = s[after]
    if sa.size == 0:
        return out
    phi0 = float(np.asarray(indicial(np.zeros(1)), dtype=float).ravel()[0])
    values = np.empty(sa.size)
    for start in range(0, sa.size, _CONVOLUTION_BLOCK):
        chunk = sa[start : start + _CONVOLUTION_BLOCK]
        values[start : start + chunk.size] = _convolution(chunk, indicial_derivative)
    out[after] = phi0 * _effective_angle(sa) + values  # (G12)
    return out


def _derivative_values(indicial_derivative, t):
    """``phi'(t)`` for the 2-D nodes `t`, checked: real, finite, one value per node."""
    return kernel_values(indicial_derivative, t.ravel(), "indicial_derivative").reshape(t.shape)


def _convolution(sa, indicial_derivative):
    """``int_0^s phi'(t) alpha_g(s - t) dt`` of (G12) for 1-D ``sa > 0``."""
    top = float(np.max(sa)) / 2.0
    n_t = max(_MIN_PANELS, int(np.ceil(np.log2(top / _FINEST))))
    n_w = max(_MIN_PANELS, int(np.ceil(np.log2(np.sqrt(top) / _FINEST))))
    u, wu = _half_rule(n_t, _CONVOLUTION_NODES)
    half = sa[:, None] / 2.0
    t1 = half * u  # t in [0, s/2]
    v1 = sa[:, None] - t1
    r, wr = _half_rule(n_w, _CONVOLUTION_NODES)
    w_top = np.sqrt(half)
    w2 = w_top * r  # w in [0, sqrt(s/2)], v = w^2, t = s - w^2
    t2 = sa[:, None] - w2 * w2
    v = np.concatenate([v1, w2 * w2], axis=1)
    alpha = np.zeros(v.shape)
    alpha[v > 0] = _effective_angle(v[v > 0])
    d1 = _derivative_values(indicial_derivative, t1)
    d2 = _derivative_values(indicial_derivative, t2)
    n1 = u.size
    first = (d1 * alpha[:, :n1]) @ wu * half[:, 0]  # int_0^{s/2} phi'(t) alpha_g(s - t) dt
    second = (d2 * alpha[:, n1:] * 2.0 * w2) @ wr * w_top[:, 0]  # dt = 2 w dw  (G12)
    return first + second


def finite_wing_kussner(s, aspect_ratio, x0=SHED_VORTEX_X0, wake_speed_ratio=LIFT_WAKE_SPEED_RATIO):
    """Return a finite straight wing's indicial gust-lift function ``psi_A(s)`` (Eq. G12).

    The lift growth of a wing of aspect ratio ``A`` entering a sharp-edged
    vertical gust, normalised by its steady value ``(C_La)_inf w/U``: the
    paper's finite-wing indicial lift (Eq. 2 / Eq. 12, lifting line with one
    shed vortex) driven by the gust's effective angle of attack
    (:func:`gust_effective_angle`),

    .. math:: \\psi_A(s) = \\phi_A(0)\\,\\alpha_g(s)
              + \\int_0^s \\phi_A'(t)\\,\\alpha_g(s - t)\\,dt, \\quad
              \\phi_A(t) = \\frac{1 + R}{R + \\sqrt{1 + A^2/(x_0 + k t)^2}}.

    Derivation and assumptions: module docstring, (G10)-(G12). In short:
    under lifting line the trailing vortices' downwash depends only on the
    circulation history, so a gust and a change of angle of attack differ
    only in the 2-D forcing, ``S_0(p) = C(p) E(p)``; the gust acts as the
    angle ``E(p) w/U`` on the finite wing's alpha response.

    Parameters
    ----------
    s : array_like
        Wing half-chords travelled since the gust front reached the leading
        edge (Eq. 11), finite and <= :data:`GUST_S_MAX` (0 before arrival).
    aspect_ratio : float
        Wing aspect ratio ``A``, in ``[1e-3, 1e3]``.
    x0 : float, optional
        Initial distance of the shed vortex behind the 3/4-chord line in
        wing half-chords (> 0; default 1, Eq. 12).
    wake_speed_ratio : float, optional
        ``k``, the shed vortex's speed over ``U`` (> 0): 0.5 for the wing's
        lift (Eq. 2, default); 1.0 is the ring of Eq. 3-4 stretched at
        ``U``, used for the downwash at the tail (Eq. 13).

    Returns
    -------
    ndarray
        ``psi_A(s)``, same shape as `s`; 0 for ``s <= 0``, rising like
        ``phi_A(0) (2 sqrt 2/pi) sqrt(s)``, tending to 1.

    Raises
    ------
    TypeError
        If `s` is not real numbers.
    ValueError
        If `s` is NaN, infinite or beyond :data:`GUST_S_MAX`, or an
        argument is out of its range (`x0` in ``[1e-6, 1e3]`` half-chords,
        `wake_speed_ratio` in ``[1e-3, 10]``).

    Notes
    -----
    Compared with Küssner's function (2-D) and R. T. Jones's elliptic-wing
    gust functions (NACA Report 681, 1940) in ``tests/aero/test_finite_wing_gust.py``.

    See Also
    --------
    kussner : the two-dimensional gust function.
    unsteady_ss.wing_lift_indicial : the same wing's indicial lift for alpha (Eq. 2, 12).
    gust_effective_angle : the gust's effective angle that drives it.

    Examples
    --------
    >>> from unsteady_ss import finite_wing_kussner
    >>> float(finite_wing_kussner(0.0, 6.0))
    0.0
    >>> bool(float(finite_wing_kussner(20.0, 6.0)) > 0.8)
    True
    """
    aspect_ratio = as_in_interval(aspect_ratio, "aspect_ratio", *ASPECT_RATIO_RANGE,
                                  detail="(a wing's aspect ratio)")
    x0 = as_in_interval(x0, "x0", *X0_RANGE, detail="(half-chords)")
    k = as_in_interval(wake_speed_ratio, "wake_speed_ratio", *WAKE_SPEED_RANGE)
    big_r = np.hypot(aspect_ratio, 1.0)

    def phi(t):
        return finite_wing_factor(x0 + k * t, aspect_ratio)  # Eq. 2

    def dphi(t):
        z = x0 + k * t
        q = np.hypot(1.0, aspect_ratio / z)
        return k * (1.0 + big_r) * aspect_ratio**2 / (z**3 * q * (big_r + q) ** 2)  # d/dt Eq. 2

    return gust_indicial_from_alpha(s, phi, dphi)
