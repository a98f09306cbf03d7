"""Indicial (unit-step) functions of the finite wing and the tail (Eq. 2-7, 12-14).

Every function of this module takes the nondimensional time ``s`` in wing
half-chords travelled (:func:`~unsteady_ss.reduced_time`, Eq. 11) and returns the
response to a unit step in angle of attack at ``s = 0`` normalised by its
steady value, so that each tends to 1 as ``s -> inf``.

References
----------
.. [1] W. R. Wells and M. J. Queijo, "Simplified Unsteady Aerodynamic
   Concepts with Application to Parameter Estimation", J. Aircraft, 1978
   (AIAA Paper 77-1124, 1977), Eq. 2-7 and 12-14.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .._defaults import SHED_VORTEX_X0, WAKE_SPEED_RATIO
from .._record import Record
from .._validation import (as_finite_scalar, as_float_array, as_in_interval,
                           as_instance, as_positive_scalar)

__all__ = [
    "wing_lift_indicial",
    "tail_downwash_indicial",
    "tail_downwash_singularity",
    "tail_downwash_kernel",
    "tail_lift_indicial",
    "SingularIndicial",
    "Singularity",
    "as_tail_arm",
    "finite_wing_factor",
    "kernel_values",
    "pole_geometry",
    "tail_lift_values",
]


#: Aspect ratios that Eq. 13 accepts (from gliders' ~50 with a wide margin).
ASPECT_RATIO_RANGE = (1e-3, 1e3)
#: Shed-vortex distances [half-chords] that Eq. 12-14 accept.
X0_RANGE = (1e-6, 1e3)
#: Largest tail arm ``l_t/(c_w/2)`` that Eq. 13 accepts.
TAIL_ARM_MAX = 1e4


def _times(s):
    return as_float_array(s, "s", allow_empty=True, nonnegative=True)


def finite_wing_factor(z, aspect_ratio):
    """The lifting-line factor ``(1 + R) / (R + sqrt(1 + A^2 / z^2))`` of Eq. 2.

    Parameters
    ----------
    z : ndarray
        Shed-vortex distance behind the 3/4-chord line in the surface's own
        half-chords (> 0; not validated: the callers have done it).
    aspect_ratio : float
        The surface's aspect ratio ``A`` (> 0), ``R = sqrt(A^2 + 1)``.

    Returns
    -------
    ndarray
        Rises from 0 (``z -> 0``) to 1 (``z -> inf``).
    """
    big_r = np.hypot(aspect_ratio, 1.0)
    with np.errstate(over="ignore"):  # A/z -> inf: the factor -> 0, correctly
        return (1.0 + big_r) / (big_r + np.hypot(1.0, aspect_ratio / z))  # Eq. 2


def wing_lift_indicial(s, aspect_ratio, x0=SHED_VORTEX_X0):
    """Return the indicial lift of a finite straight wing (Eq. 2 / Eq. 12).

    The lifting-line wing with its trailing vortices and one shed vortex
    convected at ``U/2``, a distance ``x0`` behind the 3/4-chord line at the
    start, gives, for a unit step in angle of attack,

    .. math:: \\frac{\\Delta C_L}{(C_{L\\alpha})_\\infty} =
       \\frac{1 + R}{R + \\sqrt{1 + A^2/(x_0/(c/2) + s/2)^2}},
       \\quad R = \\sqrt{A^2 + 1}.

    With ``x0 = 1`` half-chord this is Eq. 12.

    Parameters
    ----------
    s : array_like
        Wing half-chords travelled since the step (Eq. 11), >= 0.
    aspect_ratio : float
        Wing aspect ratio ``A = b^2/S`` (dimensionless, > 0).
    x0 : float, optional
        Initial distance of the shed vortex behind the 3/4-chord line, in
        wing half-chords (> 0). Default 1 (Eq. 12).

    Returns
    -------
    ndarray
        ``Delta C_L / (C_La)_inf`` (dimensionless), same shape as `s`; rises
        from ``(1 + R) / (R + sqrt(1 + A^2/x0^2))`` at ``s = 0`` to 1.

    Raises
    ------
    TypeError
        If `s` is not real numbers or a scalar is not a real number.
    ValueError
        If `s` is negative or not finite, or a scalar is not finite and > 0.

    See Also
    --------
    unsteady_ss.wagner : the two-dimensional limit (``A -> inf``).
    unsteady_ss.finite_wing_kussner : the same wing's lift in a sharp-edged gust.
    unsteady_ss.fit_exponentials : exponential fits of it, for lag states.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> us.wing_lift_indicial([0.0, 10.0, 100.0], aspect_ratio=6.0).round(4)
    array([0.5822, 0.9447, 0.999 ])
    """
    s = _times(s)
    aspect_ratio = as_positive_scalar(aspect_ratio, "aspect_ratio")
    x0 = as_positive_scalar(x0, "x0")
    return finite_wing_factor(x0 + 0.5 * s, aspect_ratio)  # Eq. 2, Eq. 12


class Singularity(Record):
    """A simple pole ``strength / (s - location)`` of an indicial function.

    Attributes
    ----------
    location : float
        ``s*``, wing half-chords travelled where the pole sits.
    strength : float
        The residue: ``strength / (s - s*)`` near the pole.

    See Also
    --------
    tail_downwash_singularity : the pole of Eq. 13.
    SingularIndicial : a function with such a pole.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> pole = us.tail_downwash_singularity(aspect_ratio=6.0, tail_arm=7.29)
    >>> pole.location, round(pole.strength, 4)
    (5.29, 2.4804)
    >>> pole.to_dict() == {"location": 5.29, "strength": pole.strength}
    True
    """

    location: float
    strength: float


def pole_geometry(aspect_ratio, tail_arm, x0, *, pole=True):
    """Validated Eq. 13 geometry, ``K`` and the pole location ``s*``.

    The one check of the geometry of Eq. 13 (and of the gust downwash that
    shares its vortex ring, :func:`unsteady_ss.gust_downwash_kernel`).
    Limits: beyond them no wing-tail aircraft exists, and the closed forms
    of Eq. 13 and of its pole-free part over- or underflow in floating point
    (``A^2``, ``1/z^2``), so that the kernel could no longer equal the
    function.

    Parameters
    ----------
    aspect_ratio, tail_arm, x0 : float
        As for :func:`tail_downwash_indicial`.
    pole : bool
        Also require the pole at ``s* > 0`` (``tail_arm > 1 + x0``).

    Returns
    -------
    tuple of float
        ``(aspect_ratio, tail_arm, x0, K, s*)``.
    """
    aspect_ratio = as_in_interval(aspect_ratio, "aspect_ratio", *ASPECT_RATIO_RANGE,
                                  detail="(a wing's aspect ratio)")
    x0 = as_in_interval(x0, "x0", *X0_RANGE, detail="(shed-vortex distance in half-chords)")
    tail_arm = as_in_interval(as_tail_arm(tail_arm, x0 if pole else None), "tail_arm", 0.0,
                              TAIL_ARM_MAX, "(tail arm in wing half-chords)")
    # K = sqrt((A / (l_t/c))^2 + 4) = sqrt((b/l_t)^2 + 4), l_t/c = tail_arm/2  (Eq. 13)
    with np.errstate(over="ignore"):
        k_tail = 2.0 * np.hypot(aspect_ratio / tail_arm, 1.0)
    location = tail_arm - 1.0 - x0  # X = 1 + x0 + s - l_t/(c/2) = 0  (Eq. 3, 6)
    return aspect_ratio, tail_arm, x0, k_tail, location


def as_tail_arm(tail_arm, x0=None):
    """Return ``tail_arm = l_t/(c_w/2)`` as a float > 0 (> ``1 + x0`` if given), or raise.

    Parameters
    ----------
    tail_arm : float
        Wing quarter-chord to tail quarter-chord in wing half-chords: > 0,
        the tail lies behind the wing.
    x0 : float, optional
        A validated shed-vortex distance [half-chords]: then ``tail_arm``
        must exceed ``1 + x0``, so that the shed vortex passes the tail at
        ``s* = tail_arm - 1 - x0 > 0``, where Eq. 13 and Eq. 16 are singular.

    Returns
    -------
    float
    """
    x = as_finite_scalar(tail_arm, "tail_arm")
    if x <= 0:
        raise ValueError(f"tail_arm must be > 0 (the tail lies behind the wing); got {x!r}")
    if x0 is not None and x <= 1.0 + x0:
        raise ValueError(f"tail_arm must be > 1 + x0 = {1.0 + x0!r} wing half-chords (the shed "
                         f"vortex must pass the tail, at s* = tail_arm - 1 - x0 > 0); got {x!r}")
    return x


def _pole_strength(aspect_ratio, x0, k_tail, location):
    """The residue ``r = 2 A W(s*) / (2 + K)`` of Eq. 13 at its pole, from a checked geometry."""
    wing = finite_wing_factor(x0 + location, aspect_ratio)
    return float(2.0 * aspect_ratio * wing / (2.0 + k_tail))


def tail_downwash_singularity(aspect_ratio, tail_arm, x0=SHED_VORTEX_X0):
    """Return where and how strongly Eq. 13 is singular: its pole ``r / (s - s*)``.

    The shed vortex of Eq. 3, convected at the full airspeed, passes the tail
    point when ``X = 1 + x0 + s - l_t/(c/2) = 0``. There the downwash of
    Eq. 6 / Eq. 13 changes sign through infinity as a simple pole,

    .. math:: \\frac{\\Delta\\epsilon}{(d\\epsilon/d\\alpha)_\\infty} \\approx
       \\frac{r}{s - s^*}, \\quad s^* = \\frac{l_t}{c/2} - 1 - x_0,\\quad
       r = \\frac{2 A\\, W(s^*)}{2 + K},

    where ``W(s) = (1 + R)/(R + sqrt(1 + A^2/(x0 + s)^2))`` is the wing
    factor of Eq. 13 and ``K = sqrt((A/(l_t/c))^2 + 4)``. In Eq. 16 this is
    the term ``-f/(l_t/c - 1 - s/2) = 2f/(s - s*)``, so ``f = r/2``.

    Parameters
    ----------
    aspect_ratio : float
        Wing aspect ratio (> 0).
    tail_arm : float
        ``l_t / (c_w/2)``: wing quarter-chord to tail quarter-chord in wing
        half-chords (> 0).
    x0 : float, optional
        Initial shed-vortex distance in wing half-chords (default 1).

    Returns
    -------
    Singularity
        ``.location`` and ``.strength``: ``s*`` and ``r``, both in wing
        half-chords (Eq. 13 is dimensionless).

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``tail_arm <= 1 + x0``: the shed vortex then starts at or behind
        the tail point and Eq. 13 has no singularity at ``s > 0``; or an
        argument is out of its range (aspect ratio in ``[1e-3, 1e3]``,
        ``x0`` in ``[1e-6, 1e3]``, ``tail_arm`` at most ``1e4``).

    See Also
    --------
    tail_downwash_indicial : Eq. 13 itself.
    tail_downwash_kernel : Eq. 13 as its smooth part plus this pole.
    unsteady_ss.fit_wing_tail_constants : ``f`` of Eq. 16 is ``r / 2``.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> pole = us.tail_downwash_singularity(aspect_ratio=6.0, tail_arm=7.29)
    >>> pole.location, round(pole.strength, 4)
    (5.29, 2.4804)
    """
    aspect_ratio, tail_arm, x0, k_tail, location = pole_geometry(aspect_ratio, tail_arm, x0)
    return Singularity(float(location), _pole_strength(aspect_ratio, x0, k_tail, location))


def _downwash_raw(s, aspect_ratio, x0, k_tail, location):
    """Eq. 13 as printed; nan where X = 0."""
    x = s - location  # X = 1 + x0 + s - l_t/(c/2)  (Eq. 13)
    wing = finite_wing_factor(x0 + s, aspect_ratio)  # (1+R)/(R+sqrt(1+A^2/(x0+s)^2))  (Eq. 13)
    with np.errstate(divide="ignore", invalid="ignore"):
        ring = k_tail + np.hypot(aspect_ratio, x) / (0.5 * x)  # {K + sqrt(A^2+X^2)/(X/2)}  (Eq. 13)
    out = wing * ring / (2.0 + k_tail)  # Eq. 13
    return np.where(x == 0.0, np.nan, out)


def _downwash_regular(s, aspect_ratio, x0, k_tail, location, strength):
    """Eq. 13 minus its pole ``strength / (s - location)``, without cancellation.

    With ``X = s - s*``, ``z = x0 + s``, ``q = sqrt(1 + A^2/z^2)`` and the wing
    factor ``W = (1+R)/(R+q)``, the identity

        W (K + 2 sqrt(A^2+X^2)/X) - 2 A W* / X
          = W K + 2 W X / (sqrt(A^2+X^2) + A) + 2 A (W - W*) / X,
        (W - W*) / X = (1+R) A^2 (z + z*) / (z^2 z*^2 (q + q*)(R + q)(R + q*)),

    gives a smooth function with the removable singularity at ``X = 0``
    evaluated exactly.
    """
    big_r = np.hypot(aspect_ratio, 1.0)
    x = s - location
    z = x0 + s
    z_star = x0 + location
    q = np.hypot(1.0, aspect_ratio / z)
    q_star = np.hypot(1.0, aspect_ratio / z_star)
    wing = (1.0 + big_r) / (big_r + q)
    slope = (1.0 + big_r) * aspect_ratio**2 * (z + z_star) / (
        z**2 * z_star**2 * (q + q_star) * (big_r + q) * (big_r + q_star)
    )
    regular = (
        wing * k_tail
        + 2.0 * wing * x / (np.hypot(aspect_ratio, x) + aspect_ratio)
        + 2.0 * aspect_ratio * slope
    )
    return regular / (2.0 + k_tail)


def tail_downwash_indicial(s, aspect_ratio, tail_arm, x0=SHED_VORTEX_X0):
    """Return the indicial downwash at the tail (Eq. 6 / Eq. 13), normalised.

    Downwash angle at the tail after a unit step in wing angle of attack,
    divided by its steady value ``(d eps/d alpha)_inf`` (Eq. 5):

    .. math:: \\frac{\\Delta\\epsilon}{(d\\epsilon/d\\alpha)_\\infty} =
       \\frac{1}{2 + K}\\,\\frac{1 + R}{R + \\sqrt{1 + A^2/(x_0 + s)^2}}
       \\left\\{K + \\frac{\\sqrt{A^2 + X^2}}{X/2}\\right\\},

    ``K = sqrt((A/(l_t/c))^2 + 4)``, ``X = 1 + x0 + s - l_t/(c/2)``; with
    ``x0 = 1`` this is Eq. 13. The vortex ring stretches at the full speed
    ``U`` (no factor 1/2, unlike Eq. 2), as the paper chooses for the
    downwash.

    The function is **singular** where the shed vortex passes the tail
    point, ``s* = l_t/(c/2) - 1 - x0`` (5.29 for the Jones-Fehlner
    example): a simple pole ``r / (s - s*)`` that changes sign through
    infinity (see :func:`tail_downwash_singularity` for ``s*`` and ``r``).
    At exactly ``s = s*`` the value returned is **nan** (the limits from the
    two sides are -inf and +inf). Convolutions with it are principal-value
    integrals: use :func:`tail_downwash_kernel` with
    :func:`unsteady_ss.duhamel`.

    Parameters
    ----------
    s : array_like
        Wing half-chords travelled (Eq. 11), >= 0.
    aspect_ratio : float
        Wing aspect ratio (> 0).
    tail_arm : float
        ``l_t / (c_w/2)``, wing quarter-chord to tail quarter-chord in wing
        half-chords (> 0: the tail lies behind the wing).
    x0 : float, optional
        Initial shed-vortex distance behind the 3/4-chord line in wing
        half-chords (> 0, default 1).

    Returns
    -------
    ndarray
        ``Delta eps / (d eps/d alpha)_inf`` (dimensionless), same shape as
        `s`; nan at the pole; tends to 1.

    Raises
    ------
    TypeError
        If `s` is not real numbers or a scalar is not a real number.
    ValueError
        If `s` is negative or not finite, or a scalar is out of its range
        (as for :func:`tail_downwash_singularity`; here a tail arm of at most
        ``1 + x0``, without a pole at ``s > 0``, is accepted).

    See Also
    --------
    tail_downwash_kernel : the same as a smooth part plus its pole, for Duhamel integrals.
    tail_downwash_singularity : where the pole is and its residue.
    unsteady_ss.WingTailConstants.downwash_model : its approximation, Eq. 16.

    Examples
    --------
    The Jones-Fehlner wing-tail (pole at ``s* = 5.29``):

    >>> import unsteady_ss as us
    >>> us.tail_downwash_indicial([0.0, 2.0, 30.0], aspect_ratio=6.0, tail_arm=7.29).round(4)
    array([-0.055 , -0.2911,  1.01  ])
    """
    s = _times(s)
    aspect_ratio, tail_arm, x0, k_tail, location = pole_geometry(aspect_ratio, tail_arm, x0,
                                                                 pole=False)
    return _downwash_raw(s, aspect_ratio, x0, k_tail, location)


@dataclass(frozen=True)
class SingularIndicial:
    """An indicial function with one simple pole: ``regular(s) + strength/(s - location)``.

    Both Eq. 13 (through :func:`tail_downwash_kernel`) and its approximation
    Eq. 16 (``regular = 1 - g exp(-h s)``, ``strength = 2 f``) have this
    form. :func:`unsteady_ss.duhamel` integrates the pole analytically as a
    principal value.

    Parameters
    ----------
    regular : callable
        The smooth part, ``regular(s) -> ndarray`` of half-chord time ``s``.
    location : float
        Pole location ``s*`` in wing half-chords.
    strength : float
        Residue ``r`` of the pole (in the units of the function times
        half-chords).

    Raises
    ------
    TypeError
        If `regular` is not callable, or `location` or `strength` is not a
        real number.
    ValueError
        If `location` or `strength` is not finite.

    See Also
    --------
    tail_downwash_kernel : Eq. 13 in this form.
    unsteady_ss.WingTailConstants.downwash_model : Eq. 16 in this form.
    unsteady_ss.duhamel : integrates the pole as a principal value.

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> kernel = us.SingularIndicial(np.ones_like, location=2.0, strength=0.5)
    >>> kernel([0.0, 1.0, 3.0])
    array([0.75, 0.5 , 1.5 ])
    """

    regular: Callable[[np.ndarray], np.ndarray]
    location: float
    strength: float

    def __post_init__(self):
        as_instance(self.regular, "regular", Callable, "callable")
        object.__setattr__(self, "location", as_finite_scalar(self.location, "location"))
        object.__setattr__(self, "strength", as_finite_scalar(self.strength, "strength"))

    @property
    def singularity(self):
        """The pole as a :class:`Singularity`."""
        return Singularity(self.location, self.strength)

    @property
    def final_value(self):
        """``lim s->inf``: the regular part's final value (the pole decays)."""
        return float(np.asarray(self.regular(np.array([1e12]))).ravel()[0])

    def pole_part(self, s):
        """Return the pole part ``strength / (s - location)``; nan at the pole.

        Parameters
        ----------
        s : array_like
            Wing half-chords travelled (Eq. 11), >= 0.

        Returns
        -------
        ndarray
            Same shape as `s`.

        Raises
        ------
        TypeError
            If `s` is not real numbers.
        ValueError
            If `s` is negative or not finite.

        See Also
        --------
        SingularIndicial.__call__ : the regular part plus this.

        Examples
        --------
        >>> import numpy as np, unsteady_ss as us
        >>> us.SingularIndicial(np.ones_like, 2.0, 0.5).pole_part([1.0, 2.0, 3.0])
        array([-0.5,  nan,  0.5])
        """
        return self._pole_values(_times(s))

    def _pole_values(self, s):
        """:meth:`pole_part` of checked `s`."""
        with np.errstate(divide="ignore", invalid="ignore"):
            out = self.strength / (s - self.location)
        return np.where(s == self.location, np.nan, out)

    def __call__(self, s):
        """Return ``regular(s) + strength / (s - location)`` (nan at the pole).

        Parameters
        ----------
        s : array_like
            Wing half-chords travelled (Eq. 11), >= 0.

        Returns
        -------
        ndarray
            Float, same shape as `s`.

        Raises
        ------
        TypeError
            If `s` is not real numbers.
        ValueError
            If `s` is negative or not finite.

        See Also
        --------
        SingularIndicial.pole_part : the pole part alone.

        Examples
        --------
        Eq. 13 of the Jones-Fehlner example, from its kernel:

        >>> import unsteady_ss as us
        >>> kernel = us.tail_downwash_kernel(aspect_ratio=6.0, tail_arm=7.29)
        >>> kernel([0.0, 2.0, 30.0]).round(4)
        array([-0.055 , -0.2911,  1.01  ])
        """
        s = _times(s)
        return np.asarray(self.regular(s), dtype=float) + self._pole_values(s)


