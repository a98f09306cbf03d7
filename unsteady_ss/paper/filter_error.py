"""Data behind ``results.json["filter_error"]``: output error against filter error in turbulence.

Computing only. The Navion (``navion()``, the quasi-steady longitudinal
model, ``alpha`` and ``q`` measured with 0.1 deg and 0.2 deg/s of white
sensor noise, 30 s at 50 Hz, two 3-2-1-1 elevator inputs of 2 deg) flies
through Dryden turbulence of RMS ``sigma_w = 1.5 m/s`` and scale length
``L = 533 m`` (MIL-F-8785C at 1524 m), its gust velocity drawn by
:func:`~unsteady_ss.turbulence` (which samples the Dryden autocorrelation
exactly: no shaping filter) and fed to the model's gust input. On each
seed's record four derivatives (``Cmq``, ``Cmde``, ``CLa_t``, ``Czde``) are
estimated from 0.8 times their truth by

- :func:`~unsteady_ss.output_error`: no process noise in its model, so its
  residuals carry the gust response: biased estimates, bounds too narrow;
- :func:`~unsteady_ss.filter_error` with the gust as its process noise: the
  Dryden filter (:class:`~unsteady_ss.DrydenFilterBuilder`, ``L`` fixed) on
  the gust input, ``sigma_w`` estimated with the derivatives, the filter's
  state starting in its stationary distribution (the default start of
  :class:`~unsteady_ss.ShapingFilter`: each record starts inside a gust).

A second case has white process noise of known intensity on the states
(``F_alpha = 0.01 rad/sqrt(s)``, ``F_q = 0.04 rad/s/sqrt(s)``, the same
sensors and inputs, sampled exactly: ``Q`` by Van Loan's matrix
exponential; the responses by the first-order-hold simulator), estimated by :func:`~unsteady_ss.filter_error` with
``process_noise`` on ``alpha`` and ``q``: ``F`` against its truth.

Per case, method and parameter the Monte-Carlo (:func:`~unsteady_ss.monte_carlo`
over the seeds ``0 .. runs - 1``) gives the mean error over the mean
Cramér-Rao bound (``bias_over_crb``), the mean error over its own standard
error (``bias_t``: beyond 3, a bias the runs resolve) and the scatter over
the mean bound (``scatter_over_crb``: 1 when the bounds are honest).
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import scipy.linalg

from .._record import Record
from .._validation import as_int
from ..aero import turbulence
from ..aircraft import DrydenFilterBuilder, LongitudinalModel, navion
from ..identification import (
    FlightData,
    ShapingFilter,
    filter_error,
    monte_carlo,
    multistep,
    output_error,
)
from ..lti import simulate

__all__ = ["FILTER_ERROR_RUNS", "FilterErrorResults", "FilterErrorRow", "TurbulenceCase",
           "filter_error_results"]

#: Monte-Carlo runs per case and method of the main job (some 20 s on two
#: workers): the scatter of a scatter/CRB ratio over 50 runs is about 0.1.
FILTER_ERROR_RUNS = 50
#: RMS gust velocity [m/s] and scale length [m] of the turbulence
#: (MIL-F-8785C, moderate, at 1524 m).
SIGMA_W, LENGTH_SCALE = 1.5, 533.0
#: White process noise ``F_ii`` of the second case: alpha [rad/sqrt(s)], q [rad/s/sqrt(s)].
WHITE_NOISE = {"alpha": 0.01, "q": 0.04}
#: The estimated derivatives.
NAMES = ("Cmq", "Cmde", "CLa_t", "Czde")
#: Sensor noise standard deviations of alpha and q [rad, rad/s].
SENSOR_STD = (np.radians(0.1), np.radians(0.2))
#: Record length and sample interval [s].
DURATION, DT = 30.0, 0.02
#: The start of every fit, as a share of the truth.
START_SHARE = 0.8


class FilterErrorRow(Record):
    """One parameter of one method over the Monte-Carlo runs: error and scatter against the CRB.

    Attributes
    ----------
    true : float
        The value the records were simulated with.
    mean : float
        The mean estimate of the converged runs.
    mean_crb : float
        The mean Cramér-Rao bound the method claims.
    sample_std : float
        The scatter of the estimates.
    bias_over_crb : float
        ``(mean - true) / mean_crb``.
    bias_t : float
        ``(mean - true) / (sample_std / sqrt(n))``: beyond 3, a bias the runs resolve.
    scatter_over_crb : float
        ``sample_std / mean_crb``: 1 for honest bounds.
    rms_error_over_crb : float
        The RMS error of the estimates about the truth over ``mean_crb``:
        how far one estimate is off, in the bounds it claims.
    n : int
        Converged runs.

    See Also
    --------
    FilterErrorResults : holds them.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> from unsteady_ss.paper.filter_error import FilterErrorRow
    >>> row = FilterErrorRow.of(SimpleNamespace(true=1.0, mean=1.1, mean_cr_std=0.1,
    ...                                         sample_std=0.2, n=25), [0.9, 1.3])
    >>> round(row.bias_over_crb, 6), round(row.bias_t, 6), round(row.scatter_over_crb, 6)
    (1.0, 2.5, 2.0)
    >>> round(row.rms_error_over_crb, 6)  # sqrt((0.1^2 + 0.3^2) / 2) / 0.1
    2.236068
    """

    true: float
    mean: float
    mean_crb: float
    sample_std: float
    bias_over_crb: float
    bias_t: float
    scatter_over_crb: float
    rms_error_over_crb: float
    n: int

    @classmethod
    def of(cls, summary, estimates):
        """Return the row of a :class:`~unsteady_ss.ParameterSummary` with its truth.

        Parameters
        ----------
        summary : ParameterSummary
            With ``true`` set.
        estimates : sequence of float
            The converged runs' estimates.

        Returns
        -------
        FilterErrorRow

        See Also
        --------
        unsteady_ss.MonteCarloResult : its ``summary``.

        Examples
        --------
        >>> from types import SimpleNamespace
        >>> from unsteady_ss.paper.filter_error import FilterErrorRow
        >>> FilterErrorRow.of(SimpleNamespace(true=0.0, mean=0.0, mean_cr_std=1.0,
        ...                                   sample_std=1.0, n=2), [-1.0, 1.0]).scatter_over_crb
        1.0
        """
        error = summary.mean - summary.true
        rms = np.sqrt(np.mean((np.asarray(estimates, float) - summary.true) ** 2))
        return cls(true=summary.true, mean=summary.mean, mean_crb=summary.mean_cr_std,
                   sample_std=summary.sample_std, bias_over_crb=error / summary.mean_cr_std,
                   bias_t=error / (summary.sample_std / np.sqrt(summary.n)),
                   scatter_over_crb=summary.sample_std / summary.mean_cr_std,
                   rms_error_over_crb=rms / summary.mean_cr_std, n=summary.n)


class FilterErrorResults(Record):
    """``results.json["filter_error"]``: output error against filter error in turbulence.

    Attributes
    ----------
    aircraft : str
    runs : int
        Seeds per case (``0 .. runs - 1``).
    sigma_w, length_scale : float
        The turbulence's RMS [m/s] and scale length [m].
    white_noise : dict of str to float
        ``F_ii`` of the white-noise case.
    turbulence : dict of str to dict of str to FilterErrorRow
        ``{"output_error" | "filter_error": {parameter: row}}`` in Dryden
        turbulence; the filter error's rows include ``sigma_w``.
    white : dict of str to dict of str to FilterErrorRow
        The same in white process noise; the filter error's rows include
        ``F[alpha]`` and ``F[q]``.
    failures : dict of str to int
        Runs that did not converge, per ``"case/method"``.

    See Also
    --------
    filter_error_results : computes it.
    unsteady_ss.paper.results.Results : the whole of results.json.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.filter_error import FilterErrorResults
    >>> [f.name for f in dataclasses.fields(FilterErrorResults)][:3]
    ['aircraft', 'runs', 'sigma_w']
    """

    aircraft: str
    runs: int
    sigma_w: float
    length_scale: float
    white_noise: dict[str, float]
    turbulence: dict[str, dict[str, FilterErrorRow]]
    white: dict[str, dict[str, FilterErrorRow]]
    failures: dict[str, int]


class TurbulenceCase:
    """The records and estimates of the study: a picklable estimate function per method.

    Parameters
    ----------
    method : {"output_error", "filter_error"}
        The estimator.
    noise : {"turbulence", "white"}
        Dryden turbulence on the gust input, or white process noise on alpha and q.

    See Also
    --------
    filter_error_results : runs it over the seeds.

    Examples
    --------
    >>> from unsteady_ss.paper.filter_error import TurbulenceCase
    >>> case = TurbulenceCase("filter_error", "turbulence")
    >>> data = case.record(0)
    >>> data.time.size, sorted(data.outputs)
    (1500, ['alpha', 'q'])
    >>> fit = case(0)  # sigma_w and the derivatives, with their bounds
    >>> fit.success, sorted(fit.params)
    (True, ['CLa_t', 'Cmde', 'Cmq', 'Czde', 'sigma_w'])
    """

    def __init__(self, method, noise):
        self.method, self.noise = method, noise
        self.model = LongitudinalModel(navion(), "quasisteady")
        self.truth = self.model.values(list(NAMES))

    def record(self, seed):
        """Return seed `seed`'s record: the model's alpha and q in the case's noise, measured.

        Parameters
        ----------
        seed : int
            Of the turbulence (or process noise) and, plus 1000, of the sensor noise.

        Returns
        -------
        FlightData

        See Also
        --------
        unsteady_ss.turbulence : the gust velocity.

        Examples
        --------
        >>> from unsteady_ss.paper.filter_error import TurbulenceCase
        >>> TurbulenceCase("output_error", "white").record(3).dt
        0.02
        """
        t = np.arange(0.0, DURATION, DT)
        de = (multistep(t, "3211", 0.5, np.radians(2.0), start=1.0)
              + multistep(t, "3211", 0.5, -np.radians(2.0), start=12.0))
        if self.noise == "turbulence":
            w = turbulence(t, SIGMA_W, LENGTH_SCALE, self.model.aircraft.condition.airspeed,
                           seed=seed).outputs[0]
            sys = self.model.statespace(["alpha", "q"], gust=True)
            y = simulate(sys.A, sys.B, sys.C, sys.D, np.column_stack([de, w]), DT)
        else:
            sys = self.model.statespace(["alpha", "q"])
            y = simulate(sys.A, sys.B, sys.C, sys.D, de, DT) + _white_response(sys, t, seed)
        z = y + np.array(SENSOR_STD) * np.random.default_rng(1000 + seed).standard_normal(y.shape)
        return FlightData(t, {"elevator": de}, {"alpha": z[:, 0], "q": z[:, 1]})

    def __call__(self, seed):
        """Estimate from seed `seed`'s record: the derivatives and the noise, with their bounds.

        Parameters
        ----------
        seed : int
            The record's (:meth:`record`).

        Returns
        -------
        OutputErrorResult or types.SimpleNamespace
            Output error's result, or the filter-error estimates as
            ``params``, ``std`` (the derivatives and ``sigma_w`` or
            ``F[alpha]``, ``F[q]``), ``success`` and ``message``, for
            :func:`~unsteady_ss.monte_carlo`.

        See Also
        --------
        unsteady_ss.filter_error : the estimator.

        Examples
        --------
        >>> from unsteady_ss.paper.filter_error import TurbulenceCase
        >>> sorted(TurbulenceCase("filter_error", "white")(0).params)[-2:]
        ['F[alpha]', 'F[q]']
        """
        start = {k: START_SHARE * v for k, v in self.truth.items()}
        data = self.record(seed)
        if self.method == "output_error":
            return output_error(self.model.builder(list(NAMES)), start, data)
        if self.noise == "turbulence":
            gust = ShapingFilter(DrydenFilterBuilder(self.model.aircraft, LENGTH_SCALE),
                                 {"sigma_w": 1.0})
            fit = filter_error(self.model.builder(list(NAMES), gust=True), start, data,
                               input_noise={"w_gust": gust})
            noise = {"sigma_w": fit.input_noise["w_gust"]["sigma_w"]}
        else:
            fit = filter_error(self.model.builder(list(NAMES)), start, data,
                               process_noise={"alpha": 0.005, "q": 0.02})
            noise = {f"F[{k}]": v for k, v in fit.process_noise.items()}
        params = {**fit.params, **noise}
        return SimpleNamespace(params=params, std={k: fit.std[k] for k in params},
                               success=fit.success, message=fit.message)


def _white_response(sys, t, seed):
    """The outputs' response to white noise ``F w`` on alpha and q, by the exact recursion.

    ``Q = int_0^dt exp(A s) F F^T exp(A^T s) ds`` by Van Loan's matrix
    exponential (C. F. Van Loan, IEEE Trans. Autom. Control 23, 1978).
    """
    a = np.asarray(sys.A)
    n = a.shape[0]
    ff = np.zeros((n, n))
    for k, f in WHITE_NOISE.items():
        i = list(sys.state_labels).index(k)
        ff[i, i] = f**2
    block = scipy.linalg.expm(np.block([[-a, ff], [np.zeros((n, n)), a.T]]) * DT)
    phi = block[n:, n:].T
    q = phi @ block[:n, n:]
    vals, vecs = np.linalg.eigh(0.5 * (q + q.T))
    root = vecs * np.sqrt(np.clip(vals, 0.0, None))
    w = np.random.default_rng(seed).standard_normal((t.size, n))
    x = np.zeros((t.size, n))
    for k in range(1, t.size):
        x[k] = phi @ x[k - 1] + root @ w[k]
    return x @ np.asarray(sys.C).T


def filter_error_results(runs=FILTER_ERROR_RUNS, *, workers=None, progress=False):
    """Compute ``results.json["filter_error"]``: the Monte-Carlo of both cases and methods.

    Parameters
    ----------
    runs : int, optional
        Seeds per case (default :data:`FILTER_ERROR_RUNS`), >= 2.
    workers : int, optional
        Processes of :func:`~unsteady_ss.monte_carlo` (0: serial).
    progress : bool, optional
        Report the runs' progress.

    Returns
    -------
    FilterErrorResults

    See Also
    --------
    TurbulenceCase : the records and the estimates.

    Examples
    --------
    >>> from unsteady_ss.paper.filter_error import filter_error_results
    >>> res = filter_error_results(3, workers=0)
    >>> sorted(res.turbulence["filter_error"])
    ['CLa_t', 'Cmde', 'Cmq', 'Czde', 'sigma_w']
    >>> sorted(res.white["filter_error"])[:2]
    ['CLa_t', 'Cmde']
    """
    runs = as_int(runs, "runs", minimum=2)
    tables, failures = {}, {}
    for noise in ("turbulence", "white"):
        tables[noise] = {}
        for method in ("output_error", "filter_error"):
            case = TurbulenceCase(method, noise)
            truth = {**case.truth, "sigma_w": SIGMA_W,
                     **{f"F[{k}]": v for k, v in WHITE_NOISE.items()}}
            study = monte_carlo(case, range(runs), workers=workers, progress=progress,
                                truth={k: v for k, v in truth.items()
                                       if k in _reported(method, noise)})
            done = [r for r in study.runs if r.success]
            tables[noise][method] = {k: FilterErrorRow.of(s, [r.params[k] for r in done])
                                     for k, s in study.summary.items()}
            failures[f"{noise}/{method}"] = sum(not r.success for r in study.runs)
    return FilterErrorResults(aircraft=navion().name, runs=runs, sigma_w=SIGMA_W,
                              length_scale=LENGTH_SCALE, white_noise=dict(WHITE_NOISE),
                              turbulence=tables["turbulence"], white=tables["white"],
                              failures=failures)


def _reported(method, noise):
    """The parameters a method reports in a case: the derivatives and its noise."""
    if method == "output_error":
        return list(NAMES)
    return [*NAMES, *(["sigma_w"] if noise == "turbulence" else
                      [f"F[{k}]" for k in WHITE_NOISE])]
