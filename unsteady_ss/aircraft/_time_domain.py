"""Independent time-domain integration of Eq. 25-28 with Duhamel integrals.

This is the reference the state-space models are checked against: it uses
no lag state and none of :mod:`unsteady_ss.aircraft._longitudinal`. The rigid-body
equations are written out again here from Eq. 25-28 (on purpose: a second,
independent coding), the aerodynamic loads are Duhamel integrals
(:func:`unsteady_ss.duhamel`) of the exact indicial functions Eq. 12-14 (the
downwash pole as a principal value) over the simulated alpha history.

Method (waveform relaxation): every indicial function is split into its
final value and its deficiency, ``phi = phi(inf) + (phi - phi(inf))``. The
final values give the quasi-steady equations, integrated exactly for
piecewise-linear inputs (first-order hold, :func:`unsteady_ss.simulate`);
the deficiencies give
extra force and moment coefficients computed from the previous iterate's
alpha history. The iteration repeats until alpha changes by less than `tol`
of its peak. The deficiencies are causal and decay, so it converges (the
number of iterations is reported).
"""

from __future__ import annotations

import types
from collections.abc import Callable

import numpy as np

from .._optional import optional_module
from .._record import Record
from .._threads import single_blas_thread
from .._validation import (
    as_choice,
    as_float_array,
    as_instance,
    as_int,
    as_positive_scalar,
    as_uniform_times,
)
from ..aero import (
    DUHAMEL_METHODS,
    SingularIndicial,
    duhamel,
    reduced_time,
    tail_downwash_kernel,
    tail_lift_indicial,
    wing_lift_indicial,
)
from ..lti import simulate
from ._aircraft import FIELD_PARTS, Aircraft

__all__ = ["DuhamelSimulation", "integrate_longitudinal"]

#: Half-chords at which given kernels are checked to have reached their
#: final value 1 (Eq. 12-14 are within 3e-6 of it there, the slowest, the
#: downwash's regular part, decaying like 1/s), and how close they must be: a
#: kernel scaled by a lift slope (4.3) or a downwash gradient (0.45) is far off.
KERNEL_FINAL_S = 1e6
KERNEL_FINAL_ATOL = 1e-2


class DuhamelSimulation(Record):
    """The time histories of Eq. 25-28 from Duhamel integrals (:func:`integrate_longitudinal`).

    Attributes
    ----------
    time : ndarray
        [s].
    states : Mapping[str, ndarray]
        ``"u"`` [m/s], ``"alpha"`` [rad], ``"q"`` [rad/s], ``"theta"`` [rad].
    loads : Mapping[str, ndarray]
        ``"CL_w"``, ``"CL_t"`` (on the tail area) and ``"eps"`` [rad].
    iterations : int
        Waveform-relaxation sweeps used.
    converged : bool
        Whether the last change was below the tolerance.

    See Also
    --------
    integrate_longitudinal : computes it.
    unsteady_ss.longitudinal_model : the state-space model it checks.

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> t = np.linspace(0.0, 2.0, 201)
    >>> sim = us.integrate_longitudinal(us.navion(), t, np.radians(1.0) * (t < 0.5))
    >>> sorted(sim.states), sorted(sim.loads)
    (['alpha', 'q', 'theta', 'u'], ['CL_t', 'CL_w', 'eps'])
    """

    time: np.ndarray
    states: dict[str, np.ndarray]
    loads: dict[str, np.ndarray]
    iterations: int
    converged: bool

    def to_pandas(self):
        """Return the states and loads as a ``pandas.DataFrame`` indexed by time [s].

        Returns
        -------
        pandas.DataFrame
            Columns ``u, alpha, q, theta`` then ``CL_w, CL_t, eps``.

        See Also
        --------
        unsteady_ss.DiscreteGustResponse.to_pandas : a gust response as a table.

        Examples
        --------
        >>> import numpy as np, unsteady_ss as us
        >>> t = np.linspace(0.0, 2.0, 201)
        >>> sim = us.integrate_longitudinal(us.navion(), t, np.radians(1.0) * (t < 0.5))
        >>> sim.to_pandas().columns.tolist()
        ['u', 'alpha', 'q', 'theta', 'CL_w', 'CL_t', 'eps']
        """
        pandas = optional_module("pandas")
        return pandas.DataFrame({**self.states, **self.loads},
                                index=pandas.Index(self.time, name="time"))


