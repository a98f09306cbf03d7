"""Longitudinal aerodynamic data: the component derivatives of Eq. 22-24, and published totals.

The models of Eq. 18-28 keep the wing and the tail apart: the wing's lift
slope, the tail's and the downwash gradient enter the lag states of the
unsteady model, and the rest of the airplane's moment is a wing-body
``C_m_alpha``. Published data give *totals* instead (Nelson 1998, App. B:
``C_La``, ``C_ma``, ``C_ma_dot``, ``C_Lq``, ``C_mq``, ...).
:meth:`LongitudinalDerivatives.from_totals` splits totals into components by
the rule below, and :meth:`LongitudinalDerivatives.totals` gives the totals
of a set of components (the quasi-steady model's), so that either can be
checked against the other.

The split (each step recorded as the source of the value it makes)
-------------------------------------------------------------------
With ``tau = S_t/S``, the tail volume ``V_H = l_t S_t/(c S)`` and the
airframe's aspect ratios ``A`` (wing) and ``A_t`` (tail):

(T1) tail lift slope ``a_t``: given, else Helmbold's lifting-surface slope
     ``a_t = 2 pi A_t / (2 + sqrt(A_t^2 + 4))`` (Helmbold 1942; DATCOM
     4.1.3.2 with no sweep and the section slope 2 pi);
(T2) downwash gradient ``d eps/d alpha``: given; else, from a given
     ``C_m_alphadot``, the downwash-lag rule of the alpha-dot model,
     ``C_m_alphadot = -2 V_H a_t (l_t/c) d eps/d alpha``
     (:func:`~unsteady_ss.alpha_dot_derivatives`); else the lifting-line
     value of an elliptic wing, ``d eps/d alpha = 2 a_w / (pi A)``
     (Nelson 1998, Eq. 2.30), solved together with (T3);
(T3) wing lift slope ``a_w = C_La - tau a_t (1 - d eps/d alpha)``: the
     airplane's quasi-steady lift slope less the tail's share;
(T4) wing-body ``C_m_alpha = C_ma + V_H a_t (1 - d eps/d alpha)``: the total
     less the tail's share ``-V_H a_t (1 - d eps/d alpha)`` (Eq. 24);
(T5) ``C_zq = -C_Lq``, ``C_zde = -C_Lde``, ``C_mde``, and ``C_mq`` as given:
     Eq. 24's ``C_mq`` is the whole pitch damping (the model's tail lift
     follows ``alpha - eps`` only); ``C_xu = -C_Du``, ``C_zu = -C_Lu``;
     ``C_x_alpha`` given, or ``C_L0 - C_Da`` (Nelson's ``X_w``).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

from .._record import Record
from .._validation import as_finite_scalar, as_instance
from ._airframe import Airframe, checked_sources, recorded_source
from ._ranges import check_fields, check_text, plausible, replaced_fields

__all__ = ["LONGITUDINAL_FIELDS", "LongitudinalDerivatives", "LongitudinalTotals", "TailShare",
           "tail_shares"]

#: The numeric fields of :class:`LongitudinalDerivatives`, in order.
LONGITUDINAL_FIELDS = ("wing_lift_slope", "tail_lift_slope", "downwash_gradient", "cx_alpha",
                       "cm_q", "cz_delta_e", "cm_delta_e", "cx_u", "cz_u", "cm_u", "cm_alpha",
                       "cz_q", "lift_coefficient", "drag_coefficient", "thrust_speed_exponent")

#: The published totals each split component comes from (T1-T5), named in
#: the message when a component leaves its plausible range.
_SPLIT_FROM = {"wing_lift_slope": "cl_alpha and the tail's share", "cm_alpha": "cm_alpha and "
               "the tail's share", "cx_alpha": "cx_alpha, or lift_coefficient - cd_alpha",
               "cz_q": "cl_q", "cz_delta_e": "cl_delta_e", "cx_u": "cd_u", "cz_u": "cl_u"}


class LongitudinalTotals(Record):
    """Total longitudinal derivatives of the airplane, as published (per radian).

    The quasi-steady model's totals are those of its components
    (:meth:`LongitudinalDerivatives.totals`); :meth:`LongitudinalDerivatives.from_totals`
    goes the other way.

    Attributes
    ----------
    cl_alpha, cm_alpha : float
        ``C_La``, ``C_ma`` [1/rad].
    cm_q, cl_q : float
        ``C_mq``, ``C_Lq`` per ``q c/(2U)``.
    cl_delta_e, cm_delta_e : float
        ``C_Lde``, ``C_mde`` [1/rad].
    cx_alpha : float
        ``C_xa`` [1/rad] (``C_L0 - C_Da``).
    cm_alpha_dot : float
        ``C_m_alphadot`` per ``alpha' c/(2U)`` of the downwash lag (the
        alpha-dot model's; 0 for the paper's quasi-steady model).
    cd_u, cl_u, cm_u : float
        Speed derivatives per ``u/U``.
    lift_coefficient, drag_coefficient, thrust_speed_exponent : float
        Trim ``C_L0``, ``C_D0`` and the thrust's ``n`` (``T ~ U^n``).

    See Also
    --------
    LongitudinalDerivatives.totals : the totals of a set of components.
    LongitudinalDerivatives.from_totals : components from published totals.

    Examples
    --------
    The complete Navion's components give back Nelson's (1998) App. B totals:

    >>> import unsteady_ss as us
    >>> ac = us.navion("complete")
    >>> totals = ac.longitudinal.totals(ac.airframe)
    >>> round(totals.cl_alpha, 3), round(totals.cm_alpha, 3), totals.cm_q
    (4.44, -0.683, -9.96)
    """

    cl_alpha: float
    cm_alpha: float
    cm_q: float
    cl_q: float
    cl_delta_e: float
    cm_delta_e: float
    cx_alpha: float
    cm_alpha_dot: float
    cd_u: float
    cl_u: float
    cm_u: float
    lift_coefficient: float
    drag_coefficient: float
    thrust_speed_exponent: float


class TailShare(Record):
    """The horizontal tail's quasi-steady shares of the airplane's lift and moment slopes.

    What :meth:`LongitudinalDerivatives.tail_share` returns: the tail's part
    of the totals (Eq. 23-24 with every indicial function at its final
    value; steps (T3) and (T4) of the split).

    Attributes
    ----------
    cl_alpha : float
        ``(S_t/S) a_t (1 - d eps/d alpha)`` [1/rad], of ``C_La``.
    cm_alpha : float
        ``-V_H a_t (1 - d eps/d alpha)`` [1/rad], of ``C_ma``.

    See Also
    --------
    LongitudinalDerivatives.totals : the totals these shares are part of.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> ac = us.navion()
    >>> share = ac.longitudinal.tail_share(ac.airframe)
    >>> round(share.cl_alpha, 4), round(share.cm_alpha, 4)
    (0.4987, -1.3999)
    """

    cl_alpha: float
    cm_alpha: float


def tail_shares(data, frame):
    """The :class:`TailShare` of the derivatives `data` on the airframe `frame` (checked)."""
    ratio, lag = frame.tail_area / frame.wing_area, 1.0 - data.downwash_gradient
    return TailShare(ratio * data.tail_lift_slope * lag,
                     -frame.tail_volume * data.tail_lift_slope * lag)


@dataclass(frozen=True)
class LongitudinalDerivatives:
    """The longitudinal aerodynamic data of Eq. 22-24 (per radian; rates per ``c/(2U)``).

    Components as the models use them: wing and tail lift slopes, the
    downwash gradient and the rest of the airplane. Checked once, when made.

    Parameters
    ----------
    wing_lift_slope : float
        ``(C_La)_inf`` of the wing [1/rad], on the wing area (the final
        value of its indicial lift, Eq. 12).
    tail_lift_slope : float
        ``(C_La)_inf,t`` [1/rad], on the tail area.
    downwash_gradient : float
        ``(d eps/d alpha)_inf`` at the tail, in [0, 1).
    cx_alpha : float
        ``C_xa`` (Eq. 22) [1/rad].
    cm_q : float
        ``C_mq`` per ``q c/(2U)`` (Eq. 24).
    cz_delta_e, cm_delta_e : float
        ``C_zde``, ``C_mde`` [1/rad] (Eq. 23-24).
    cx_u, cz_u, cm_u : float, optional
        Speed derivatives per ``u/U`` (not in the paper; default 0).
    cm_alpha : float, optional
        Wing-body ``C_ma`` [1/rad] besides the tail's (default 0).
    cz_q : float, optional
        ``C_zq`` per ``q c/(2U)`` (default 0).
    lift_coefficient : float, optional
        Trim lift coefficient ``C_L0`` of the complete small-perturbation
        equations (default 0: the paper's Eq. 18-24). Nonzero, it must be
        the level-flight ``m g/(q S)`` to 5 % (checked by
        :class:`~unsteady_ss.Aircraft`); it adds ``-2 C_L0`` to ``C_zu``.
    drag_coefficient : float, optional
        Trim drag coefficient ``C_D0`` (default 0), balanced by the thrust:
        it adds ``-C_D0`` to ``C_za`` and ``(thrust_speed_exponent - 2)
        C_D0`` to ``C_xu``.
    thrust_speed_exponent : float, optional
        ``n`` of a thrust ``T ~ U^n`` (default 0: constant thrust; -1:
        constant power).
    sources : tuple of (str, str), optional
        ``(field, source)`` pairs documenting where each value came from.

    See Also
    --------
    LongitudinalDerivatives.from_totals : components from published totals.
    unsteady_ss.Aircraft

    Examples
    --------
    >>> import unsteady_ss as us
    >>> data = us.navion("complete").longitudinal
    >>> totals = data.totals(us.navion("complete").airframe)
    >>> round(totals.cl_alpha, 3), round(totals.cm_alpha, 3)
    (4.44, -0.683)
    """

    wing_lift_slope: float
    tail_lift_slope: float
    downwash_gradient: float
    cx_alpha: float
    cm_q: float
    cz_delta_e: float
    cm_delta_e: float
    cx_u: float = 0.0
    cz_u: float = 0.0
    cm_u: float = 0.0
    cm_alpha: float = 0.0
    cz_q: float = 0.0
    lift_coefficient: float = 0.0
    drag_coefficient: float = 0.0
    thrust_speed_exponent: float = 0.0
    sources: tuple = field(default=(), compare=False, repr=False)

    def __post_init__(self):
        check_fields(self, LONGITUDINAL_FIELDS)
        object.__setattr__(self, "sources", checked_sources(
            self.sources, LONGITUDINAL_FIELDS, "LongitudinalDerivatives"))

    def replace(self, **changes):
        """Return a copy with some fields changed (checked again).

        Parameters
        ----------
        **changes
            Field names and their new values.

        Returns
        -------
        LongitudinalDerivatives

        Raises
        ------
        TypeError
            For a name that is no field.
        ValueError
            For a value outside its plausible range.

        See Also
        --------
        unsteady_ss.Aircraft.replace : change a field of any part of an aircraft.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> us.navion().longitudinal.replace(cm_q=-20.0).cm_q
        -20.0
        """
        return replaced_fields(self, changes, LONGITUDINAL_FIELDS)  # the changed checked

    def source(self, key):
        """Return where the value of the field `key` came from ('' if not recorded).

        Parameters
        ----------
        key : str
            A field of :class:`LongitudinalDerivatives`.

        Returns
        -------
        str

        Raises
        ------
        ValueError
            If `key` is no field of :class:`LongitudinalDerivatives`.

        See Also
        --------
        unsteady_ss.Aircraft.source : the source of a field of any part.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> us.navion().longitudinal.source("cm_q")[:22]
        'WQ Table 1, true C_mq '
        """
        return recorded_source(self.sources, key, LONGITUDINAL_FIELDS, "LongitudinalDerivatives")

    def tail_share(self, airframe):
        """Return the tail's quasi-steady shares of ``C_La`` and ``C_ma`` on `airframe`.

        Parameters
        ----------
        airframe : Airframe
            Its tail area, wing area and tail volume ``V_H``.

        Returns
        -------
        TailShare
            ``cl_alpha = (S_t/S) a_t (1 - d eps/d alpha)`` and ``cm_alpha =
            -V_H a_t (1 - d eps/d alpha)`` [1/rad].

        Raises
        ------
        TypeError
            If `airframe` is not an :class:`Airframe`.

        See Also
        --------
        totals : the airplane's totals, these shares included.
        unsteady_ss.airplane_lift_slope : wing and tail lift slope.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> ac = us.navion()
        >>> round(ac.longitudinal.tail_share(ac.airframe).cl_alpha, 4)
        0.4987
        """
        return tail_shares(self, as_instance(airframe, "airframe", Airframe))

    def totals(self, airframe):
        """Return the airplane's total derivatives that these components make.

        Those of the quasi-steady model (Eq. 22-24 with every indicial
        function at its final value), with ``C_m_alphadot`` of the alpha-dot
        model's downwash lag.

        Parameters
        ----------
        airframe : Airframe
            Its areas, chord and tail arm (the tail's shares and ``V_H``).

        Returns
        -------
        LongitudinalTotals

        Raises
        ------
        TypeError
            If `airframe` is not an :class:`Airframe`.

        See Also
        --------
        from_totals : the inverse.
        tail_share : the tail's part of ``C_La`` and ``C_ma``.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> ac = us.navion()
        >>> totals = ac.longitudinal.totals(ac.airframe)
        >>> round(totals.cl_alpha, 4), round(totals.cm_alpha_dot, 3)
        (4.7987, -6.43)
        """
        share = tail_shares(self, as_instance(airframe, "airframe", Airframe))
        alpha_dot = -2.0 * airframe.tail_volume * self.tail_lift_slope \
            * self.downwash_gradient * airframe.tail_arm / airframe.wing_chord  # (T2)
        return LongitudinalTotals(
            cl_alpha=self.wing_lift_slope + share.cl_alpha,
            cm_alpha=self.cm_alpha + share.cm_alpha,
            cm_q=self.cm_q, cl_q=-self.cz_q, cl_delta_e=-self.cz_delta_e,
            cm_delta_e=self.cm_delta_e, cx_alpha=self.cx_alpha, cm_alpha_dot=alpha_dot,
            cd_u=0.0 - self.cx_u, cl_u=0.0 - self.cz_u, cm_u=self.cm_u,
            lift_coefficient=self.lift_coefficient, drag_coefficient=self.drag_coefficient,
            thrust_speed_exponent=self.thrust_speed_exponent)

    @classmethod
    def from_totals(cls, airframe, *, cl_alpha, cm_alpha, cm_q, cl_delta_e, cm_delta_e,
                    cx_alpha=None, cd_alpha=None, cl_q=0.0, cm_alpha_dot=None, cd_u=0.0,
                    cl_u=0.0, cm_u=0.0, lift_coefficient=0.0, drag_coefficient=0.0,
                    thrust_speed_exponent=0.0, tail_lift_slope=None, downwash_gradient=None,
                    source=""):
        """Split published total derivatives into the components of Eq. 22-24.

        By the rule (T1)-(T5) of the module notes; each derived value's
        source says how it was made.

        Parameters
        ----------
        airframe : Airframe
            Its areas, chord, tail arm and aspect ratios enter the split.
        cl_alpha, cm_alpha : float
            Total ``C_La``, ``C_ma`` [1/rad].
        cm_q : float
            ``C_mq`` per ``q c/(2U)``.
        cl_delta_e, cm_delta_e : float
            ``C_Lde``, ``C_mde`` [1/rad].
        cx_alpha : float, optional
            ``C_xa`` [1/rad]; or give `cd_alpha` (then ``C_xa = C_L0 - C_Da``).
        cd_alpha : float, optional
            ``C_Da`` [1/rad], instead of `cx_alpha`.
        cl_q : float, optional
            ``C_Lq`` per ``q c/(2U)`` (default 0).
        cm_alpha_dot : float, optional
            ``C_m_alphadot`` per ``alpha' c/(2U)``: gives the downwash
            gradient by (T2) when `downwash_gradient` is not given. The
            model's ``C_m_alphadot`` is the downwash lag's (T2): given with a
            `downwash_gradient` it is not used, and one the gradient does
            not reproduce is warned of (UserWarning) and noted in the source.
        cd_u, cl_u, cm_u : float, optional
            Speed derivatives per ``u/U`` (default 0).
        lift_coefficient, drag_coefficient, thrust_speed_exponent : float, optional
            Trim ``C_L0``, ``C_D0``, thrust exponent (default 0).
        tail_lift_slope : float, optional
            ``a_t`` [1/rad] if known (else Helmbold's, T1).
        downwash_gradient : float, optional
            ``d eps/d alpha`` if known (else T2).
        source : str, optional
            Where the totals come from; prefixed to every derived source.

        Returns
        -------
        LongitudinalDerivatives

        Raises
        ------
        ValueError
            If both or neither of `cx_alpha` and `cd_alpha` are given, or the
            split gives a component no aircraft has (e.g. a wing lift slope
            <= 0 because the tail's share exceeds `cl_alpha`).

        See Also
        --------
        totals : the inverse; unsteady_ss.alpha_dot_derivatives

        Examples
        --------
        Nelson's (1998) App. B Navion, with the tail slope and downwash of
        his Example 2.2:

        >>> import unsteady_ss as us
        >>> frame = us.navion("complete").airframe
        >>> data = us.LongitudinalDerivatives.from_totals(
        ...     frame, cl_alpha=4.44, cm_alpha=-0.683, cm_q=-9.96, cl_q=3.8,
        ...     cl_delta_e=0.355, cm_delta_e=-0.923, cd_alpha=0.33, lift_coefficient=0.41,
        ...     drag_coefficient=0.05, tail_lift_slope=3.91, downwash_gradient=0.45)
        >>> round(data.wing_lift_slope, 4), round(data.cm_alpha, 4)
        (3.9374, 0.7277)
        """
        as_instance(airframe, "airframe", Airframe)
        if (cx_alpha is None) == (cd_alpha is None):
            raise ValueError("give exactly one of cx_alpha and cd_alpha; got "
                             + ("both" if cx_alpha is not None else "neither"))
        required = (("cl_alpha", cl_alpha), ("cm_alpha", cm_alpha), ("cm_q", cm_q),
                    ("cl_delta_e", cl_delta_e), ("cm_delta_e", cm_delta_e), ("cl_q", cl_q),
                    ("cd_u", cd_u), ("cl_u", cl_u), ("cm_u", cm_u),
                    ("lift_coefficient", lift_coefficient),
                    ("drag_coefficient", drag_coefficient),
                    ("thrust_speed_exponent", thrust_speed_exponent))
        optional = (("cx_alpha", cx_alpha), ("cd_alpha", cd_alpha),
                    ("cm_alpha_dot", cm_alpha_dot), ("tail_lift_slope", tail_lift_slope),
                    ("downwash_gradient", downwash_gradient))
        given = {k: as_finite_scalar(v, k) for k, v in required}
        given.update({k: as_finite_scalar(v, k) for k, v in optional if v is not None})
        for key in ("tail_lift_slope", "downwash_gradient"):  # components given as they are
            if key in given:
                plausible(given[key], key)
        check_text(source, "source")
        values, notes = _split(airframe, given)
        for key, origin in _SPLIT_FROM.items():
            plausible(values[key], key, f"{key} (split from {origin})")
        prefix = f"{source}; " if source else ""
        return cls(**values, sources=tuple((k, prefix + v) for k, v in notes.items()))


def helmbold_lift_slope(aspect_ratio):
    """Lift slope [1/rad] of an unswept lifting surface (Helmbold 1942): (T1)."""
    return 2.0 * math.pi * aspect_ratio / (2.0 + math.sqrt(aspect_ratio**2 + 4.0))  # (T1)


def _unused_alpha_dot(given, lag, notes):
    """Note (and warn of) a given ``C_m_alphadot`` the given downwash gradient does not make (T2).

    `lag` is ``V_H a_t l_t / c``: the model's ``C_m_alphadot = -2 lag d eps/d alpha``.
    """
    given_value, model = given["cm_alpha_dot"], -2.0 * lag * given["downwash_gradient"]  # (T2)
    text = (f"C_m_alphadot = {given_value:.6g} given, not used: the model's is the downwash "
            f"lag's (T2), -2 V_H a_t (l_t/c) d eps/d alpha = {model:.6g}")
    notes["downwash_gradient"] = f"given; {text}"
    if not math.isclose(given_value, model, rel_tol=1e-6, abs_tol=1e-12):
        warnings.warn(f"{text} (give cm_alpha_dot without downwash_gradient to take the "
                      "gradient from it)", UserWarning, stacklevel=4)


def _split(frame, given):
    """Component values and their sources from checked totals `given` (T1-T5)."""
    tau, volume = frame.tail_area / frame.wing_area, frame.tail_volume
    notes = {}
    a_t = given.get("tail_lift_slope")
    if a_t is None:
        a_t = helmbold_lift_slope(frame.tail_aspect_ratio)  # (T1)
        notes["tail_lift_slope"] = (f"split from totals (T1): Helmbold's slope of the tail's "
                                    f"aspect ratio {frame.tail_aspect_ratio:.4g}")
    cl_alpha = given["cl_alpha"]
    eps, eps_from = given.get("downwash_gradient"), "downwash_gradient"
    if eps is None and "cm_alpha_dot" in given:  # (T2), the downwash-lag rule
        eps = -given["cm_alpha_dot"] / (2.0 * volume * a_t * frame.tail_arm / frame.wing_chord)
        notes["downwash_gradient"] = (f"split from totals (T2): C_m_alphadot = "
                                      f"{given['cm_alpha_dot']:.6g} = -2 V_H a_t (l_t/c) "
                                      "d eps/d alpha")
        eps_from = "cm_alpha_dot (or give downwash_gradient)"
    if eps is None:  # (T2)-(T3) together: eps = 2 a_w/(pi A)
        k = 2.0 / (math.pi * frame.wing_aspect_ratio)
        a_w = (cl_alpha - tau * a_t) / (1.0 - tau * a_t * k)
        eps = k * a_w
        eps_from = "cl_alpha and tail_lift_slope (or give downwash_gradient)"
        notes["downwash_gradient"] = ("split from totals (T2): lifting line, d eps/d alpha = "
                                      "2 a_w/(pi A)")
    if "cm_alpha_dot" in given and "downwash_gradient" in given:
        _unused_alpha_dot(given, volume * a_t * frame.tail_arm / frame.wing_chord, notes)
    share = tau * a_t * (1.0 - eps)
    notes["wing_lift_slope"] = (f"split from totals (T3): C_La = {cl_alpha:.6g} less the "
                                f"quasi-steady tail share (S_t/S) a_t (1 - d eps/d alpha) = "
                                f"{share:.6g}")
    moment = volume * a_t * (1.0 - eps)
    notes["cm_alpha"] = (f"split from totals (T4): C_ma = {given['cm_alpha']:.6g} less the "
                         f"quasi-steady tail share -V_H a_t (1 - d eps/d alpha) = {-moment:.6g}")
    cx_alpha = given.get("cx_alpha")
    if cx_alpha is None:
        cx_alpha = given.get("lift_coefficient", 0.0) - given["cd_alpha"]  # (T5)
        notes["cx_alpha"] = "split from totals (T5): C_xa = C_L0 - C_Da"
    values = {
        "wing_lift_slope": cl_alpha - share,  # (T3)
        "tail_lift_slope": a_t, "downwash_gradient": eps,
        "cm_alpha": given["cm_alpha"] + moment,  # (T4)
        "cx_alpha": cx_alpha, "cm_q": given["cm_q"],
        "cz_q": -given.get("cl_q", 0.0), "cz_delta_e": -given["cl_delta_e"],  # (T5)
        "cm_delta_e": given["cm_delta_e"], "cx_u": -given.get("cd_u", 0.0),
        "cz_u": -given.get("cl_u", 0.0), "cm_u": given.get("cm_u", 0.0),
        "lift_coefficient": given.get("lift_coefficient", 0.0),
        "drag_coefficient": given.get("drag_coefficient", 0.0),
        "thrust_speed_exponent": given.get("thrust_speed_exponent", 0.0),
    }
    for key in values:
        notes.setdefault(key, "from totals (T5)")
    if not 0.0 <= eps < 1.0:
        raise ValueError(f"the downwash gradient from the totals is {eps!r}, outside [0, 1): "
                         f"check {eps_from}")
    if not values["wing_lift_slope"] > 0.0:
        raise ValueError(f"cl_alpha {cl_alpha!r} less the tail's quasi-steady share {share!r} "
                         f"leaves the wing a lift slope of {values['wing_lift_slope']!r} <= 0: "
                         "cl_alpha is the airplane's total, and the tail's slope or downwash "
                         "may be wrong")
    return values, notes