def tail_downwash_kernel(aspect_ratio, tail_arm, x0=SHED_VORTEX_X0):
    """Return Eq. 13 as a :class:`SingularIndicial` (smooth part plus its pole).

    The smooth part is evaluated without cancellation, including at the
    pole, so that the Duhamel integral (Eq. 9) can treat the pole exactly as
    a principal value.

    Parameters
    ----------
    aspect_ratio, tail_arm, x0 : float
        As for :func:`tail_downwash_indicial`.

    Returns
    -------
    SingularIndicial
        Calling it equals :func:`tail_downwash_indicial` (to rounding).

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        As for :func:`tail_downwash_singularity` (the tail arm must exceed
        ``1 + x0``).

    See Also
    --------
    tail_downwash_indicial : Eq. 13 evaluated directly.
    unsteady_ss.duhamel : its convolution with an alpha history (Eq. 9).
    unsteady_ss.WingTailGeometry.downwash : the same for a geometry.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> kernel = us.tail_downwash_kernel(aspect_ratio=6.0, tail_arm=7.29)
    >>> kernel.location, round(kernel.strength, 4), round(kernel.final_value, 9)
    (5.29, 2.4804, 1.0)
    """
    trusted, location, strength = downwash_parts(aspect_ratio, tail_arm, x0)

    def regular(s):
        return trusted(_times(s))

    return SingularIndicial(regular, location, strength)


