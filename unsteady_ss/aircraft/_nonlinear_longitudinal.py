"""The nonlinear longitudinal aircraft: V, alpha, q, theta, with dynamic pressure, thrust and trim.

The point-mass longitudinal equations in wind axes (Stevens, Lewis &
Johnson, *Aircraft Control and Simulation*, 3rd ed., Wiley 2016, Eq. 2.5-15
restricted to the vertical plane; Etkin & Reid 1996, Ch. 4), states the
airspeed ``V``, the angle of attack ``alpha``, the pitch rate ``q`` and the
pitch attitude ``theta``, flight-path angle ``gamma = theta - alpha``::

    V'     = (T cos(alpha) - D) / m - g sin(gamma)                         (1)
    alpha' = q - (L + T sin(alpha)) / (m V) + g cos(gamma) / V             (2)
    q'     = M / I_y                                                       (3)
    theta' = q                                                             (4)

with the dynamic pressure ``qbar = rho V^2 / 2``, ``L = qbar S C_L``, ``D =
qbar S C_D``, ``M = qbar S c C_m`` and the thrust along the body x-axis
(the stability axis of the reference condition, so that it does not turn
with ``alpha`` in the linear model)::

    T = T_ref (V / U)^n                                                    (5)

``T_ref`` (the input ``thrust``, N) is the thrust at the reference airspeed
``U`` (the aircraft's ``airspeed``) and ``n`` its ``thrust_speed_exponent``
(0: a jet's constant thrust; -1: a propeller's constant power). The
coefficients are polynomials in ``alpha``, ``qhat = q c / (2 V)``, the
elevator ``delta_e`` and ``dV = V/U - 1`` (the names of
:data:`NONLINEAR_COEFFICIENTS`)::

    C_L = CL0 + CL_alpha alpha + CL_alpha2 alpha^2 + CL_q qhat + CL_de delta_e
          + CL_de2 delta_e^2 + CL_u dV                                     (6)
    C_D = CD0 + CD_alpha alpha + ... + CD_u dV   (the same terms)          (7)
    C_m = Cm0 + Cm_alpha alpha + ... + Cm_u dV                             (8)

whose first-order terms are the aircraft's derivatives (its quasi-steady
totals, :meth:`~unsteady_ss.LongitudinalDerivatives.totals`): ``CL_alpha =
C_La``, ``Cm_alpha = C_ma``, ``CL_q = -C_zq``, ``CL_de = -C_zde``, ``Cm_q``,
``Cm_de``, ``CL_u = -C_zu``, ``CD_u = -C_xu``, ``Cm_u`` and ``CD_alpha =
C_L0 - C_xa`` (the stability-axis ``C_xa = C_L0 - C_Da``, Nelson 1998, Ch.
3); ``CD_q = CD_de = 0`` (the linear models have no such terms). The
constants make the reference condition trimmed at ``alpha = 0``, ``delta_e =
0``: ``CL0 = m g / (qbar S)`` (the aircraft's
:attr:`~unsteady_ss.Aircraft.trim_lift_coefficient`), ``CD0`` its
``drag_coefficient``, ``Cm0 = 0``; the second-order terms are 0 unless
given. The outputs are the states and the specific forces at the cg in
body (stability) axes, gravity excluded, as in the linear models::

    a_x = (T + qbar S (C_L sin(alpha) - C_D cos(alpha))) / m               (9)
    a_z = -qbar S (C_L cos(alpha) + C_D sin(alpha)) / m,   n_z = -a_z / g  (10)

**Gust** (``NonlinearLongitudinalBuilder(gust=True)``: the input ``w_gust``,
the vertical gust velocity, m/s positive up). The states stay those of the
velocity over the ground; the aerodynamic forces act on the velocity
relative to the air, which in the wind axes (``x`` along ``V``, ``z``
down) is ``(V - w sin(gamma), w cos(gamma))``: the airspeed ``V_a`` and the
gust's angle ``delta`` raise the aerodynamic angle of attack::

    V_a = |(V - w sin(gamma), w cos(gamma))|,
    delta = atan(w cos(gamma) / (V - w sin(gamma))),  alpha_a = alpha + delta  (11)

Eqs. 5-8 (the coefficients, ``qbar``, ``qhat``, ``dV`` and the thrust) take
``V_a`` and ``alpha_a``; lift and drag, perpendicular and along the
relative velocity, are turned by ``delta`` into the wind axes of Eqs. 1-2::

    Eq. 1's -D  ->  L sin(delta) - D cos(delta),
    Eq. 2's  L  ->  L cos(delta) + D sin(delta)                             (12)

and Eqs. 9-10 take ``alpha_a`` (the forces turned from the relative wind to
the body axes); the thrust (along the body axis, at ``alpha`` to ``V``) and
gravity (on ``gamma = theta - alpha``) are as in still air. About level
trim ``delta = w / U`` and ``V_a = U`` to first order, so that the gust's
column of the linearisation is the aerodynamic angle's, ``w / U`` in the
alpha column: the linear models' gust input (``statespace(gust=True)``)
without the tail's penetration delay, which the quasi-steady model keeps.

Trim (:meth:`NonlinearLongitudinalBuilder.trim`): level flight (``gamma =
0``, ``theta = alpha``, ``q = 0``) at an airspeed, the three unknowns
``alpha``, ``delta_e``, ``T_ref`` solved from ``V' = alpha' = q' = 0`` by
``scipy.optimize.root`` (Powell's hybrid method).

**Consistency with the linear model.** Linearised about the trim of the
reference condition, Eqs. 1-10 are the quasi-steady complete
small-perturbation model of :mod:`unsteady_ss.aircraft._longitudinal`
(``LongitudinalModel(aircraft, "quasisteady")``; states ``u = V - U``,
``alpha``, ``q``, ``theta``), term by term: ``-2 C_L0 u/U`` is the lift's
dynamic pressure in Eq. 2, ``-C_D0 alpha`` the thrust's share ``T
sin(alpha)`` with ``T = D`` at trim, ``kx (C_L0 - CD_alpha) = kx C_xa``
gravity's ``g cos(gamma)`` in Eq. 1 (``m g = qbar S C_L0``), and ``(n - 2)
C_D0`` the speed derivative of Eq. 5 and the drag's dynamic pressure. The
linear model takes ``C_L0`` from the aircraft's ``lift_coefficient``: the
two agree exactly when that is the trim value ``m g / (qbar S)``
(the aircraft file may give it to 5 %: the complete Navion's 0.41 for
0.406 moves ``kx C_xa`` by 5 %). The linear model has no thrust input; its elevator column is
matched.

The system's update and output functions take their parameters from
``sys.params`` (the constants, a few products of them, and
``"coefficients"``, the 3 x 7 matrix of Eqs. 6-8) and broadcast over columns
(states ``(4, m)``, inputs ``(2, m)``, every parameter stacked on a last axis
of length ``m``), so that the estimators integrate many parameter vectors at
once; they are written in few array operations, each costing about as much
as the arithmetic of a few dozen columns.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import control
import numpy as np
import scipy.optimize

from .._frozen import ReadOnlyDict
from .._record import Record
from .._validation import (
    as_builder_params,
    as_finite_scalar,
    as_flag,
    as_instance,
    as_names,
    as_positive_scalar,
)
from ._aircraft import Aircraft
from ._gust_model import GUST_INPUT

__all__ = ["GUST_INPUTS", "NONLINEAR_COEFFICIENTS", "NONLINEAR_INPUTS", "NONLINEAR_OUTPUTS",
           "NONLINEAR_OUTPUT_UNITS", "NONLINEAR_STATES", "NONLINEAR_TERMS",
           "NonlinearLongitudinalBuilder",
           "NonlinearTrim", "TRIM_TOLERANCE"]

#: The states of the nonlinear longitudinal model, in order.
NONLINEAR_STATES = ("V", "alpha", "q", "theta")
#: Its inputs: the elevator [rad] and the thrust at the reference airspeed [N] (Eq. 5).
NONLINEAR_INPUTS = ("elevator", "thrust")
#: Its inputs with the gust (``NonlinearLongitudinalBuilder(gust=True)``): the vertical gust
#: velocity ``w_gust`` [m/s, positive up] last (Eq. 11).
GUST_INPUTS = (*NONLINEAR_INPUTS, GUST_INPUT)
#: Its outputs, in order.
NONLINEAR_OUTPUTS = ("V", "alpha", "q", "theta", "a_x", "a_z", "n_z")
#: The unit of each output: absolute values (``V`` the airspeed, ``n_z`` 1 g in level flight).
NONLINEAR_OUTPUT_UNITS = ReadOnlyDict({"V": "m/s", "alpha": "rad", "q": "rad/s",
                                       "theta": "rad", "a_x": "m/s^2", "a_z": "m/s^2",
                                       "n_z": "g"})
#: The terms of the polynomials of Eqs. 6-8, in the columns of ``sys.params["coefficients"]``:
#: ``1``, ``alpha``, ``alpha^2``, ``qhat``, ``delta_e``, ``delta_e^2``, ``dV``.
NONLINEAR_TERMS = ("0", "_alpha", "_alpha2", "_q", "_de", "_de2", "_u")
#: The polynomial coefficients of Eqs. 6-8 (the builder's parameter names):
#: ``CL0``, ``CL_alpha``, ..., ``Cm_u``, each coefficient and term of the
#: rows ``C_L``, ``C_D``, ``C_m`` of :data:`NONLINEAR_TERMS`.
NONLINEAR_COEFFICIENTS = tuple(f"{c}{t}" for c in ("CL", "CD", "Cm") for t in NONLINEAR_TERMS)
#: The largest residual of Eqs. 1-3 (in their units, 1/s^2 for q') a trim may leave.
TRIM_TOLERANCE = 1e-10


def _coefficients(ac):
    """The coefficients of Eqs. 6-8 of a checked aircraft (module notes), by name."""
    d = ac.longitudinal
    totals = d.totals(ac.airframe)
    first = {"CL0": ac.trim_lift_coefficient, "CL_alpha": totals.cl_alpha,
             "CL_q": totals.cl_q, "CL_de": totals.cl_delta_e, "CL_u": totals.cl_u,
             "CD0": d.drag_coefficient, "CD_alpha": d.lift_coefficient - d.cx_alpha,
             "CD_u": totals.cd_u, "Cm0": 0.0, "Cm_alpha": totals.cm_alpha,
             "Cm_q": totals.cm_q, "Cm_de": totals.cm_delta_e, "Cm_u": totals.cm_u}
    return {k: float(first.get(k, 0.0)) for k in NONLINEAR_COEFFICIENTS}


def _constants(ac):
    """The physical constants the update function reads from ``params``, and the products of
    them it uses (``rho S / 2``, ``c / 2``, ``c / I_y``, ``m g``: fewer operations a call)."""
    f, c = ac.airframe, ac.condition
    return {"mass": f.mass, "pitch_inertia": f.pitch_inertia, "wing_area": f.wing_area,
            "wing_chord": f.wing_chord, "density": c.density, "gravity": c.gravity,
            "airspeed": c.airspeed,
            "thrust_speed_exponent": ac.longitudinal.thrust_speed_exponent,
            "pressure_area": 0.5 * c.density * f.wing_area, "half_chord": 0.5 * f.wing_chord,
            "moment_arm_inertia": f.wing_chord / f.pitch_inertia, "weight": f.mass * c.gravity}


def _aerodynamics(x, u, p, speed, alpha):
    """The forces ``qbar S (C_L, C_D, C_m)`` (Eqs. 6-8) and the thrust (Eq. 5) at `x`, `u`.

    `speed` and `alpha` are the aerodynamic ones (Eq. 11: the states
    ``V``, ``alpha`` in still air). The polynomials are one product of
    ``p["coefficients"]`` (rows C_L, C_D, C_m; columns
    :data:`NONLINEAR_TERMS`) with the terms, summed in the same order for
    one column and many (the batched columns equal the models one by one
    to the last bit); few array operations, as the estimators call this at
    every Runge-Kutta stage.
    """
    elevator = u[0]
    ratio = speed / p["airspeed"]
    terms = np.array([alpha, alpha * alpha, x[2] * p["half_chord"] / speed, elevator,
                      elevator * elevator, ratio - 1.0])
    k = p["coefficients"]  # (3, 7), or (3, 7, m) with m columns of parameters
    k = k[..., None] if k.ndim == terms.ndim else k  # unstacked ones broadcast over columns
    force = p["pressure_area"] * speed * speed  # qbar S
    forces = force * (k[:, 0] + np.add.reduce(k[:, 1:] * terms, axis=1))  # (6)-(8)
    return forces, u[1] * ratio ** p["thrust_speed_exponent"]  # (5)


def _air(x, u):
    """Eq. 11: the airspeed ``V_a`` and the gust's angle ``delta`` (0 without the gust input)."""
    if len(u) < len(GUST_INPUTS):
        return x[0], 0.0
    gust, gamma = u[2], x[3] - x[1]
    along, normal = x[0] - gust * np.sin(gamma), gust * np.cos(gamma)  # (11)
    return np.sqrt(along * along + normal * normal), np.arctan(normal / along)  # along > 0


