"""The filter-error method's checks of an estimate, on its innovations.

The linear (:mod:`~unsteady_ss.identification._filter_error`) and the
nonlinear (:mod:`~unsteady_ss.identification._nonlinear_filter`) filters
end in the same records: the fit diagnostics of the innovations
(:class:`~unsteady_ss.identification.FitDiagnostics`, with each output's
noise the sample-weighted mean of the innovation variances ``diag B``) and
:func:`~unsteady_ss.output_error`'s checks of the result (channels not
fitted, outliers), both computed here once. The floor of the
signal-to-noise ratio is not applied: a record dominated by process noise
is the method's case.

On noise-free data (the iteration's :data:`~._gauss_newton.EXACT_FIT`)
the innovations identify the model but not the noise: the likelihood
falls without end as ``F`` and ``R`` go to 0, and their information comes
from ``B`` alone. :func:`filter_covariance` then bounds the model's and
the nuisance entries by their own block of the information (``F`` and
``R`` held at the values the iteration stopped at), ``F`` and ``R``
NaN, and :data:`NOISE_FREE` says so among the result's warnings.
"""

import numpy as np

from ._diagnostics import channel_faults, fit_diagnostics
from ._gauss_newton import fits_to_rounding, is_singular, signal_rms
from ._statistics import Statistics, not_identified, outlier_counts, signal_to_noise, verdict

__all__ = ["FILTER_FAILS_AT_START", "NOISE_FREE", "SIMULATION_NOT_FINITE", "filter_covariance",
           "innovation_diagnostics", "innovation_verdict", "lost_noise"]

#: The refusal of start values at which the filter fails (both filters, Eq. 6 and 17).
FILTER_FAILS_AT_START = ("initial: the filter fails at the start values (an unstable or diverging "
                         "model, or a Riccati equation without a solution); start elsewhere")

#: The refusal of start values whose simulation, which starts the measurement noise, is not finite.
SIMULATION_NOT_FINITE = ("initial: the model's simulation at the start values is not finite (a "
                         "model that diverges over the record, or matrices or functions that give "
                         "NaN or inf), so the measurement noise cannot start from its residuals; "
                         "start elsewhere")

#: The warning of a filter-error estimate on noise-free data.
NOISE_FREE = ("noise-free data: the innovations reproduce the data to rounding, which "
              "identifies the model but not the process noise F or the measurement noise R "
              "(the likelihood falls without end as both go to 0); their estimates are where "
              "the iteration stopped, their bounds NaN, the model's bounds those with F and R "
              "held there")


def filter_covariance(info, n_model, exact):
    """Return the covariance of a filter-error estimate from its information matrix.

    ``M^-1``; on noise-free data (`exact`, the iteration's exact fit) the
    inverse of the block of the first `n_model` entries (the model's and
    the nuisance entries) there, NaN on the noise entries ``F_ii`` and
    ``sqrt(R_ii)``, which the data do not identify.

    Parameters
    ----------
    info : ndarray (n, n)
        The information matrix at the estimate (Eq. 9 of ``_filter_error``).
    n_model : int
        The entries before the noise entries.
    exact : bool
        Whether the iteration ended on the exact fit.

    Returns
    -------
    ndarray (n, n)

    Raises
    ------
    numpy.linalg.LinAlgError
        For a singular matrix (or block).
    """
    if not exact:
        return np.linalg.inv(info)
    cov = np.full(info.shape, np.nan)
    cov[:n_model, :n_model] = np.linalg.inv(info[:n_model, :n_model])
    return cov


def innovation_diagnostics(times, measured, result, sensitivities, shown, outputs, biased):
    """The diagnostics of the innovations and each output's noise variance.

    Parameters
    ----------
    times, measured : sequence of ndarray
        Each manoeuvre's sample times ``(N_j,)`` and measured outputs ``(N_j, n_out)``.
    result : sequence of (ndarray, ndarray)
        Each manoeuvre's innovations ``(N_j, n_out)`` and their covariance ``B``.
    sensitivities : sequence of ndarray or None
        Each manoeuvre's innovation sensitivities ``(N_j, n_out, n_vector)``;
        None where the filter fails beside the estimate (no diagnostics).
    shown : sequence of int
        The entries of the vector whose shares of the information are measured.
    outputs, biased : sequence of str
        The outputs, and those whose bias is estimated.

    Returns
    -------
    (FitDiagnostics or None, ndarray)
        The diagnostics, and the noise variances ``(n_out,)``.
    """
    variances = np.array([np.diag(b) for _, b in result])
    samples = np.array([nu.shape[0] for nu, _ in result])
    noise = samples @ variances / samples.sum()
    if sensitivities is None:
        return None, noise
    information = sum(np.einsum("kip,kip->ip", s[:, :, shown], s[:, :, shown]) / np.diag(b)[:, None]
                      for s, (_, b) in zip(sensitivities, result, strict=True))
    innovations = [nu for nu, _ in result]
    fitted = [z - nu for z, nu in zip(measured, innovations, strict=True)]
    return fit_diagnostics(times, measured, fitted, innovations, noise, information, outputs,
                           biased), noise


def innovation_verdict(problem, result, cov, noise, diagnostics, vector, success, message,
                       exact):
    """``output_error``'s checks of the result on the innovations: ``(success, message,
    warnings, std, corr)``.

    `problem` gives the measured records ``z``, the ``outputs``, their
    ``units`` by name and the ``options``; `noise` holds the variances of
    :func:`innovation_diagnostics`; `diagnostics` may be None (not formed),
    then no channel is checked. An `exact` fit (noise-free data) that
    succeeds carries :data:`NOISE_FREE` among its warnings.
    """
    measured, outputs = problem.z, problem.outputs
    std = np.sqrt(np.diag(cov))
    corr = cov / np.outer(std, std)
    innovations = [nu for nu, _ in result]
    fitted = [z - nu for z, nu in zip(measured, innovations, strict=True)]
    rounding = fits_to_rounding(noise, signal_rms(measured))
    checked = Statistics(
        cov=cov, std=std, corr=corr, std_corrected=None,
        signal_to_noise=signal_to_noise(fitted, noise, outputs),
        outliers=outlier_counts(innovations, noise, rounding, outputs), singular=False,
        n_residuals=int(sum(nu.size for nu in innovations)))
    faults = [] if diagnostics is None else channel_faults(
        diagnostics, problem.units,
        skip=[k for k, fits in zip(outputs, rounding, strict=True) if fits])
    success, message, warnings = verdict(success, message, checked, vector, 0.0,
                                         problem.options.max_outlier_fraction, faults)
    if exact and success:
        warnings.append(NOISE_FREE)
    return success, message, warnings, std, corr


def lost_noise(info, labels, n_model):
    """What a singular information matrix means for a filter's iteration: ``(lost, stop)``.

    `lost` is the estimator's verdict (:func:`~._statistics.not_identified`),
    None where `info` is regular; `stop` whether the iteration ends there: only
    if the first `n_model` entries' own block (the model's and the nuisance
    parameters') is singular too. Noise-free data lose F and R alone, and the
    iteration goes on to the exact fit.
    """
    if not is_singular(info):
        return None, False
    return not_identified(info, labels), bool(is_singular(info[:n_model, :n_model]))
