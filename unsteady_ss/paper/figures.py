"""Data behind the paper's figures and tables (computing only; see plotting).

Each function returns a frozen record (:class:`unsteady_ss._record.Record`)
of plain arrays and numbers, read by attribute in
:mod:`unsteady_ss.paper.plotting`; ``results.json`` and its schema are
derived from the same records (:mod:`unsteady_ss.paper.results`).
"""

from __future__ import annotations

import dataclasses

import control
import numpy as np

from .._defaults import EI_BAND, EI_RTOL, EXCLUDE_HALFWIDTH, FIT_WINDOW, PADE_ORDER, WING_TERMS
from .._record import Record, not_written
from .._validation import as_finite_scalar, as_instance, as_int, as_positive_scalar, as_sequence
from ..aero import (
    JONES_FEHLNER_GEOMETRY,
    PAPER_CONSTANTS,
    Singularity,
    WingTailConstants,
    WingTailGeometry,
    constants_fit_errors,
    delay_tail_lift,
    fit_ei_term,
    fit_wing_tail_constants,
    jones_fehlner_example,
    plunge_tail_lift,
    plunge_tail_lift_model,
    wing_lift_indicial,
)
from ..aircraft import (
    ModelComparisonData,
    compare_models,
    fit_aerodynamics,
    integrate_longitudinal,
    longitudinal_model,
    navion,
)
from ..lti import ExponentialModel, fit_exponentials
from .gust_figures import valid_band
from .reference_data import JONES_ELLIPTIC_COEFFICIENTS, JONES_ELLIPTIC_SOURCE, jones_elliptic_wing

__all__ = [
    "ConstantsCurves",
    "ConstantsRow",
    "ConstantsTable",
    "EllipticWingCurves",
    "ErrorStats",
    "ErrorVsOrder",
    "Fig3Data",
    "Fig5Data",
    "Fig5Methods",
    "Fig6Data",
    "FitErrors",
    "FitWindow",
    "JonesDifference",
    "JonesFehlnerIndicialData",
    "StateSpaceSummary",
    "TailLiftResponse",
    "VerificationData",
    "WingLiftFit",
    "constants_table",
    "fig3_data",
    "fig5_data",
    "fig6_data",
    "jones_fehlner_indicial_data",
]


# --- Fig. 3 ------------------------------------------------------------------

class EllipticWingCurves(Record):
    """Indicial lift of one elliptic wing (Fig. 3), per unit steady lift.

    Attributes
    ----------
    eq12 : ndarray
        Eq. 12.
    jones_root_chord, jones_mean_chord : ndarray
        R. T. Jones's function with its ``s`` read in root or in mean
        half-chords (:func:`unsteady_ss.paper.reference_data.jones_elliptic_wing`).

    See Also
    --------
    fig3_data : Compute them.
    unsteady_ss.paper.plotting.plot_fig3 : Draw them.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import fig3_data
    >>> data = fig3_data(n_points=11)
    >>> curves = data.curves["6"]
    >>> curves.eq12.shape, round(float(curves.eq12[-1]), 3)  # toward the steady lift
    ((11,), 0.981)
    """

    eq12: np.ndarray
    jones_root_chord: np.ndarray
    jones_mean_chord: np.ndarray


class JonesDifference(Record):
    """Largest difference of Eq. 12 from Jones's wing, per reading of ``s``.

    Attributes
    ----------
    jones_root_chord, jones_mean_chord : float
        Against ``jones_root_chord`` and ``jones_mean_chord``.

    See Also
    --------
    fig3_data : Compute it.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import fig3_data
    >>> data = fig3_data(n_points=11)
    >>> round(data.max_abs_difference["6"].jones_mean_chord, 3)
    0.07
    """

    jones_root_chord: float
    jones_mean_chord: float


class Fig3Data(Record):
    """Fig. 3: Eq. 12 against R. T. Jones's elliptic wings.

    Attributes
    ----------
    s : ndarray
        Wing half-chords travelled (mean chord, Eq. 11).
    curves : dict of str to EllipticWingCurves
        Per aspect ratio (``"3"``, ``"6"``).
    max_abs_difference : dict of str to JonesDifference
        Per aspect ratio.
    source : str
        The source of Jones's coefficients.

    See Also
    --------
    fig3_data : Compute it.
    unsteady_ss.paper.plotting.plot_fig3 : Draw it.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import fig3_data
    >>> data = fig3_data(n_points=11)
    >>> list(data.curves), float(data.s[-1])
    (['3', '6'], 20.0)
    """

    s: np.ndarray
    curves: dict[str, EllipticWingCurves]
    max_abs_difference: dict[str, JonesDifference]
    source: str


# --- the constants of Eq. 15-16 and the Jones-Fehlner indicial functions ----

class ErrorStats(Record):
    """Maximum and rms of an approximation error.

    Attributes
    ----------
    max, rms : float
        In units of the steady value.

    See Also
    --------
    constants_table : The errors of the constants.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import ErrorStats
    >>> ErrorStats(max=0.043, rms=0.0088).to_dict()
    {'max': 0.043, 'rms': 0.0088}
    """

    max: float
    rms: float