def _quasisteady_matrices(ac):
    """Eq. 25-28 with every indicial function at its final value.

    Inputs: elevator, extra C_z, extra C_m (the unsteady deficiencies).
    With the trim terms of the complete small-perturbation equations
    (Nelson 1998, Ch. 3-4): the trim lift's dynamic pressure ``-2 C_L0
    u/U`` in ``C_z``, the trim drag turned with the velocity ``-C_D0 alpha``
    in ``C_z``, and the speed derivative ``(n - 2) C_D0 u/U`` of a thrust
    ``T ~ U^n`` balancing the drag in ``C_x`` (all zero for Eq. 18-24).
    """
    kx = ac.density * ac.airspeed**2 * ac.wing_area / (2 * ac.mass)
    kz = ac.density * ac.airspeed * ac.wing_area / (2 * ac.mass)
    km = ac.density * ac.airspeed**2 * ac.wing_area * ac.wing_chord / (2 * ac.pitch_inertia)
    qc = ac.wing_chord / (2 * ac.airspeed)
    st_s = ac.tail_area / ac.wing_area
    vh = ac.tail_arm * ac.tail_area / (ac.wing_chord * ac.wing_area)
    tail = ac.tail_lift_slope * (1 - ac.downwash_gradient)  # C_Lt = C_Lat (alpha - eps), eps = de/da alpha
    cz_alpha = -(ac.wing_lift_slope + st_s * tail) - ac.drag_coefficient  # Eq. 23 at final values
    cm_alpha = -vh * tail + ac.cm_alpha  # Eq. 24 at final values
    # speed terms: C_xu + C_Tu with C_Tu = (n - 2) C_D0, and C_zu - 2 C_L0 (trim dynamic pressure)
    cx_u = ac.cx_u + (ac.thrust_speed_exponent - 2) * ac.drag_coefficient
    cz_u = ac.cz_u - 2 * ac.lift_coefficient
    a = np.array([
        [kx * cx_u / ac.airspeed, kx * ac.cx_alpha, 0.0, -ac.gravity],  # Eq. 25
        [kz * cz_u / ac.airspeed, kz * cz_alpha, 1 + kz * ac.cz_q * qc, 0.0],  # Eq. 26
        [km * ac.cm_u / ac.airspeed, km * cm_alpha, km * ac.cm_q * qc, 0.0],  # Eq. 27
        [0.0, 0.0, 1.0, 0.0],  # Eq. 28
    ])
    b = np.array([
        [0.0, 0.0, 0.0],
        [kz * ac.cz_delta_e, kz, 0.0],
        [km * ac.cm_delta_e, 0.0, km],
        [0.0, 0.0, 0.0],
    ])
    return a, b