def _forces(x, u, params):
    """The aerodynamic forces and the thrust, the lift and drag in the inertial wind axes
    (Eq. 12; ``L``, ``D`` themselves in still air), and the aerodynamic angle."""
    speed, delta = _air(x, u)
    alpha = x[1] + delta  # (11)
    (lift, drag, moment), thrust = _aerodynamics(x, u, params, speed, alpha)
    if np.ndim(delta) == 0 and delta == 0.0:
        return lift, drag, moment, thrust, -drag, lift, alpha
    cos_d, sin_d = np.cos(delta), np.sin(delta)
    return (lift, drag, moment, thrust, lift * sin_d - drag * cos_d,  # (12)
            lift * cos_d + drag * sin_d, alpha)


def _dynamics(t, x, u, params):
    """Eqs. 1-4: ``x'`` of the states ``(V, alpha, q, theta)`` (broadcasts over columns)."""
    _, _, moment, thrust, along, normal, _ = _forces(x, u, params)
    speed, alpha, q = x[0], x[1], x[2]
    mass, g, gamma = params["mass"], params["gravity"], x[3] - alpha
    return np.array([(thrust * np.cos(alpha) + along) / mass - g * np.sin(gamma),  # (1)
                     q - (normal + thrust * np.sin(alpha) - params["weight"] * np.cos(gamma))
                     / (mass * speed),  # (2)
                     moment * params["moment_arm_inertia"],  # (3)
                     q])  # (4)