class FitErrors(Record):
    """Errors of Eq. 15 against Eq. 14 and of Eq. 16 against Eq. 13.

    Attributes
    ----------
    tail_lift, downwash : ErrorStats
        See :func:`unsteady_ss.constants_fit_errors`.

    See Also
    --------
    constants_table : The errors of each set of constants.
    unsteady_ss.constants_fit_errors : Compute them.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import ErrorStats, FitErrors
    >>> errors = FitErrors(tail_lift=ErrorStats(0.043, 0.0088), downwash=ErrorStats(0.031, 0.016))
    >>> errors.to_dict()["downwash"]
    {'max': 0.031, 'rms': 0.016}
    """

    tail_lift: ErrorStats
    downwash: ErrorStats

    @classmethod
    def of(cls, errors):
        """Make the record of the errors of :func:`unsteady_ss.constants_fit_errors`.

        Parameters
        ----------
        errors : ConstantsFitErrors
            ``.tail_lift`` and ``.downwash``, each with ``.max`` and ``.rms``.

        Returns
        -------
        FitErrors

        See Also
        --------
        unsteady_ss.constants_fit_errors : The errors this record holds.
        ConstantsRow.of : The row of a set of constants with its errors.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> from unsteady_ss.paper.figures import FitErrors
        >>> errors = us.constants_fit_errors(us.PAPER_CONSTANTS, us.JONES_FEHLNER_GEOMETRY)
        >>> record = FitErrors.of(errors)
        >>> record.downwash.max == errors.downwash.max
        True
        """
        return cls(**{part: ErrorStats(max=getattr(errors, part).max, rms=getattr(errors, part).rms)
                      for part in ("tail_lift", "downwash")})


class ConstantsRow(Record):
    """One set of the constants a, b (Eq. 15) and f, g, h (Eq. 16), with its errors.

    Attributes
    ----------
    a, b, f, g, h : float
    errors : FitErrors

    See Also
    --------
    constants_table : The rows of the paper and of the fits.

    Examples
    --------
    >>> from unsteady_ss import PAPER_CONSTANTS
    >>> from unsteady_ss.paper.figures import ConstantsRow, ErrorStats, FitErrors
    >>> errors = FitErrors(tail_lift=ErrorStats(0.043, 0.0088), downwash=ErrorStats(0.031, 0.016))
    >>> row = ConstantsRow(**PAPER_CONSTANTS.as_dict(), errors=errors)
    >>> row.a, row.b, row.h
    (0.299, 0.824, 0.0706)
    """

    a: float
    b: float
    f: float
    g: float
    h: float
    errors: FitErrors

    @classmethod
    def of(cls, constants, errors):
        """Make the row of a set of :class:`~unsteady_ss.WingTailConstants` and its errors.

        Parameters
        ----------
        constants : WingTailConstants
            The constants.
        errors : ConstantsFitErrors
            Their fit errors (:func:`unsteady_ss.constants_fit_errors`).

        Returns
        -------
        ConstantsRow

        See Also
        --------
        FitErrors.of : The errors part of the row.
        constants_table : The rows of the paper and of the fits.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> from unsteady_ss.paper.figures import ConstantsRow
        >>> errors = us.constants_fit_errors(us.PAPER_CONSTANTS, us.JONES_FEHLNER_GEOMETRY)
        >>> row = ConstantsRow.of(us.PAPER_CONSTANTS, errors)
        >>> row.f, row.g, row.errors.tail_lift.rms == errors.tail_lift.rms
        (1.2402, 0.617, True)
        """
        return cls(**constants.as_dict(), errors=FitErrors.of(errors))


class FitWindow(Record):
    """The window on which the constants are fitted and compared.

    Attributes
    ----------
    s_max : float
        ``0 <= s <= s_max`` wing half-chords.
    exclude_halfwidth : float
        Downwash samples with ``|s - s*| <= exclude_halfwidth`` are left out.

    See Also
    --------
    constants_table : The window of its fits.
    unsteady_ss.fit_wing_tail_constants : The fit.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import FitWindow
    >>> FitWindow(s_max=30.0, exclude_halfwidth=0.5).to_dict()
    {'s_max': 30.0, 'exclude_halfwidth': 0.5}
    """

    s_max: float
    exclude_halfwidth: float


class ConstantsTable(Record):
    """The paper's a, b, f, g, h beside ours (Eq. 15-16), with the fit errors.

    Attributes
    ----------
    paper : ConstantsRow
        The paper's constants.
    fitted : ConstantsRow
        Ours, a and b by least squares.
    fitted_moments : ConstantsRow
        Ours, a and b in closed form by moments.
    window : FitWindow
    fitted_constants : WingTailConstants
        The least-squares constants as an object (not written to JSON).

    See Also
    --------
    constants_table : Compute it.
    unsteady_ss.fit_wing_tail_constants : The fit of the constants.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import constants_table
    >>> table = constants_table()
    >>> round(table.fitted.a, 3), table.paper.a
    (0.305, 0.299)
    """

    paper: ConstantsRow
    fitted: ConstantsRow
    fitted_moments: ConstantsRow
    window: FitWindow
    fitted_constants: WingTailConstants = not_written()