def downwash_parts(aspect_ratio, tail_arm, x0):
    """Eq. 13 of a checked geometry: ``(regular, location, strength)``.

    ``regular(s)`` is the smooth part of :func:`tail_downwash_kernel`
    without its check of ``s`` (a float or an array of floats >= 0), for
    the integrands of this layer's quadratures, which call it once per
    node.
    """
    aspect_ratio, tail_arm, x0, k_tail, location = pole_geometry(aspect_ratio, tail_arm, x0)
    strength = _pole_strength(aspect_ratio, x0, k_tail, location)
    regular = functools.partial(_downwash_regular, aspect_ratio=aspect_ratio, x0=x0,
                                k_tail=k_tail, location=location, strength=strength)
    return regular, location, strength


def tail_lift_indicial(s, tail_aspect_ratio, chord_ratio, x0=SHED_VORTEX_X0, wake_speed_ratio=WAKE_SPEED_RATIO):
    """Return the indicial lift of the horizontal tail (Eq. 7 / Eq. 14), normalised.

    Lift of the tail after a unit step in its effective angle of attack
    ``alpha - eps``, divided by ``(C_La)_inf,t``:

    .. math:: \\frac{\\Delta C_{Lt}}{(C_{L\\alpha})_{\\infty,t}} =
       \\frac{1 + R_t}{R_t + \\sqrt{1 + A_t^2/(x_0 + k\\, s\\, c_w/c_t)^2}},
       \\quad R_t = \\sqrt{A_t^2 + 1},

    the construction of Eq. 2 applied to the tail in tail half-chords
    (``s c_w/c_t`` tail half-chords have passed after ``s`` wing
    half-chords).

    The reading of the shed vortex's speed is uncertain (see
    ``EQUATIONS.md``): the printed Eq. 7 and Eq. 14 show ``k = 1`` (shed
    vortex at ``U``), the default here; the same construction as the wing's
    Eq. 2 has ``k = 1/2``. Both are available through `wake_speed_ratio`.

    Parameters
    ----------
    s : array_like
        Wing half-chords travelled (Eq. 11), >= 0.
    tail_aspect_ratio : float
        Tail aspect ratio ``A_t`` (> 0).
    chord_ratio : float
        ``c_w / c_t`` (> 0).
    x0 : float, optional
        Initial shed-vortex distance in **tail** half-chords (> 0, default 1
        as the paper assumes).
    wake_speed_ratio : float, optional
        ``k``: speed of the tail's shed vortex as a fraction of ``U``
        (> 0). 1.0 is the printed Eq. 14 (default); 0.5 is the Eq. 2 reading.

    Returns
    -------
    ndarray
        ``Delta C_Lt / (C_La)_inf,t`` (dimensionless), same shape as `s`;
        tends to 1.

    Raises
    ------
    TypeError
        If `s` is not real numbers or a scalar is not a real number.
    ValueError
        If `s` is negative or not finite, or a scalar is not finite and > 0.

    See Also
    --------
    unsteady_ss.WingTailGeometry.tail_lift : the same for a geometry.
    unsteady_ss.WingTailConstants.tail_lift_model : its approximation, Eq. 15.
    wing_lift_indicial : the construction for the wing (Eq. 2).

    Examples
    --------
    The Jones-Fehlner tail (``A_t = 3``, ``c_w/c_t = 2``):

    >>> import unsteady_ss as us
    >>> us.tail_lift_indicial([0.0, 5.0, 50.0], tail_aspect_ratio=3.0, chord_ratio=2.0).round(4)
    array([0.6581, 0.9913, 0.9999])
    """
    scalars = {"tail_aspect_ratio": tail_aspect_ratio, "chord_ratio": chord_ratio, "x0": x0,
               "wake_speed_ratio": wake_speed_ratio}  # each > 0, as WingTailGeometry's
    return tail_lift_values(_times(s), *(as_positive_scalar(v, n) for n, v in scalars.items()))