@single_blas_thread
def integrate_longitudinal(aircraft, timepts, elevator, *, kernels=None, tol=1e-10,
                           max_iterations=60, method="direct"):
    """Simulate Eq. 25-28 from rest with Duhamel integrals of the indicial functions.

    The aircraft's complete-equation terms (``lift_coefficient``,
    ``drag_coefficient``, ``thrust_speed_exponent``, the speed derivatives)
    enter as in :func:`unsteady_ss.longitudinal_model`.

    Parameters
    ----------
    aircraft : Aircraft
    timepts : array_like, shape (N,)
        Uniformly spaced times from 0 [s].
    elevator : array_like, shape (N,)
        Elevator deflection [rad], linear between samples.
    kernels : dict, optional
        Normalised indicial functions ``{"wing": callable, "tail": callable,
        "downwash": SingularIndicial}`` (each -> 1, checked at
        :data:`KERNEL_FINAL_S` half-chords, or at the record's end for a
        table defined over the record only); default the exact Eq. 12,
        Eq. 14 and Eq. 13 for this aircraft.
    tol : float
        Relative change of alpha that ends the iteration.
    max_iterations : int
        Largest number of sweeps.
    method : {"direct", "fft"}
        How :func:`unsteady_ss.duhamel` sums its convolutions.

    Returns
    -------
    DuhamelSimulation

    Raises
    ------
    ValueError, TypeError
        For bad arguments, and given `kernels` that do not tend to 1 (e.g.
        scaled by a lift slope).

    See Also
    --------
    unsteady_ss.longitudinal_model : the lag-state model this checks.
    unsteady_ss.duhamel : the convolution it uses.

    Examples
    --------
    A 1 degree elevator pulse of 0.5 s; the unsteady state space (fitted
    indicial functions) gives the same pitch rate to 3 %:

    >>> import control, numpy as np, unsteady_ss as us
    >>> ac = us.navion()
    >>> t = np.linspace(0.0, 2.0, 201)
    >>> elevator = np.radians(1.0) * (t < 0.5)
    >>> sim = us.integrate_longitudinal(ac, t, elevator)
    >>> sim.converged, round(float(np.abs(sim.states["q"]).max()), 4)
    (True, 0.0545)
    >>> fitted = control.forced_response(us.longitudinal_model(ac, outputs=["q"]), t, elevator)
    >>> error = np.max(np.abs(fitted.outputs - sim.states["q"]))
    >>> bool(error < 0.03 * np.max(np.abs(sim.states["q"])))
    True
    """
    as_instance(aircraft, "aircraft", Aircraft)
    t = as_uniform_times(timepts, "timepts", from_zero=True, min_length=3)
    h = np.diff(t)
    elevator = as_float_array(elevator, "elevator", shape=t.shape, shape_of="timepts")
    tol = as_positive_scalar(tol, "tol")
    as_choice(method, "method", DUHAMEL_METHODS)
    max_iterations = as_int(max_iterations, "max_iterations", minimum=1)
    # one flat record of every value: this second coding reads them as Eq. 25-28 name them
    ac = types.SimpleNamespace(**{k: aircraft.value(k) for k in FIELD_PARTS})
    s = reduced_time(t, ac.airspeed, ac.wing_chord)  # Eq. 11
    deficiencies = _deficiency_kernels(aircraft.airframe.wing_tail_geometry(), kernels, float(s[-1]))
    a, b = _quasisteady_matrices(ac)
    c_out, d_out = np.eye(4), np.zeros((4, 3))
    extra_z = np.zeros_like(t)
    extra_m = np.zeros_like(t)
    alpha_old = None
    converged = False
    for iteration in range(1, max_iterations + 1):
        # first-order hold, exact for inputs linear between samples
        x = simulate(a, b, c_out, d_out, np.column_stack([elevator, extra_z, extra_m]), h[0])
        alpha = x[:, 1]
        cl_w, cl_t, eps, extra_z, extra_m = _unsteady_loads(ac, s, alpha, deficiencies, method)
        if alpha_old is not None:
            change = np.max(np.abs(alpha - alpha_old)) / max(np.max(np.abs(alpha)), 1e-300)
            if change < tol:
                converged = True
                break
        alpha_old = alpha
    # states of the last lsim are consistent with the loads of the iterate before;
    # at convergence the two agree to `tol`.
    return DuhamelSimulation(
        time=t,
        states={"u": x[:, 0], "alpha": x[:, 1], "q": x[:, 2], "theta": x[:, 3]},
        loads={"CL_w": cl_w, "CL_t": cl_t, "eps": eps},
        iterations=iteration,
        converged=converged,
    )