class WingLiftFit(Record):
    """The wing's indicial lift (Eq. 12) and its exponential fit.

    Attributes
    ----------
    exact, fit : ndarray
        Eq. 12 and the fit on the grid.
    model : ExponentialModel
        The fit (written as its ``final_value``, ``amplitudes``, ``rates``).
    max_error : float
        ``max |fit - Eq. 12|``.

    See Also
    --------
    jones_fehlner_indicial_data : Compute it.
    unsteady_ss.fit_exponentials : The fit.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.figures import WingLiftFit
    >>> s = np.linspace(0.0, 30.0, 61)
    >>> exact = us.wing_lift_indicial(s, 6.0)  # Eq. 12, A = 6
    >>> fit = us.fit_exponentials(s, exact, 2, final_value=1.0)
    >>> record = WingLiftFit(exact, fit.model(s), fit.model, fit.max_error)
    >>> sorted(record.to_dict()["model"])
    ['amplitudes', 'final_value', 'rates']
    """

    exact: np.ndarray
    fit: np.ndarray
    model: ExponentialModel
    max_error: float


class ConstantsCurves(Record):
    """An exact indicial function against Eq. 15 or 16 with both sets of constants.

    Attributes
    ----------
    exact : ndarray
        Eq. 14 (tail lift) or Eq. 13 (downwash; nan at its pole).
    paper, fitted : ndarray
        Eq. 15 or Eq. 16 with the paper's and with the fitted constants.

    See Also
    --------
    jones_fehlner_indicial_data : Compute them.
    unsteady_ss.paper.plotting.plot_jones_fehlner_indicial : Draw them.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import jones_fehlner_indicial_data
    >>> data = jones_fehlner_indicial_data(n_points=61)
    >>> curves = data.tail_lift
    >>> curves.exact.shape == curves.paper.shape == curves.fitted.shape == (61,)
    True
    """

    exact: np.ndarray
    paper: np.ndarray
    fitted: np.ndarray


class JonesFehlnerIndicialData(Record):
    """Indicial functions of a wing-tail configuration against their fits.

    Attributes
    ----------
    s : ndarray
        Wing half-chords travelled.
    geometry : WingTailGeometry
    singularity : Singularity
        Location and strength of the downwash pole (Eq. 13).
    wing_lift : WingLiftFit
        Eq. 12 and its fit.
    tail_lift, downwash : ConstantsCurves
        Eq. 14 against Eq. 15; Eq. 13 against Eq. 16.
    constants : ConstantsTable
        See :func:`constants_table` (written to JSON on its own, not here).

    See Also
    --------
    jones_fehlner_indicial_data : Compute it.
    unsteady_ss.paper.plotting.plot_jones_fehlner_indicial : Draw it.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import jones_fehlner_indicial_data
    >>> data = jones_fehlner_indicial_data(n_points=61)
    >>> data.singularity.location, data.geometry.aspect_ratio
    (5.29, 6.0)
    """

    s: np.ndarray
    geometry: WingTailGeometry
    singularity: Singularity
    wing_lift: WingLiftFit
    tail_lift: ConstantsCurves
    downwash: ConstantsCurves
    constants: ConstantsTable = not_written()


# --- Fig. 5 ------------------------------------------------------------------

class TailLiftResponse(Record):
    """Tail lift in plunge per angle of attack, ``C_Lt(i omega)/alpha = A + i B``.

    Attributes
    ----------
    A, B : ndarray
        Real and imaginary parts, per rad.

    See Also
    --------
    fig5_data : The responses of Fig. 5.
    unsteady_ss.plunge_tail_lift : Eq. 17.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.figures import TailLiftResponse
    >>> eq17 = us.plunge_tail_lift(np.array([0.0, 0.25]), us.jones_fehlner_example(), "eq17")
    >>> response = TailLiftResponse.of(eq17)
    >>> float(response.A[0]), float(response.B[0])  # quasi-steady at omega = 0
    (1.6815, 0.0)
    """

    A: np.ndarray
    B: np.ndarray

    @classmethod
    def of(cls, response):
        """Build the record of a complex response, ``A + i B``.

        Parameters
        ----------
        response : ndarray of complex
            ``C_Lt / alpha`` at the frequencies.

        Returns
        -------
        TailLiftResponse

        See Also
        --------
        TailLiftResponse.complex : The inverse.

        Examples
        --------
        >>> import numpy as np
        >>> from unsteady_ss.paper.figures import TailLiftResponse
        >>> response = TailLiftResponse.of(np.array([1.5 + 0.25j]))
        >>> response.A, response.B, response.complex
        (array([1.5]), array([0.25]), array([1.5+0.25j]))
        """
        return cls(response.real, response.imag)

    @property
    def complex(self):
        """``A + i B`` (a new array)."""
        return self.A + 1j * self.B


