"""Lateral-directional aerodynamic data: the airplane's total derivatives, as published.

The lateral-directional models (:class:`~unsteady_ss.LateralModel`) take the
airplane's totals as textbooks and data reports print them (Nelson 1998,
App. B; Teper 1969): side force ``C_y``, rolling moment ``C_l`` and yawing
moment ``C_n`` (``l = q S b C_l``, ``n = q S b C_n``; here ``cl_*`` is the
*rolling moment*, not the lift) in stability axes (x along the trim
velocity, y to the right wing, z down), per radian of sideslip ``beta`` and
of control, and per ``p b/(2U)``, ``r b/(2U)`` of the body rates.

Signs
-----
* ``beta`` positive with the relative wind from the right (nose left of the
  flight path: ``v > 0``); ``p`` right wing down; ``r`` nose right;
* ``aileron`` positive with the right aileron's trailing edge down and the
  left one up: it rolls the airplane left, ``cl_delta_a < 0`` (the sign
  under which Nelson 1998, App. B, prints ``C_lda = -0.134``; data with
  the other convention change the signs of ``cl_delta_a``, ``cn_delta_a``
  and ``cy_delta_a`` together);
* ``rudder`` positive with its trailing edge to the left: it yaws the nose
  left, ``cn_delta_r < 0``, with a side force to the right,
  ``cy_delta_r > 0``.

The rigid body's kernel (``lateral_forcing``), shared by the
quasi-steady and the unsteady models: a force ``q A C`` along y with
rolling and yawing arms gives ``beta' = q A C/(m U)`` and ``p'``, ``r'``
from ``I_x p' - I_xz r' = L``, ``I_z r' - I_xz p' = N`` (Etkin & Reid
1996, Ch. 4: the primed derivatives, ``I_xz`` exactly).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._airframe import checked_sources, recorded_source
from ._ranges import check_fields, replaced_fields

__all__ = ["LATERAL_FIELDS", "LateralDerivatives", "lateral_forcing"]

#: The numeric fields of :class:`LateralDerivatives`, in order.
LATERAL_FIELDS = ("cy_beta", "cl_beta", "cn_beta", "cl_p", "cn_p", "cl_r", "cn_r",
                  "cl_delta_a", "cn_delta_a", "cy_delta_r", "cl_delta_r", "cn_delta_r",
                  "cy_p", "cy_r", "cy_delta_a")


@dataclass(frozen=True)
class LateralDerivatives:
    """The lateral-directional derivatives of the airplane (totals; per radian; rates per ``b/(2U)``).

    Stability axes, about level trimmed flight; signs of the module notes
    (:mod:`unsteady_ss.aircraft._lateral`). Checked once, when made.

    Parameters
    ----------
    cy_beta, cl_beta, cn_beta : float
        Side force, rolling and yawing moment per radian of sideslip.
    cl_p, cn_p : float
        Rolling and yawing moment per ``p b/(2U)`` (roll damping ``cl_p < 0``).
    cl_r, cn_r : float
        Per ``r b/(2U)`` (yaw damping ``cn_r < 0``).
    cl_delta_a, cn_delta_a : float
        Per radian of aileron.
    cy_delta_r, cl_delta_r, cn_delta_r : float
        Per radian of rudder.
    cy_p, cy_r : float, optional
        Side force per ``p b/(2U)``, ``r b/(2U)`` (default 0, as most
        published sets).
    cy_delta_a : float, optional
        Side force per radian of aileron (default 0).
    sources : tuple of (str, str), optional
        ``(field, source)`` pairs documenting where each value came from.

    See Also
    --------
    unsteady_ss.LateralModel : the model these derivatives make.
    unsteady_ss.Aircraft : holds them as its ``lateral`` part.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> data = us.navion("complete").lateral
    >>> data.cn_beta, data.cl_p
    (0.071, -0.41)
    >>> data.replace(cn_r=-0.2).cn_r
    -0.2
    """

    cy_beta: float
    cl_beta: float
    cn_beta: float
    cl_p: float
    cn_p: float
    cl_r: float
    cn_r: float
    cl_delta_a: float
    cn_delta_a: float
    cy_delta_r: float
    cl_delta_r: float
    cn_delta_r: float
    cy_p: float = 0.0
    cy_r: float = 0.0
    cy_delta_a: float = 0.0
    sources: tuple = field(default=(), compare=False, repr=False)

    def __post_init__(self):
        check_fields(self, LATERAL_FIELDS)
        object.__setattr__(self, "sources", checked_sources(
            self.sources, LATERAL_FIELDS, "LateralDerivatives"))

    def replace(self, **changes):
        """Return a copy with some fields changed (checked again).

        Parameters
        ----------
        **changes
            Field names and their new values.

        Returns
        -------
        LateralDerivatives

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
        >>> us.navion("complete").lateral.replace(cl_p=-0.5).cl_p
        -0.5
        """
        return replaced_fields(self, changes, LATERAL_FIELDS)  # the changed checked

    def source(self, key):
        """Return where the value of the field `key` came from ('' if not recorded).

        Parameters
        ----------
        key : str
            A field of :class:`LateralDerivatives`.

        Returns
        -------
        str

        Raises
        ------
        ValueError
            If `key` is no field of :class:`LateralDerivatives`.

        See Also
        --------
        unsteady_ss.Aircraft.source : the source of a field of any part.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> us.navion("complete").lateral.source("cn_beta")[:11]
        'N98 App. B,'
        """
        return recorded_source(self.sources, key, LATERAL_FIELDS, "LateralDerivatives")


def lateral_forcing(aircraft, area, arms, coefficients):
    """``(beta', p', r')`` per unit of each column of `coefficients` (a checked aircraft).

    Parameters
    ----------
    aircraft : Aircraft
        With lateral inertias.
    area : float
        The reference area ``A`` [m^2] of the coefficients.
    arms : (float, float)
        The rolling and yawing arms [m] of the moments (the span ``b`` for
        ``C_l``, ``C_n``; ``z_v``, ``-l_v`` for a force at the fin).
    coefficients : array_like, shape (3, k)
        Rows: side force, rolling and yawing moment per unit of each column.

    Returns
    -------
    ndarray, shape (3, k)
        ``beta' = q A C_y/(m U)`` (L1) and the primed ``p'``, ``r'`` (L2).
    """
    frame, cond = aircraft.airframe, aircraft.condition
    scale = cond.dynamic_pressure * area * np.array(
        [1.0 / (frame.mass * cond.airspeed), *arms])  # (L1) over m U; (L2) q A arm
    ixz = frame.product_of_inertia or 0.0
    inertia = np.array([[1.0, 0.0, 0.0], [0.0, frame.roll_inertia, -ixz],
                        [0.0, -ixz, frame.yaw_inertia]])  # (L2) left-hand side
    return np.linalg.solve(inertia, scale[:, None] * np.asarray(coefficients, dtype=float))