def _deficiency_kernels(geo, kernels, s_end):
    """``phi - 1`` of the wing, tail and downwash kernels (each tends to 1).

    Default: the exact Eq. 12, Eq. 14 and Eq. 13 of the geometry `geo`;
    given ones are checked (:func:`_check_normalised`) for a record ending
    at `s_end` half-chords.
    """
    if kernels is None:
        kernels = {
            "wing": lambda x: wing_lift_indicial(x, geo.aspect_ratio, geo.x0),  # Eq. 12
            "tail": lambda x: tail_lift_indicial(x, geo.tail_aspect_ratio, geo.chord_ratio,
                                                 geo.x0, geo.wake_speed_ratio),  # Eq. 14
            "downwash": tail_downwash_kernel(geo.aspect_ratio, geo.tail_arm, geo.x0),  # Eq. 13
        }
    if not isinstance(kernels, dict) or set(kernels) != {"wing", "tail", "downwash"}:
        raise TypeError("kernels must be a dict with the keys 'wing', 'tail' and 'downwash'; "
                        f"got {kernels!r}")
    for key, kind, what in (("wing", Callable, "callable"), ("tail", Callable, "callable"),
                            ("downwash", SingularIndicial, "a SingularIndicial")):
        as_instance(kernels[key], f"kernels[{key!r}]", kind, what)
    wing, tail, down = kernels["wing"], kernels["tail"], kernels["downwash"]
    for key, kernel, regular in (("wing", wing, wing), ("tail", tail, tail), (
            "downwash", lambda x: down.regular(x) + down.strength / (x - down.location),
            down.regular)):
        _check_normalised(key, kernel, regular, s_end)
    return (lambda x: np.asarray(wing(x)) - 1.0,
            lambda x: np.asarray(tail(x)) - 1.0,
            SingularIndicial(lambda x: np.asarray(down.regular(x)) - 1.0, down.location,
                             down.strength))


def _final_value(kernel, regular, s_end):
    """``(s, values)``: `kernel` at :data:`KERNEL_FINAL_S`, else `regular` at `s_end`.

    A kernel defined only over the record (a table such as scipy's
    ``interp1d``) raises ValueError or IndexError beyond it.
    """
    try:
        at, value = KERNEL_FINAL_S, kernel(np.array([KERNEL_FINAL_S]))
    except (ValueError, IndexError):  # defined over the record only
        at, value = s_end, regular(np.array([s_end]))
    return at, np.asarray(value, dtype=float).ravel()


def _check_normalised(key, kernel, regular, s_end):
    """Refuse a given kernel that does not tend to 1 (e.g. scaled by a lift slope).

    Checked at :data:`KERNEL_FINAL_S`. A kernel defined only over the record
    is checked instead at the record's end `s_end` (:func:`_final_value`),
    where an indicial function lies in [0, 1] (to :data:`KERNEL_FINAL_ATOL`;
    the downwash's `regular` part alone, its pole term being large near the
    pole): that catches a scaling by a lift slope, not one below 1.
    """
    at, value = _final_value(kernel, regular, s_end)
    low = 1.0 - KERNEL_FINAL_ATOL if at == KERNEL_FINAL_S else -KERNEL_FINAL_ATOL  # 1, or [0, 1]
    if value.size != 1 or not low <= value[0] <= 1.0 + KERNEL_FINAL_ATOL:
        raise ValueError(f"kernels[{key!r}] must be a normalised indicial function (tending to 1"
                         + (")" if at == KERNEL_FINAL_S else ", in [0, 1] at the record's end)")
                         + f"; got {value!r} at s = {at:g} half-chords")


def _unsteady_loads(ac, s, alpha, deficiencies, method):
    """``C_Lw, C_Lt, eps`` of an alpha history and the extra ``C_z``, ``C_m`` beyond quasi-steady."""
    wing_def, tail_def, down_def = deficiencies
    d_wing = duhamel(wing_def, s, alpha, method)  # Eq. 8, deficiency part
    d_down = duhamel(down_def, s, alpha, method)  # Eq. 9, deficiency part
    eps = ac.downwash_gradient * (alpha + d_down)
    beta = alpha - eps
    d_tail = duhamel(tail_def, s, beta, method)  # Eq. 10, deficiency part
    cl_w = ac.wing_lift_slope * (alpha + d_wing)
    cl_t = ac.tail_lift_slope * (beta + d_tail)
    tail_extra = cl_t - ac.tail_lift_slope * (1 - ac.downwash_gradient) * alpha
    st_s = ac.tail_area / ac.wing_area
    vh = ac.tail_arm * ac.tail_area / (ac.wing_chord * ac.wing_area)
    extra_z = -(cl_w - ac.wing_lift_slope * alpha) - st_s * tail_extra  # Eq. 23
    extra_m = -vh * tail_extra  # Eq. 24
    return cl_w, cl_t, eps, extra_z, extra_m