class Fig5Methods(Record):
    """The tail lift in plunge by each method of Fig. 5.

    Attributes
    ----------
    eq17 : TailLiftResponse
        Eq. 17 with the exact Ei term.
    indicial : TailLiftResponse
        The exact indicial functions (Eq. 13-14), Fourier transformed.
    statespace : TailLiftResponse
        The state-space model.
    delay, delay_pade : TailLiftResponse
        The downwash as a pure delay ``l_t/U``, exact and Padé.

    See Also
    --------
    fig5_data : Compute it.
    unsteady_ss.plunge_tail_lift : Each method but the state space.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import fig5_data
    >>> data = fig5_data(n_points=5, orders=())
    >>> [name for name, _ in data.methods.items()]
    ['eq17', 'indicial', 'statespace', 'delay', 'delay_pade']
    """

    eq17: TailLiftResponse
    indicial: TailLiftResponse
    statespace: TailLiftResponse
    delay: TailLiftResponse
    delay_pade: TailLiftResponse

    def items(self):
        """Return the pairs ``(name, TailLiftResponse)`` in the order of the fields.

        Returns
        -------
        tuple of (str, TailLiftResponse)

        See Also
        --------
        fig5_data : The methods of Fig. 5.

        Examples
        --------
        >>> from unsteady_ss.paper.figures import fig5_data
        >>> data = fig5_data(n_points=5, orders=())
        >>> for name, response in data.methods.items():
        ...     print(f"{name:10s} A(0) = {response.A[0]:.3f}")
        eq17       A(0) = 1.681
        indicial   A(0) = 1.681
        statespace A(0) = 1.681
        delay      A(0) = 1.681
        delay_pade A(0) = 1.681
        """
        return tuple((f.name, getattr(self, f.name)) for f in dataclasses.fields(self))


class StateSpaceSummary(Record):
    """The state-space model of Eq. 17.

    Attributes
    ----------
    order : int
        States.
    ei_order : int
        States of its Ei-term model.
    ei_max_error : float
        Relative error of the Ei-term model on its band.
    max_error : float
        ``max |model - Eq. 17| / max |Eq. 17|``.

    See Also
    --------
    fig5_data : Compute it.
    unsteady_ss.plunge_tail_lift_model : The model.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import StateSpaceSummary
    >>> summary = StateSpaceSummary(order=9, ei_order=7, ei_max_error=5.7e-4, max_error=2.8e-4)
    >>> summary.to_dict()["order"]
    9
    """

    order: int
    ei_order: int
    ei_max_error: float
    max_error: float


class ErrorVsOrder(Record):
    """The state-space model's error against the order of its Ei-term model.

    Attributes
    ----------
    ei_order, states : tuple of int
        Ei-term order and total states of each model.
    max_error : ndarray
        ``max |model - Eq. 17| / max |Eq. 17|`` of each.

    See Also
    --------
    fig5_data : Compute it.
    unsteady_ss.paper.plotting.plot_fig5_error_vs_order : Draw it.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import ErrorVsOrder
    >>> study = ErrorVsOrder(ei_order=(1, 2), states=(3, 4), max_error=[0.30, 0.14])
    >>> study.to_dict()
    {'ei_order': [1, 2], 'states': [3, 4], 'max_error': [0.3, 0.14]}
    """

    ei_order: tuple[int, ...]
    states: tuple[int, ...]
    max_error: np.ndarray


class Fig5Data(Record):
    """Fig. 5: tail lift of a wing-tail combination in plunge (Eq. 17).

    Attributes
    ----------
    omega : ndarray
        Reduced frequency, rad per wing half-chord.
    methods : Fig5Methods
    quasisteady : float
        The quasi-steady ``C_Lt/alpha``, per rad.
    statespace : StateSpaceSummary
    indicial_max_error : float
        ``max |indicial - Eq. 17| / max |Eq. 17|``.
    pade_order : int
        Of ``methods.delay_pade``.
    error_vs_order : ErrorVsOrder

    See Also
    --------
    fig5_data : Compute it.
    unsteady_ss.paper.plotting.plot_fig5 : Draw it.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import fig5_data
    >>> data = fig5_data(n_points=5, orders=())
    >>> data.quasisteady, data.pade_order, round(data.indicial_max_error, 3)
    (1.6815, 6, 0.034)
    """

    omega: np.ndarray
    methods: Fig5Methods
    quasisteady: float
    statespace: StateSpaceSummary
    indicial_max_error: float
    pade_order: int
    error_vs_order: ErrorVsOrder


# --- Fig. 6 ------------------------------------------------------------------