def _outputs(t, x, u, params):
    """Eqs. 9-10: the states, ``a_x``, ``a_z`` [m/s^2] and ``n_z`` [g] (broadcasts)."""
    lift, drag, _, thrust, _, _, alpha = _forces(x, u, params)
    sin_a, cos_a = np.sin(alpha), np.cos(alpha)
    a_x = (thrust + lift * sin_a - drag * cos_a) / params["mass"]  # (9)
    a_z = -(lift * cos_a + drag * sin_a) / params["mass"]  # (10)
    return np.array([x[0], x[1], x[2], x[3], a_x, a_z, -a_z / params["gravity"]])


class NonlinearTrim(Record):
    """Level flight of the nonlinear longitudinal model (:meth:`NonlinearLongitudinalBuilder.trim`).

    Attributes
    ----------
    airspeed : float
        ``V`` [m/s].
    alpha : float
        The angle of attack [rad] (and the pitch attitude: level flight).
    elevator : float
        The elevator deflection [rad].
    thrust : float
        The input ``thrust`` [N]: the thrust at the reference airspeed (Eq. 5).
    residual : float
        The largest residual of Eqs. 1-3 left (below :data:`TRIM_TOLERANCE`).

    See Also
    --------
    NonlinearLongitudinalBuilder.trim : solves it.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> trim = us.NonlinearLongitudinalBuilder(us.navion("complete")).trim()
    >>> abs(trim.alpha) < 1e-12, round(trim.thrust, 1)    # T = qbar S C_D0 at alpha = 0
    (True, 1506.5)
    >>> round(trim.state[0], 4), trim.inputs["elevator"] == trim.elevator
    (53.6448, True)
    """

    airspeed: float
    alpha: float
    elevator: float
    thrust: float
    residual: float

    @property
    def state(self):
        """``(V, alpha, q, theta)`` at trim (the order of :data:`NONLINEAR_STATES`)."""
        return (self.airspeed, self.alpha, 0.0, self.alpha)

    @property
    def inputs(self):
        """``{"elevator": ..., "thrust": ...}`` at trim."""
        return {"elevator": self.elevator, "thrust": self.thrust}