def tail_lift_values(s, tail_aspect_ratio, chord_ratio, x0, wake_speed_ratio):
    """:func:`tail_lift_indicial` of checked arguments (the layer's kernel).

    Parameters
    ----------
    s : ndarray
        Wing half-chords travelled, finite and >= 0.
    tail_aspect_ratio, chord_ratio, x0, wake_speed_ratio : float
        Finite and > 0.

    Returns
    -------
    ndarray
    """
    with np.errstate(over="ignore"):  # z -> inf (a huge s c_w/c_t): the factor -> 1, correctly
        z = x0 + wake_speed_ratio * s * chord_ratio
    return finite_wing_factor(z, tail_aspect_ratio)  # Eq. 7, Eq. 14


def kernel_values(function, x, name, *, complex_hint="", pole_hint=""):
    """``function(x)`` checked as the values of a real kernel of half-chord time.

    The one check of the values of an indicial function (or of its
    derivative) before a Duhamel integral uses them: a user's in
    :func:`unsteady_ss.duhamel`, a finite wing's in the gust function of
    :func:`unsteady_ss.finite_wing_kussner`.

    Parameters
    ----------
    function : callable
        ``s -> values``.
    x : ndarray
        Where to evaluate it [half-chords].
    name : str
        The argument's name, for the messages.
    complex_hint, pole_hint : str
        Appended to the message for complex and for non-finite values.

    Returns
    -------
    ndarray
        Float values of the shape of `x`.

    Raises
    ------
    TypeError
        For complex values (a transfer function of ``p``, not of ``s``).
    ValueError
        For values of another shape than `x`, or not finite.
    """
    out = np.asarray(function(x))
    if out.dtype.kind not in "biuf":  # complex: a transfer function of p, not of s
        raise TypeError(f"{name} must return real numbers (a function of half-chord time); "
                        f"got dtype {out.dtype}{complex_hint}")
    out = out.astype(float)
    if out.shape != x.shape:
        raise ValueError(f"{name} must return an array of the shape of its argument {x.shape}; "
                         f"got {out.shape}")
    if not np.all(np.isfinite(out)):
        bad = float(x[~np.isfinite(out)].ravel()[0])
        raise ValueError(f"{name} must return finite values; got a non-finite value at s = "
                         f"{bad!r}{pole_hint}")
    return out