class VerificationData(Record):
    """An elevator pulse: the state-space model against Duhamel integration (Eq. 25-28).

    Attributes
    ----------
    time : ndarray
        [s].
    elevator : ndarray
        The pulse [rad].
    q_duhamel_exact, q_duhamel_fitted : ndarray
        Pitch rate [rad/s] by Duhamel integration on the exact indicial
        functions (Eq. 12-14) and on the fitted kernels (Eq. 15-16).
    q_statespace, q_quasisteady : ndarray
        Pitch rate [rad/s] of the unsteady state-space and the quasi-steady model.
    iterations : int
        Relaxation sweeps of the exact Duhamel integration.
    statespace_vs_exact, statespace_vs_fitted, quasisteady_vs_exact : float
        ``max |difference|`` over the peak of ``q_duhamel_exact``.

    See Also
    --------
    fig6_data : Compute it.
    unsteady_ss.integrate_longitudinal : The Duhamel integration.
    unsteady_ss.paper.plotting.plot_verification : Draw it.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss.paper.figures import fig6_data
    >>> data = fig6_data(omega=np.geomspace(0.1, 30.0, 20), timepts=np.linspace(0.0, 2.0, 21),
    ...                  verification_time=1.0, verification_samples=201)
    >>> check = data.verification
    >>> check.iterations, check.statespace_vs_exact < 0.02 < check.quasisteady_vs_exact
    (9, True)
    """

    time: np.ndarray
    elevator: np.ndarray
    q_duhamel_exact: np.ndarray
    q_duhamel_fitted: np.ndarray
    q_statespace: np.ndarray
    q_quasisteady: np.ndarray
    iterations: int
    statespace_vs_exact: float
    statespace_vs_fitted: float
    quasisteady_vs_exact: float


class Fig6Data(ModelComparisonData):
    """Fig. 6: the Navion's pitch rate per elevator, with the pulse check.

    The :func:`unsteady_ss.compare_models` data of the channel, plus the
    elevator-pulse check.

    Attributes
    ----------
    models : dict of str to ChannelResponse
        One per longitudinal model (see :class:`unsteady_ss.ModelComparisonData`).
    output, input : str
        The channel's signal names (``"q"``, ``"elevator"``).
    omega : ndarray
        [rad/s] (derived).
    time : ndarray
        [s] (derived).
    verification : VerificationData
        The elevator-pulse check.
    valid_band : ndarray or None
        ``(0, omega_max)`` [rad/s]: the frequencies the models hold at
        (:func:`unsteady_ss.paper.gust_figures.valid_band`, reduced
        frequency ``k <= 0.5``), within which the plot is drawn; None: the
        whole grid (not written to JSON).

    See Also
    --------
    fig6_data : Compute it.
    unsteady_ss.compare_models : The comparison without the check.
    unsteady_ss.paper.plotting.plot_bode_comparison : Draw it.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss.paper.figures import fig6_data
    >>> data = fig6_data(omega=np.geomspace(0.1, 30.0, 20), timepts=np.linspace(0.0, 2.0, 21),
    ...                  verification_time=1.0, verification_samples=201)
    >>> list(data.models), data["quasisteady"].nstates, data.verification.iterations
    (['unsteady', 'quasisteady', 'quasisteady_alpha_dot'], 4, 9)
    """

    verification: VerificationData
    valid_band: np.ndarray | None = not_written(default=None)


# --- the figure functions ----------------------------------------------------

def fig3_data(s_max=20.0, n_points=401):
    """Compute Fig. 3: Eq. 12 against R. T. Jones's elliptic wings, A = 3 and 6.

    Parameters
    ----------
    s_max : float
        Last wing half-chord travelled (default 20; ``s = 2 U t / c``).
    n_points : int
        Grid size (default 401).

    Returns
    -------
    Fig3Data
        Jones's function under both readings of his time variable (see
        :mod:`unsteady_ss.paper.reference_data`) beside Eq. 12.

    Raises
    ------
    ValueError, TypeError
        For an `s_max` that is not a positive number or an `n_points` below 2.

    See Also
    --------
    unsteady_ss.wing_lift_indicial : Eq. 12.
    unsteady_ss.paper.reference_data.jones_elliptic_wing : Jones's wings.
    unsteady_ss.paper.plotting.plot_fig3 : Draw it.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import fig3_data
    >>> data = fig3_data(n_points=11)
    >>> {k: round(d.jones_mean_chord, 3) for k, d in data.max_abs_difference.items()}
    {'3': 0.066, '6': 0.07}
    """
    s_max = as_positive_scalar(s_max, "s_max")
    n_points = as_int(n_points, "n_points", minimum=2)
    s = np.linspace(0.0, s_max, n_points)
    curves, diffs = {}, {}
    for aspect_ratio in sorted(JONES_ELLIPTIC_COEFFICIENTS):
        key = f"{aspect_ratio:g}"
        eq12 = wing_lift_indicial(s, aspect_ratio)  # Eq. 12
        root = jones_elliptic_wing(aspect_ratio, "root")(s)
        mean = jones_elliptic_wing(aspect_ratio, "mean")(s)
        curves[key] = EllipticWingCurves(eq12, root, mean)
        diffs[key] = JonesDifference(float(np.max(np.abs(eq12 - root))),
                                     float(np.max(np.abs(eq12 - mean))))
    return Fig3Data(s, curves, diffs, JONES_ELLIPTIC_SOURCE)