@dataclass(frozen=True, eq=False)
class NonlinearLongitudinalBuilder:
    """A builder ``params -> control.NonlinearIOSystem`` of the nonlinear longitudinal aircraft.

    The model of the module notes (Eqs. 1-10): states ``V``, ``alpha``,
    ``q``, ``theta``; inputs ``elevator`` [rad] and ``thrust`` [N]; outputs
    :data:`NONLINEAR_OUTPUTS`, absolute (not perturbations). Picklable; for
    :func:`~unsteady_ss.output_error` and :func:`~unsteady_ss.filter_error`.

    Parameters
    ----------
    aircraft : Aircraft
        Its mass, inertia, wing, flight condition (the reference airspeed
        and density) and derivatives (the first-order coefficients).
    coefficients : Mapping, optional
        Values of :data:`NONLINEAR_COEFFICIENTS` that replace the
        aircraft's (e.g. the second-order terms ``{"CL_alpha2": -2.0}``).
    names : sequence of str, optional
        The coefficients a call may give (default all).
    gust : bool, optional
        Add the input ``w_gust`` [m/s, positive up], the vertical gust
        velocity (Eqs. 11-12; default False: still air), as the linear
        models' ``statespace(gust=True)`` have it.

    Attributes
    ----------
    output_units : Mapping
        :data:`NONLINEAR_OUTPUT_UNITS`.

    See Also
    --------
    unsteady_ss.LongitudinalModel : the linear models it agrees with at trim.
    unsteady_ss.output_error, unsteady_ss.filter_error : the estimators that take it.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), {"CL_alpha2": -2.0})
    >>> sys = builder({"Cm_q": -12.0})
    >>> sys.state_labels, sys.input_labels
    (['V', 'alpha', 'q', 'theta'], ['elevator', 'thrust'])
    >>> builder.values()["CL_alpha2"], round(builder.values()["CL_alpha"], 2)
    (-2.0, 4.44)
    """

    aircraft: Aircraft
    coefficients: Mapping | None = None
    names: tuple | None = None
    gust: bool = False

    def __post_init__(self):
        as_instance(self.aircraft, "aircraft", Aircraft)
        object.__setattr__(self, "gust", as_flag(self.gust, "gust"))
        given = {} if self.coefficients is None else as_instance(
            self.coefficients, "coefficients", Mapping, "a dict {coefficient: value} or None")
        as_names(tuple(given), "coefficients (their names)", NONLINEAR_COEFFICIENTS)
        values = {**_coefficients(self.aircraft),
                  **{k: as_finite_scalar(v, f"coefficients[{k!r}]") for k, v in given.items()}}
        names = (NONLINEAR_COEFFICIENTS if self.names is None
                 else as_names(self.names, "names", NONLINEAR_COEFFICIENTS, nonempty=True))
        object.__setattr__(self, "coefficients", ReadOnlyDict(values))
        object.__setattr__(self, "names", tuple(names))
        object.__setattr__(self, "_constants", _constants(self.aircraft))

    @property
    def output_units(self):
        """``{output: unit}`` of a build's outputs (:data:`NONLINEAR_OUTPUT_UNITS`)."""
        return NONLINEAR_OUTPUT_UNITS

    def values(self):
        """Return the builder's own values of ``names``, a start for the estimators.

        Returns
        -------
        dict

        See Also
        --------
        __call__ : the model at other values.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> b = us.NonlinearLongitudinalBuilder(us.navion("complete"), names=["Cm_q", "CD0"])
        >>> b.values()
        {'Cm_q': -9.96, 'CD0': 0.05}
        """
        return {k: self.coefficients[k] for k in self.names}

    def _params(self, params):
        """The parameters of the update function: the constants and the coefficient matrix.

        `params` (checked) replace the builder's coefficients.
        """
        values = {**self.coefficients, **as_builder_params(params, self.names, "coefficient")}
        matrix = np.array([values[k] for k in NONLINEAR_COEFFICIENTS]).reshape(3, -1)
        return {**self._constants, "coefficients": matrix}

    def __call__(self, params):
        """Build the model at `params` (``{coefficient: value}``, names among ``names``).

        Parameters
        ----------
        params : Mapping
            E.g. an estimate's ``result.params``.

        Returns
        -------
        control.NonlinearIOSystem
            Continuous, in seconds; ``sys.params`` holds the constants of
            Eqs. 1-10 (and the products ``pressure_area = rho S / 2``,
            ``half_chord``, ``moment_arm_inertia = c / I_y``, ``weight = m
            g``) and ``"coefficients"``, the matrix of Eqs. 6-8 (rows
            ``C_L``, ``C_D``, ``C_m``; columns :data:`NONLINEAR_TERMS`).

        Raises
        ------
        TypeError
            If `params` is not a mapping, or a value is not a number.
        ValueError
            For a name not among ``names`` or a value that is not finite.

        See Also
        --------
        trim : the level flight of a build.

        Examples
        --------
        >>> import numpy as np, unsteady_ss as us
        >>> builder = us.NonlinearLongitudinalBuilder(us.navion("complete"))
        >>> trim = builder.trim()
        >>> sys = builder({})
        >>> float(np.max(np.abs(sys.dynamics(0.0, trim.state, [0.0, trim.thrust])))) < 1e-10
        True
        """
        return control.nlsys(_dynamics, _outputs,
                             params=self._params(params), states=list(NONLINEAR_STATES),
                             inputs=list(GUST_INPUTS if self.gust else NONLINEAR_INPUTS),
                             outputs=list(NONLINEAR_OUTPUTS),
                             name=f"{self.aircraft.name} nonlinear")

    def trim(self, params=None, *, airspeed=None):
        """Solve level flight at `airspeed` (``alpha``, elevator, thrust; ``scipy.optimize.root``).

        Parameters
        ----------
        params : Mapping, optional
            Coefficients replacing the builder's (names among ``names``).
        airspeed : float, optional
            ``V`` [m/s], > 0; default the aircraft's (where the default
            coefficients trim at ``alpha = 0``, ``delta_e = 0``).

        Returns
        -------
        NonlinearTrim

        Raises
        ------
        ValueError
            For bad `params` or `airspeed`, or when no level flight is
            found (the residual above :data:`TRIM_TOLERANCE`, or alpha or
            the elevator beyond 90 deg).

        See Also
        --------
        NonlinearTrim : the result.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> builder = us.NonlinearLongitudinalBuilder(us.navion("complete"))
        >>> slow = builder.trim(airspeed=45.0)
        >>> round(slow.alpha, 4), round(slow.elevator, 4)
        (0.0403, -0.0298)
        """
        p = self._params({} if params is None else params)
        speed = (p["airspeed"] if airspeed is None
                 else as_positive_scalar(airspeed, "airspeed"))

        def residual(z):  # Eqs. 1-3 in level flight: theta = alpha, q = 0
            x = np.array([speed, z[0], 0.0, z[0]])
            return _dynamics(0.0, x, np.array([z[1], z[2]]), p)[:3]

        drag = 0.5 * p["density"] * speed**2 * p["wing_area"] * p["coefficients"][1, 0]
        solution = scipy.optimize.root(residual, [0.0, 0.0, drag], method="hybr")
        worst = float(np.max(np.abs(residual(solution.x))))
        if not worst <= TRIM_TOLERANCE:
            raise ValueError(f"airspeed: no level flight found at {speed:g} m/s (a residual "
                             f"of {worst:.3g} left; {solution.message})")
        alpha, elevator, thrust = (float(v) for v in solution.x)
        if not (abs(alpha) < np.pi / 2 and abs(elevator) < np.pi / 2):  # 2 pi-periodic in alpha
            raise ValueError(f"airspeed: no level flight found at {speed:g} m/s with alpha and "
                             f"the elevator within 90 deg (the polynomials of Eqs. 6-8 trim at "
                             f"alpha = {alpha:.3g} rad, elevator {elevator:.3g} rad): a speed "
                             "far below the aircraft's")
        return NonlinearTrim(float(speed), alpha, elevator, thrust, worst)
