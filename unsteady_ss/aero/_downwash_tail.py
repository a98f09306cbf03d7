"""The downwash -> tail-lift chain (Eq. 9-10, 15-17) as named blocks.

One builder for every model that carries a tail behind a wing: the plunge
model of Eq. 17 (:func:`unsteady_ss.plunge_tail_lift_model`) and the
aircraft models (:func:`unsteady_ss.longitudinal_model`) both take their
tail from here, so that they share one realisation and one set of names:

* downwash at the tail, ``eps`` [rad], from the wing's ``alpha``
  (Eq. 9, 16): the exponential lag ``1 - g p/(p + h)`` (state ``eps_lag1``,
  internal signal ``eps_regular``) and the Ei term of the pole
  (states ``ei_1 .. ei_n``, internal signal ``ei``), combined as
  ``eps = (d eps/d alpha)_inf [eps_regular - 2 f ei]`` (Eq. 16-17);
* the tail's angle of attack ``alpha_t = alpha - eps`` (Eq. 10);
* the tail lift ``CL_t`` (on the tail area) with its lag
  ``1 - a p/(p + b)`` (Eq. 15, state ``CL_t_lag1``).

Each element can be quasi-steady instead (a gain at its final value). The
blocks are in half-chord time, or in seconds when a time-scale factor
``2U/c`` is given (Eq. 11). States come in the order ``ei_*``, ``eps_lag1``,
``CL_t_lag1``.
"""

from __future__ import annotations

import control

from .._validation import as_finite_scalar, as_flag
from ..lti import gain_block, summing_block
from ..lti import RationalModel
from ._wing_tail import WingTailConstants

__all__ = ["downwash_blocks", "tail_lift_blocks", "downwash_tail_blocks"]


def _units(units):
    """`units` checked: None or a dict of only ``airspeed`` and ``chord``."""
    if units is None:
        return {}
    if not isinstance(units, dict) or not set(units) <= {"airspeed", "chord"}:
        raise TypeError(f"units must be None or {{'airspeed': U, 'chord': c}}; got {units!r}")
    return units


def _constants(constants):
    """`constants` if it is a WingTailConstants (needed by an unsteady element)."""
    if not isinstance(constants, WingTailConstants):
        raise TypeError(f"constants must be WingTailConstants for the unsteady elements; got "
                        f"{type(constants).__name__}")
    return constants


def _to_statespace(model, input_name, output_name, state_prefix, name, units):
    units = {key: value for key, value in units.items() if value is not None}
    time_base = "seconds" if units else "half_chords"  # units: airspeed and chord, or none
    return model.to_statespace(input_name=input_name, output_name=output_name,
                               state_prefix=state_prefix, name=name, time_base=time_base,
                               **units)


def downwash_blocks(constants, ei_model, downwash_gradient, *, unsteady=True, pole=True,
                    units=None):
    """Blocks from ``alpha`` to the downwash at the tail ``eps`` (Eq. 9, 16-17).

    Parameters
    ----------
    constants : WingTailConstants
        ``f, g, h`` of Eq. 16 (used when `unsteady`).
    ei_model : RationalModel or None
        Rational model of the Ei term (:func:`unsteady_ss.fit_ei_term`);
        needed when `unsteady` and `pole`.
    downwash_gradient : float
        ``(d eps/d alpha)_inf``.
    unsteady : bool
        False: ``eps = (d eps/d alpha)_inf alpha`` (quasi-steady).
    pole : bool
        Keep the Ei term (the pole of Eq. 16). Without it the remaining lag
        ``1 - g e^{-h s}`` was fitted with the pole present: use it to see
        the pole's share, not as a model of its own.
    units : dict, optional
        ``{"airspeed": U, "chord": c}`` for blocks in seconds (Eq. 11);
        None for half-chord time.

    Returns
    -------
    list of control.StateSpace
        Input ``alpha``, output ``eps``.
    """
    units = _units(units)
    downwash_gradient = as_finite_scalar(downwash_gradient, "downwash_gradient")
    unsteady, pole = as_flag(unsteady, "unsteady"), as_flag(pole, "pole")
    if not unsteady:
        return [gain_block(downwash_gradient, "alpha", "eps", "downwash")]
    lag = _to_statespace(_constants(constants).downwash_lag_model(), "alpha", "eps_regular",
                         "eps", "downwash_lag", units)  # Eq. 16: 1 - g p/(p + h)
    if not pole:
        return [lag, gain_block(downwash_gradient, "eps_regular", "eps", "downwash")]
    if ei_model is None:
        raise ValueError("ei_model must be given for the unsteady downwash with its pole")
    if not isinstance(ei_model, RationalModel):  # an ExponentialModel would be taken as E(p)
        raise TypeError(f"ei_model must be the RationalModel of the Ei term (fit_ei_term(...)"
                        f".model); got {type(ei_model).__name__}")
    ei = _to_statespace(ei_model, "alpha", "ei", "ei", "ei_term", units)  # Eq. 17: E(p)
    # eps = (d eps/d alpha)_inf [ (1 - g p/(p+h)) alpha - 2 f E(p) alpha ]   (Eq. 16-17)
    combine = control.ss([], [], [], [[downwash_gradient, -2.0 * constants.f * downwash_gradient]],
                         inputs=["eps_regular", "ei"], outputs=["eps"], name="downwash")
    return [ei, lag, combine]