def jones_fehlner_indicial_data(geometry=JONES_FEHLNER_GEOMETRY, s_max=FIT_WINDOW, n_points=1201,
                                wing_terms=WING_TERMS):
    """Compute the indicial functions of a wing-tail configuration (Eq. 12-14) against their fits.

    Parameters
    ----------
    geometry : WingTailGeometry
        Default: the Jones-Fehlner example (A_w = 6, A_t = 3, c_w/c_t = 2,
        l_t/(c_w/2) = 7.29).
    s_max : float
        Last wing half-chord travelled (default: the constants' fit window, 30).
    n_points : int
        Grid size.
    wing_terms : int
        Exponentials in the wing-lift fit (default 2).

    Returns
    -------
    JonesFehlnerIndicialData
        Eq. 12 and its fit; Eq. 14 against Eq. 15 and Eq. 13 against Eq. 16
        (nan at the pole), each with the paper's and the fitted constants;
        the :func:`constants_table`.

    Raises
    ------
    ValueError, TypeError
        For a `geometry` that is not a WingTailGeometry, or a bad `s_max`,
        `n_points` or `wing_terms` (1 to 8).

    See Also
    --------
    constants_table : The constants alone.
    unsteady_ss.paper.plotting.plot_jones_fehlner_indicial : Draw it.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import jones_fehlner_indicial_data
    >>> data = jones_fehlner_indicial_data(n_points=61)
    >>> float(data.s[-1]), round(data.wing_lift.max_error, 4)
    (30.0, 0.0042)
    """
    as_instance(geometry, "geometry", WingTailGeometry)
    s_max = as_positive_scalar(s_max, "s_max")
    n_points = as_int(n_points, "n_points", minimum=2)
    wing_terms = as_int(wing_terms, "wing_terms", minimum=1, maximum=8)
    s = np.linspace(0.0, s_max, n_points)
    wing_exact = wing_lift_indicial(s, geometry.aspect_ratio, geometry.x0)  # Eq. 12
    wing_fit = fit_exponentials(s, wing_exact, wing_terms, final_value=1.0)
    table = constants_table(geometry, s_max=s_max)
    fitted = table.fitted_constants
    kernel = geometry.downwash()
    return JonesFehlnerIndicialData(
        s=s,
        geometry=geometry,
        singularity=Singularity(kernel.location, kernel.strength),
        wing_lift=WingLiftFit(wing_exact, wing_fit.model(s), wing_fit.model, wing_fit.max_error),
        tail_lift=ConstantsCurves(
            exact=geometry.tail_lift(s),  # Eq. 14
            paper=PAPER_CONSTANTS.tail_lift_model()(s),  # Eq. 15
            fitted=fitted.tail_lift_model()(s),
        ),
        downwash=ConstantsCurves(
            exact=kernel(s),  # Eq. 13
            paper=PAPER_CONSTANTS.downwash_model(geometry.tail_arm, geometry.x0)(s),  # Eq. 16
            fitted=fitted.downwash_model(geometry.tail_arm, geometry.x0)(s),
        ),
        constants=table,
    )


def constants_table(geometry=JONES_FEHLNER_GEOMETRY, s_max=FIT_WINDOW,
                    exclude_halfwidth=EXCLUDE_HALFWIDTH):
    """Tabulate the paper's a, b, f, g, h (Eq. 15-16) beside ours, with the fit errors of both.

    Parameters
    ----------
    geometry : WingTailGeometry
        Default: the Jones-Fehlner example.
    s_max, exclude_halfwidth : float
        The fit and comparison window [wing half-chords] (see
        :func:`unsteady_ss.fit_wing_tail_constants`).

    Returns
    -------
    ConstantsTable
        ``paper``, ``fitted`` (least squares), ``fitted_moments`` (a and
        b by moments), each with its errors; ``window``.

    See Also
    --------
    unsteady_ss.fit_wing_tail_constants : The fit.
    unsteady_ss.constants_fit_errors : The errors of a set of constants.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import constants_table
    >>> table = constants_table()
    >>> round(table.fitted.a, 3), round(table.fitted_moments.a, 3), table.paper.a
    (0.305, 0.342, 0.299)
    """
    fit = fit_wing_tail_constants(geometry, s_max=s_max, exclude_halfwidth=exclude_halfwidth)
    moments = fit_wing_tail_constants(geometry, s_max=s_max, exclude_halfwidth=exclude_halfwidth,
                                      tail_lift_method="moments")
    paper_errors = constants_fit_errors(PAPER_CONSTANTS, geometry, s_max=s_max,
                                        exclude_halfwidth=exclude_halfwidth)
    return ConstantsTable(
        paper=ConstantsRow.of(PAPER_CONSTANTS, paper_errors),
        fitted=ConstantsRow.of(fit.constants, fit.errors),
        fitted_moments=ConstantsRow.of(moments.constants, moments.errors),
        window=FitWindow(s_max, exclude_halfwidth),
        fitted_constants=fit.constants,
    )


def fig5_data(config=None, *, omega_max=EI_BAND[1], n_points=101, ei_rtol=EI_RTOL,
              pade_order=PADE_ORDER, orders=tuple(range(1, 13))):
    """Compute Fig. 5: tail lift of a wing-tail combination in plunge (Eq. 17), ``A + i B``.

    Parameters
    ----------
    config : WingTailConfiguration, optional
        Default :func:`unsteady_ss.jones_fehlner_example` (the paper's constants).
    omega_max : float
        Upper end of the reduced-frequency band [rad per wing half-chord]
        (default 0.5).
    n_points : int
        Frequencies on ``[0, omega_max]``.
    ei_rtol : float
        Tolerance of the state-space model's Ei-term approximation.
    pade_order : int
        Padé order of the delay model.
    orders : sequence of int
        Ei-model orders for the error-against-order study, increasing, each
        >= 1 (empty: no study).

    Returns
    -------
    Fig5Data
        Errors relative to ``max |Eq. 17|`` over the band.

    Raises
    ------
    ValueError, TypeError
        For a bad `omega_max`, `n_points` or `orders` (increasing ints >= 1).

    See Also
    --------
    unsteady_ss.plunge_tail_lift : Eq. 17 and the indicial method.
    unsteady_ss.plunge_tail_lift_model : The state-space model.
    unsteady_ss.paper.plotting.plot_fig5 : Draw it.

    Examples
    --------
    >>> from unsteady_ss.paper.figures import fig5_data
    >>> data = fig5_data(n_points=5, orders=(1, 2))
    >>> data.statespace.order, round(data.statespace.max_error, 5)
    (9, 0.00028)
    """
    config = jones_fehlner_example() if config is None else config
    orders = _ei_orders(orders)  # checked before any work (and a generator read once)
    omega_max = as_positive_scalar(omega_max, "omega_max")
    n_points = as_int(n_points, "n_points", minimum=2)
    band = (0.0, omega_max)
    omega = np.linspace(0.0, omega_max, n_points)
    eq17 = plunge_tail_lift(omega, config, "eq17")
    norm = float(np.max(np.abs(eq17)))
    indicial = plunge_tail_lift(omega, config, "indicial")
    sys = plunge_tail_lift_model(config, time_base="half_chords", ei_rtol=ei_rtol, band=band)
    statespace = np.asarray(sys(1j * omega))[0, 0]  # C_Lt/alpha, half-chord time
    ei_fit = fit_ei_term(config.ei_delay, band=band, rtol=ei_rtol)
    methods = Fig5Methods(
        eq17=TailLiftResponse.of(eq17),
        indicial=TailLiftResponse.of(indicial),
        statespace=TailLiftResponse.of(statespace),
        delay=TailLiftResponse.of(delay_tail_lift(omega, config)),
        delay_pade=TailLiftResponse.of(delay_tail_lift(omega, config, pade_order=pade_order)),
    )
    return Fig5Data(
        omega=omega,
        methods=methods,
        quasisteady=config.quasisteady_tail_lift,
        statespace=StateSpaceSummary(int(sys.nstates), int(ei_fit.order), ei_fit.max_error,
                                     float(np.max(np.abs(statespace - eq17)) / norm)),
        indicial_max_error=float(np.max(np.abs(indicial - eq17)) / norm),
        pade_order=int(pade_order),
        error_vs_order=_error_vs_order(config, band, omega, eq17, orders),
    )


def _ei_orders(orders):
    """`orders` of :func:`fig5_data` as a tuple of increasing ints >= 1 (may be empty)."""
    orders = as_sequence(orders, "orders", "a sequence of integers")
    orders = tuple(as_int(order, "orders", minimum=1) for order in orders)
    if any(b <= a for a, b in zip(orders, orders[1:])):  # a repeat would be a second row
        raise ValueError(f"orders must be increasing, each order once; got {list(orders)}")
    return orders


def _error_vs_order(config, band, omega, eq17, orders):
    """The state-space model's error against its Ei-term order (Fig. 5 study)."""
    norm = float(np.max(np.abs(eq17)))
    ei_order, states, errors = [], [], []
    for order in orders:
        model = plunge_tail_lift_model(config, time_base="half_chords", band=band,
                                       ei_order=order)
        response = np.asarray(model(1j * omega))[0, 0]
        ei_order.append(int(order))
        states.append(int(model.nstates))
        errors.append(float(np.max(np.abs(response - eq17)) / norm))
    return ErrorVsOrder(tuple(ei_order), tuple(states), np.array(errors, dtype=float))