def tail_lift_blocks(constants, tail_lift_slope, *, unsteady=True, units=None):
    """Blocks from ``alpha`` and ``eps`` to the tail lift ``CL_t`` (Eq. 10, 14-15).

    Parameters
    ----------
    constants : WingTailConstants
        ``a, b`` of Eq. 15 (used when `unsteady`).
    tail_lift_slope : float
        ``(C_La)_inf,t`` [1/rad], on the tail area.
    unsteady : bool
        False: ``CL_t = (C_La)_inf,t alpha_t`` (quasi-steady).
    units : dict, optional
        As for :func:`downwash_blocks`.

    Returns
    -------
    list of control.StateSpace
        Inputs ``alpha`` and ``eps``; output ``CL_t`` (and the internal
        ``alpha_t = alpha - eps``).
    """
    units = _units(units)
    tail_lift_slope = as_finite_scalar(tail_lift_slope, "tail_lift_slope")
    alpha_t = summing_block(["alpha", "-eps"], "alpha_t", "alpha_t")  # Eq. 10: alpha - eps
    if not as_flag(unsteady, "unsteady"):
        return [alpha_t, gain_block(tail_lift_slope, "alpha_t", "CL_t", "tail_lift")]
    tail = _to_statespace(_constants(constants).tail_lift_model().scaled(tail_lift_slope),
                          "alpha_t", "CL_t", "CL_t", "tail_lift", units)  # Eq. 15
    return [alpha_t, tail]


def downwash_tail_blocks(constants, ei_model, tail_lift_slope, downwash_gradient, *,
                         unsteady_downwash=True, downwash_pole=True, unsteady_tail=True,
                         units=None):
    """The whole chain ``alpha -> eps -> alpha_t -> CL_t`` (Eq. 9-10, 15-17).

    Parameters
    ----------
    constants : WingTailConstants
        ``a, b, f, g, h`` of Eq. 15-16.
    ei_model : RationalModel or None
        Rational model of the Ei term.
    tail_lift_slope, downwash_gradient : float
        ``(C_La)_inf,t`` [1/rad] and ``(d eps/d alpha)_inf``.
    unsteady_downwash, downwash_pole, unsteady_tail : bool
        See :func:`downwash_blocks` and :func:`tail_lift_blocks`.
    units : dict, optional
        ``{"airspeed": U, "chord": c}`` for seconds; None for half-chord time.

    Returns
    -------
    list of control.StateSpace
        Input ``alpha``; outputs ``eps`` and ``CL_t``; states ``ei_*``,
        ``eps_lag1``, ``CL_t_lag1`` (those of the unsteady elements).
    """
    return (downwash_blocks(constants, ei_model, downwash_gradient, unsteady=unsteady_downwash,
                            pole=downwash_pole, units=units)
            + tail_lift_blocks(constants, tail_lift_slope, unsteady=unsteady_tail, units=units))