def fig6_data(aircraft=None, *, omega=None, timepts=None, pulse_width=0.1,
              pulse_deg=1.0, verification_time=4.0, verification_samples=2001):
    """Compute Fig. 6: the Navion's pitch rate per elevator, unsteady against quasi-steady.

    Also runs the independent check: an elevator pulse simulated with the
    unsteady state-space model and with the Duhamel integration of Eq. 25-28
    on the exact indicial functions (:func:`unsteady_ss.integrate_longitudinal`),
    and with the fitted kernels (which isolates the realisation error).

    Parameters
    ----------
    aircraft : Aircraft, optional
        Default :func:`unsteady_ss.navion`.
    omega, timepts : array_like, optional
        Frequency grid [rad/s] and impulse-response times [s].
    pulse_width, pulse_deg : float
        Elevator pulse of the check [s], [deg].
    verification_time : float
        Length of the check [s].
    verification_samples : int
        Samples of the check.

    Returns
    -------
    Fig6Data
        The :func:`unsteady_ss.compare_models` data (a
        :class:`~unsteady_ss.ModelComparisonData`), plus the pulse check
        and the models' valid band (:func:`~unsteady_ss.paper.gust_figures.valid_band`,
        the band the gust Bode plot is drawn in too).

    Raises
    ------
    ValueError, TypeError
        For a bad argument, or a pulse that no sample of the check falls in
        (or of zero amplitude).
    RuntimeError
        If the Duhamel integration does not converge.

    See Also
    --------
    unsteady_ss.compare_models : The comparison without the check.
    unsteady_ss.integrate_longitudinal : The Duhamel integration.
    unsteady_ss.paper.plotting.plot_bode_comparison : Draw it.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss.paper.figures import fig6_data
    >>> data = fig6_data(omega=np.geomspace(0.1, 30.0, 20), timepts=np.linspace(0.0, 2.0, 21),
    ...                  verification_time=1.0, verification_samples=201)
    >>> v = data.verification
    >>> round(v.statespace_vs_exact, 2), round(v.quasisteady_vs_exact, 2)
    (0.01, 0.06)
    """
    t = np.linspace(0.0, as_positive_scalar(verification_time, "verification_time"),
                    as_int(verification_samples, "verification_samples", minimum=100))
    pulse_width = as_positive_scalar(pulse_width, "pulse_width")
    pulse_deg = as_finite_scalar(pulse_deg, "pulse_deg")
    # a pulse that no sample falls in (or of zero amplitude) would give zero responses,
    # whose relative differences are 0/0
    if pulse_deg == 0.0:
        raise ValueError("pulse_deg must not be 0: the check compares responses to the pulse")
    if pulse_width < t[1]:
        raise ValueError(f"pulse_width must cover at least one sample of the check (its step "
                         f"is {t[1]:g} s); got {pulse_width!r}")
    pulse = np.where((t > 0) & (t <= pulse_width), np.radians(pulse_deg), 0.0)
    aircraft = navion() if aircraft is None else aircraft
    fits = fit_aerodynamics(aircraft)
    data = compare_models(aircraft, omega=omega, timepts=timepts, fits=fits)
    return Fig6Data(data.models, data.output, data.input,
                    verification=_verification(aircraft, fits, t, pulse),
                    valid_band=valid_band(aircraft))


def _verification(aircraft, fits, t, pulse):
    """The elevator-pulse check of :func:`fig6_data`."""
    exact = integrate_longitudinal(aircraft, t, pulse)
    c = fits.constants
    fitted_kernels = {"wing": fits.wing, "tail": c.tail_lift_model(),
                      "downwash": c.downwash_model(aircraft.airframe.wing_tail_geometry().tail_arm,
                                                   aircraft.airframe.x0)}
    fitted = integrate_longitudinal(aircraft, t, pulse, kernels=fitted_kernels)
    for run, label in ((exact, "exact"), (fitted, "fitted")):
        if not run.converged:
            raise RuntimeError(f"the Duhamel integration ({label} kernels) did not converge in "
                               f"{run.iterations} sweeps")
    unsteady = longitudinal_model(aircraft, "unsteady", fits=fits)
    quasi = longitudinal_model(aircraft, "quasisteady")
    q_ss = control.forced_response(unsteady, t, pulse).outputs[2]
    q_qs = control.forced_response(quasi, t, pulse).outputs[2]
    q_exact = exact.states["q"]
    peak = float(np.max(np.abs(q_exact)))
    return VerificationData(
        time=t,
        elevator=pulse,
        q_duhamel_exact=q_exact,
        q_duhamel_fitted=fitted.states["q"],
        q_statespace=q_ss,
        q_quasisteady=q_qs,
        iterations=exact.iterations,
        statespace_vs_exact=float(np.max(np.abs(q_ss - q_exact)) / peak),
        statespace_vs_fitted=float(np.max(np.abs(q_ss - fitted.states["q"])) / peak),
        quasisteady_vs_exact=float(np.max(np.abs(q_qs - q_exact)) / peak),
    )
