"""Fit diagnostics, output by output: is each channel fitted, or fitted away?

An estimate can converge and still be wrong because one channel is not
what the model says it is (a sensor's sign, its trim offset, a drift):
the likelihood then gives that channel a large noise variance and weights
it out, and the other channels carry the estimate. :func:`fit_diagnostics`
measures, for every output, how its residual ``v = z - y`` (``z``
measured, ``y`` fitted) looks at the estimate, as SIDPAC and FVSysID
report it (Klein & Morelli, "Aircraft System Identification", AIAA 2006,
Ch. 5 and 6; Jategaonkar, "Flight Vehicle System Identification", 2nd ed.,
AIAA 2015, Ch. 4 and 11):

* the residual's mean and its standard error, which accounts for the
  residual's autocorrelation by the effective sample size
  ``N_eff = N / (1 + 2 sum_k rho_k)`` (the sample autocorrelations summed
  from lag 1 up to the lag before the first that is not positive; Bayley &
  Hammersley, J. R. Stat. Soc. B 8(2), 1946; the variance of the mean of a
  stationary sequence);
* the fit error (RMS residual) against the noise standard deviation and
  against the measured signal's RMS about its mean;
* Theil's inequality coefficient ``U = rms(v) / (rms(z) + rms(y))``;
* the residual autocorrelation to :data:`MAX_LAG` lags and the Ljung-Box
  whiteness test (Ljung & Box, Biometrika 65(2), 297-303, 1978);
* the shares of the residual sum of squares carried by a constant and by
  a straight-line trend (least squares per manoeuvre);
* the share of the information each output carries.

The kernel takes arrays only (measured, fitted and residual samples, noise
variances, the diagonal of each output's information matrix), so every
estimator reuses it. :func:`channel_faults` reads a
:class:`FitDiagnostics` by the rules that make a fit fail, naming the
channel and the likely cause.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy import fft, special

from .._frozen import ReadOnlyDict
from .._optional import optional_module
from .._record import Record

__all__ = [
    "COLOURED_P",
    "DOMINANT_SHARE",
    "FLIPPED_CORRELATION",
    "MAX_LAG",
    "MAX_NOISE_TO_SIGNAL",
    "TREND_FRACTION",
    "FitDiagnostics",
    "channel_faults",
    "coloured_everywhere",
    "fit_diagnostics",
]

#: The other cause of a residual's offset or trend that the messages name.
_SLOW_GUST = ("or slow turbulence the model lacks leaves one (filter_error with a Dryden "
              "ShapingFilter on the gust input models it)")
#: Lags of the residual autocorrelation kept and tested (Ljung-Box): about
#: 20 lags is the usual choice for records of a hundred samples and more
#: (Box, Jenkins & Reinsel, "Time Series Analysis", 4th ed., 2008, Sec.
#: 8.2.2); fewer for a shorter record (at most a quarter of its samples).
MAX_LAG = 20

#: A residual whose constant and straight-line trend (least squares, per
#: manoeuvre) carry more than this share of its sum of squares is
#: dominated by them: a fit's noise is then mostly the offset or the drift
#: the model does not have. Honest fits, model mismatch included (a
#: quasi-steady model of unsteady data), stay below 0.01 (0.006 at most
#: over the Navion's four model cases, three inputs, three seeds and six
#: output sets); a 1 g trim on a load factor of 0.05 g RMS carries 1.00, an
#: angle-of-attack drift of 0.02 deg/s over 30 s carries 0.98.
DOMINANT_SHARE = 0.5

#: The trend, not the constant, is named as the cause when the slope
#: carries at least this fraction of what constant and line explain: a
#: ramp from zero over the record puts 1/4 of its square in the slope and
#: 3/4 in its mean, a pure offset none.
TREND_FRACTION = 0.2

#: A channel is weighted out when its RMS residual exceeds this multiple of
#: the measured signal's RMS about its mean: the fit is clearly worse than
#: the measured mean (``R^2 < -0.21``), so the estimated noise exceeds the
#: signal and the channel carries next to no information. Not 1: a channel
#: of noise alone, the model's response buried in it, has a ratio within a
#: few 1/N of 1 (that is too little excitation, not a channel the model
#: runs against); honest fits stay below 0.97, a sign-flipped accelerometer
#: gives 1.98.
MAX_NOISE_TO_SIGNAL = 1.1

#: A weighted-out channel whose measured signal correlates with the fitted
#: one below this (about their means) runs against the model: a sign
#: convention flipped (a correlation of -0.5 is far beyond chance for any
#: record of more than a few tens of samples).
FLIPPED_CORRELATION = -0.5

#: Ljung-Box p-value below which an output's residuals are coloured beyond
#: doubt: when every output's are, the estimate warns of unmodelled dynamics,
#: an input delay or process noise (a record of white noise on the right
#: model falls below it once in a thousand per output).
COLOURED_P = 1e-3

#: Smallest sample variance counted as a varying signal (a constant
#: residual or measurement has no autocorrelation or correlation).
_TINY = 1e-300


class FitDiagnostics(Record):
    """How well an estimate fits each output: residual statistics by output.

    Every mapping is keyed by output, in the order of `outputs`; a
    statistic "over all manoeuvres" pools their samples, each manoeuvre
    about its own mean where a mean is removed.

    Attributes
    ----------
    outputs : tuple of str
        The outputs, in order.
    samples : int
        Samples per output, over all manoeuvres (``N``).
    mean : mapping of str to float
        Mean residual ``mean(v)``, ``v = z - y`` (in the output's units).
    mean_std : mapping of str to float
        Its standard error, ``sqrt(sum_j N_j^2 s_j^2 / N_eff,j) / N`` over
        the manoeuvres ``j`` (``s_j`` the residual's standard deviation
        there): for white residuals ``s / sqrt(N)``.
    effective_samples : mapping of str to float
        The effective sample size of the mean, ``sum_j N_eff,j`` with
        ``N_eff = N / (1 + 2 sum_k rho_k)``, the sample autocorrelations
        ``rho_k`` summed from lag 1 to the lag before the first that is not
        positive (clipped to ``[1, N]``; Bayley & Hammersley 1946).
    rms_error : mapping of str to float
        The fit error, ``sqrt(mean v^2)``.
    noise_std : mapping of str to float
        The estimator's noise standard deviation.
    fit_to_noise : mapping of str to float
        ``rms_error / noise_std`` [-]: 1 for output error, whose noise
        variance is the residual's mean square.
    signal_rms : mapping of str to float
        The measured signal's RMS about its mean (each manoeuvre's).
    noise_to_signal : mapping of str to float
        ``rms_error / signal_rms`` [-]: below 1 when the fit is better than
        the measured mean (``R^2 = 1 - noise_to_signal^2``); inf for a
        constant measured signal with a residual.
    theil : mapping of str to float
        Theil's inequality coefficient ``rms(v) / (rms(z) + rms(y))`` [-]
        (RMS about zero): 0 for a perfect fit, 1 at worst.
    correlation : mapping of str to float
        Correlation of the measured with the fitted signal about their
        means [-] (NaN if either is constant).
    constant_share : mapping of str to float
        The share of the residual sum of squares carried by each
        manoeuvre's residual mean, ``sum_j N_j mean_j^2 / sum v^2`` [-].
    trend : mapping of str to float
        The residual's slope against time, the least-squares line with one
        intercept per manoeuvre and a common slope (output units per s).
    trend_share : mapping of str to float
        The share of the residual sum of squares carried by each
        manoeuvre's own least-squares slope (beyond its mean) [-].
    ljung_box : mapping of str to float
        Ljung-Box statistic ``Q = sum_j N_j (N_j + 2) sum_{k=1}^{L}
        rho_k^2 / (N_j - k)`` over the manoeuvres [-].
    ljung_box_p : mapping of str to float
        Its p-value, ``scipy.stats.chi2.sf(Q, sum_j L_j)``: the chance of
        a Q at least this large for white residuals (no degrees of freedom
        are taken for the estimated parameters).
    likelihood_share : mapping of str to float
        The share of the information the output carries [-]: with the
        information matrix ``M = sum_i M_i`` summed over outputs ``i``
        (``M_i = sum_k S_ik^T S_ik / R_i``) scaled to unit diagonal, output
        ``i``'s share of its trace, ``mean_p M_i[p, p] / M[p, p]`` over the
        parameters ``p`` the outputs inform. The shares sum to 1; a
        channel weighted out carries about 0.
    biased : tuple of str
        The outputs whose bias was estimated (their residual mean is then
        zero by construction).
    max_lag : int
        The lags ``L`` of `acf` and of the Ljung-Box test (fewer for a
        manoeuvre of fewer than ``4 L`` samples).
    acf : tuple of mapping of str to ndarray
        Per manoeuvre, the residual autocorrelation at lags ``0..L``
        (about the manoeuvre's mean; 1 at lag 0, 0 for a constant residual).
    manoeuvre_samples : tuple of int
        Per manoeuvre, its samples ``N_j``.
    manoeuvre_mean : tuple of mapping of str to float
        Per manoeuvre, the residual mean.
    manoeuvre_trend : tuple of mapping of str to float
        Per manoeuvre, the residual's least-squares slope (units per s).
    manoeuvre_ljung_box_p : tuple of mapping of str to float
        Per manoeuvre, the Ljung-Box p-value.

    See Also
    --------
    OutputErrorResult : holds them as ``result.diagnostics``.
    plot_residual_acf : draws `acf` with the whiteness band.
    output_error : fails a fit whose channel is dominated by an offset or a
        trend, or weighted out.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper import experiment
    >>> data = experiment.simulate_flight_data(us.navion(), aerodynamics="quasisteady")
    >>> builder = us.LongitudinalModel(us.navion(), "quasisteady").builder()
    >>> res = us.output_error(builder, {"Cmq": -15.0, "Cmde": -1.1}, data)
    >>> d = res.diagnostics
    >>> d.outputs, round(sum(d.likelihood_share.values()), 12)
    (('u', 'alpha', 'q', 'theta'), 1.0)
    >>> {k: round(v, 2) for k, v in d.noise_to_signal.items()}  # below 1: each fitted
    {'u': 0.2, 'alpha': 0.89, 'q': 0.61, 'theta': 0.84}
    >>> bool(abs(d.mean["q"]) < 3 * d.mean_std["q"]), round(d.ljung_box_p["q"], 2)
    (True, 0.9)
    """

    outputs: tuple[str, ...]
    samples: int
    mean: dict[str, float]
    mean_std: dict[str, float]
    effective_samples: dict[str, float]
    rms_error: dict[str, float]
    noise_std: dict[str, float]
    fit_to_noise: dict[str, float]
    signal_rms: dict[str, float]
    noise_to_signal: dict[str, float]
    theil: dict[str, float]
    correlation: dict[str, float]
    constant_share: dict[str, float]
    trend: dict[str, float]
    trend_share: dict[str, float]
    ljung_box: dict[str, float]
    ljung_box_p: dict[str, float]
    likelihood_share: dict[str, float]
    biased: tuple[str, ...]
    max_lag: int
    acf: tuple[dict[str, np.ndarray], ...]
    manoeuvre_samples: tuple[int, ...]
    manoeuvre_mean: tuple[dict[str, float], ...]
    manoeuvre_trend: tuple[dict[str, float], ...]
    manoeuvre_ljung_box_p: tuple[dict[str, float], ...]

    def to_pandas(self):
        """Return the statistics over all manoeuvres as a ``pandas.DataFrame`` (needs pandas).

        Returns
        -------
        pandas.DataFrame
            Indexed by output, one column per statistic over all
            manoeuvres (``mean``, ``mean_std``, ..., ``likelihood_share``)
            and ``biased`` (bool); the per-manoeuvre fields are not in it.

        Raises
        ------
        ImportError
            If pandas is not installed.

        See Also
        --------
        OutputErrorResult.fit_statistics : the table of the parameters.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> from unsteady_ss.paper import experiment
        >>> data = experiment.simulate_flight_data(us.navion(), aerodynamics="quasisteady")
        >>> builder = us.LongitudinalModel(us.navion(), "quasisteady").builder()
        >>> res = us.output_error(builder, {"Cmq": -15.0, "Cmde": -1.1}, data)
        >>> frame = res.diagnostics.to_pandas()
        >>> frame.index.tolist(), float(frame.loc["q", "fit_to_noise"])
        (['u', 'alpha', 'q', 'theta'], 1.0)
        """
        pandas = optional_module("pandas")
        columns = {name: [getattr(self, name)[k] for k in self.outputs] for name in _COLUMNS}
        columns["biased"] = [k in self.biased for k in self.outputs]
        return pandas.DataFrame(columns, index=pandas.Index(list(self.outputs), name="output"))


#: The fields of :class:`FitDiagnostics` over all manoeuvres, its frame's columns.
_COLUMNS = ("mean", "mean_std", "effective_samples", "rms_error", "noise_std", "fit_to_noise",
            "signal_rms", "noise_to_signal", "theil", "correlation", "constant_share", "trend",
            "trend_share", "ljung_box", "ljung_box_p", "likelihood_share")


class _Columns(NamedTuple):
    """The statistics of manoeuvres' columns (one output of one manoeuvre each), as arrays.

    Axes ``(manoeuvre, output)`` but where said; `acf` per manoeuvre.
    """

    samples: np.ndarray  # (manoeuvre,) N_j
    lags: np.ndarray  # (manoeuvre,)
    time_moment: np.ndarray  # (manoeuvre,) sum (t - mean t)^2
    acf: list  # per manoeuvre, (output, lags + 1): lags 0..lags, each row read-only
    mean: np.ndarray  # the residual's mean
    variance: np.ndarray  # about the mean
    effective: np.ndarray  # effective sample size of the mean
    ljung_box: np.ndarray
    slope: np.ndarray  # least-squares slope [units per s]
    time_product: np.ndarray  # sum (t - mean t)(v - mean v)
    square: np.ndarray  # sum v^2
    spread_z: np.ndarray  # sum (z - mean z)^2
    spread_y: np.ndarray  # sum (y - mean y)^2
    product: np.ndarray  # sum (z - mean z)(y - mean y)
    power_z: np.ndarray  # sum z^2
    power_y: np.ndarray  # sum y^2


def fit_diagnostics(times, measured, fitted, residuals, noise, information, outputs, biased=(),
                    max_lag=MAX_LAG):
    """The :class:`FitDiagnostics` of an estimate (arrays trusted: checked by the estimator).

    Parameters
    ----------
    times : sequence of ndarray (N_j,)
        Each manoeuvre's sample times [s].
    measured, fitted, residuals : sequence of ndarray (N_j, n_out)
        Each manoeuvre's measured outputs ``z``, model outputs ``y`` and
        residuals (``z - y`` for output error; an estimator's innovations
        otherwise).
    noise : ndarray (n_out,)
        The noise variances.
    information : ndarray (n_out, n_par)
        The diagonal of each output's information matrix,
        ``sum_k S_ik[p]^2 / R_i`` over the samples ``k`` of every
        manoeuvre (``S_ik`` the sensitivity of output ``i``), for the
        parameters ``p`` whose shares are measured.
    outputs : sequence of str
        Output names, in order.
    biased : sequence of str
        The outputs whose bias was estimated.
    max_lag : int
        Lags of the autocorrelation and the Ljung-Box test.

    Returns
    -------
    FitDiagnostics
    """
    c = _grouped_columns(times, measured, fitted, residuals, max_lag)
    n_samples = int(c.samples.sum())
    square = c.square.sum(axis=0)
    spread_z, spread_y = c.spread_z.sum(axis=0), c.spread_y.sum(axis=0)
    rms = np.sqrt(square / n_samples)
    signal = np.sqrt(spread_z / n_samples)
    scale = (np.sqrt(c.power_z.sum(axis=0) / n_samples)
             + np.sqrt(c.power_y.sum(axis=0) / n_samples))
    with np.errstate(invalid="ignore", divide="ignore"):
        correlation = np.where((spread_z > _TINY) & (spread_y > _TINY),
                               c.product.sum(axis=0) / np.sqrt(spread_z * spread_y), np.nan)
        to_signal = np.where(signal > 0, rms / signal, np.where(rms > 0, np.inf, 0.0))
        theil = np.where(scale > 0, rms / scale, 0.0)
    pooled = _pooled(c, square)
    # the chi-square survival function (scipy.stats.chi2.sf's own kernel, without its
    # argument handling); the pooled Q of independent records adds
    p_values = special.chdtrc(c.lags[:, None], c.ljung_box)
    p_pooled = special.chdtrc(c.lags.sum(), c.ljung_box.sum(axis=0))

    def by_output(values):  # as the record holds it
        return ReadOnlyDict(zip(outputs, np.asarray(values, dtype=float).tolist(), strict=True))

    def by_manoeuvre(values):  # (manoeuvre, output)
        return [ReadOnlyDict(zip(outputs, row, strict=True)) for row in values.tolist()]

    return FitDiagnostics(
        outputs=outputs, samples=n_samples,
        mean=by_output(pooled["mean"]), mean_std=by_output(pooled["mean_std"]),
        effective_samples=by_output(pooled["effective"]),
        rms_error=by_output(rms), noise_std=by_output(np.sqrt(noise)),
        fit_to_noise=by_output(rms / np.sqrt(noise)), signal_rms=by_output(signal),
        noise_to_signal=by_output(to_signal), theil=by_output(theil),
        correlation=by_output(correlation),
        constant_share=by_output(pooled["constant_share"]),
        trend=by_output(pooled["trend"]), trend_share=by_output(pooled["trend_share"]),
        ljung_box=by_output(c.ljung_box.sum(axis=0)), ljung_box_p=by_output(p_pooled),
        likelihood_share=by_output(likelihood_shares(information)),
        biased=tuple(k for k in outputs if k in set(biased)), max_lag=int(max_lag),
        acf=[dict(zip(outputs, acf, strict=True)) for acf in c.acf],
        manoeuvre_samples=c.samples.tolist(),
        manoeuvre_mean=by_manoeuvre(c.mean), manoeuvre_trend=by_manoeuvre(c.slope),
        manoeuvre_ljung_box_p=by_manoeuvre(p_values))


def likelihood_shares(information):
    """Each output's share of the trace of the unit-diagonal information matrix.

    Parameters
    ----------
    information : ndarray (n_out, n_par)
        The diagonal of each output's information matrix.

    Returns
    -------
    ndarray (n_out,)
        ``mean_p information[i, p] / sum_i information[i, p]`` over the
        parameters some output informs (all zero if none does).
    """
    total = information.sum(axis=0)
    alive = total > 0
    if not np.any(alive):
        return np.zeros(information.shape[0])
    return np.mean(information[:, alive] / total[alive], axis=1)


def _grouped_columns(times, measured, fitted, residuals, max_lag):
    """The :class:`_Columns` of all manoeuvres, neighbours of as many samples at once.

    Each column's statistics are its own: one call for all manoeuvres of
    the same length (a frequency-domain fit's real and imaginary parts).
    """
    groups, j, n_out = [], 0, residuals[0].shape[1]
    while j < len(times):
        k = j + 1
        while k < len(times) and times[k].size == times[j].size:
            k += 1
        # one column per row, part after part: measured, fitted, residual rows
        rows = np.vstack([a.T for arrays in (measured, fitted, residuals) for a in arrays[j:k]])
        groups.append(_columns(np.repeat(np.vstack(times[j:k]), n_out, axis=0), rows, max_lag))
        j = k

    def joined(name):  # each group's values (part, output)
        blocks = [np.reshape(g[name], (-1, n_out)) for g in groups]
        return blocks[0] if len(blocks) == 1 else np.concatenate(blocks, axis=0)

    parts = [g["acf"].shape[0] // n_out for g in groups]
    return _Columns(
        samples=np.repeat([g["samples"] for g in groups], parts),
        lags=np.repeat([g["lags"] for g in groups], parts),
        time_moment=joined("time_moment")[:, 0],
        acf=[_read_only(a) for p, g in zip(parts, groups)
             for a in np.reshape(g["acf"], (p, n_out, -1))],
        **{name: joined(name) for name in _Columns._fields[4:]})


def _read_only(array):
    """Each row of `array` (output, lags + 1): its own read-only copy."""
    rows = []
    for row in array:
        row = row.copy()
        row.flags.writeable = False
        rows.append(row)
    return rows


def _columns(time, rows, max_lag):
    """The statistics of each column, its measured, fitted and residual samples `rows`.

    `rows` is ``(3 columns, N)``: every column's measured samples ``z``, then
    its fitted ``y``, then its residuals ``v``; `time` ``(columns, N)`` their
    times. Each column's statistics are its own (one FFT of all residuals for
    the autocorrelations, :func:`autocorrelation`), by the names of
    :class:`_Columns` (`samples` and `lags` numbers).
    """
    n, m = rows.shape[1], rows.shape[0] // 3
    means = rows.mean(axis=1)
    centred_all = rows - means[:, None]
    spread = np.sum(centred_all ** 2, axis=1)  # z, y, v about their means
    power = np.sum(rows ** 2, axis=1)
    mean, centred = means[2 * m:], centred_all[2 * m:]
    acf = autocorrelation(centred)  # (column, N)
    lags = int(max(1, min(max_lag, n // 4)))
    positive = acf[:, 1:] > 0
    # the first lag whose rho <= 0 (all lags positive: every one)
    stops = np.where(positive.all(axis=1), positive.shape[1], np.argmin(positive, axis=1))
    summed = np.where(np.arange(1, n)[None, :] <= stops[:, None], acf[:, 1:], 0.0).sum(axis=1)
    k = np.arange(1, lags + 1)
    ljung_box = n * (n + 2) * np.sum(acf[:, 1:lags + 1] ** 2 / (n - k), axis=1)
    tc = time - time.mean(axis=1)[:, None]
    moment = np.sum(tc ** 2, axis=1)
    product = np.sum(tc * centred, axis=1)
    slope = np.divide(product, moment, out=np.zeros_like(product), where=moment > 0)
    return {"samples": n, "mean": mean, "variance": spread[2 * m:] / n,
            "effective": np.clip(n / (1.0 + 2.0 * summed), 1.0, n), "acf": acf[:, :lags + 1],
            "ljung_box": ljung_box, "lags": lags, "slope": slope, "time_moment": moment,
            "time_product": product, "square": power[2 * m:], "spread_z": spread[:m],
            "spread_y": spread[m:2 * m], "power_z": power[:m], "power_y": power[m:2 * m],
            "product": np.sum(centred_all[:m] * centred_all[m:2 * m], axis=1)}


def autocorrelation(centred):
    """The sample autocorrelation ``rho_k = sum_t c_t c_{t+k} / sum_t c_t^2`` at every lag.

    The biased estimator (divided by ``N``, not ``N - k``), as the
    Ljung-Box test and the variance of the mean take it; by FFT, zero-padded
    to at least ``2 N`` so that no lag wraps. A constant residual (no
    variance) has 1 at lag 0 and 0 elsewhere. `centred` is one residual
    ``(N,)`` or one per row ``(n_out, N)``.
    """
    n = centred.shape[-1]
    size = fft.next_fast_len(2 * n, real=True)
    spectrum = np.fft.rfft(centred, size)
    acov = np.atleast_2d(np.fft.irfft(spectrum.real ** 2 + spectrum.imag ** 2, size)[..., :n])
    flat = ~(acov[:, 0] > _TINY)
    rho = acov / np.where(flat, 1.0, acov[:, 0])[:, None]
    rho[flat] = 0.0
    rho[flat, 0] = 1.0
    return rho.reshape(centred.shape)


def _pooled(c, square):
    """Each output's statistics over all manoeuvres (arrays by output), from :class:`_Columns`."""
    n_total = c.samples.sum()
    samples, moment = c.samples[:, None], c.time_moment.sum()
    mean_var = np.sum(samples ** 2 * c.variance / c.effective, axis=0) / n_total ** 2
    constant = np.sum(samples * c.mean ** 2, axis=0)
    trend = np.sum(c.slope ** 2 * c.time_moment[:, None], axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return {"mean": np.sum(samples * c.mean, axis=0) / n_total, "mean_std": np.sqrt(mean_var),
                "effective": c.effective.sum(axis=0),
                "constant_share": np.where(square > 0, constant / square, 0.0),
                "trend_share": np.where(square > 0, trend / square, 0.0),
                "trend": c.time_product.sum(axis=0) / moment if moment > 0
                else np.zeros_like(square)}


def coloured_everywhere(diagnostics, skip=()):
    """A warning when every output's residuals are coloured (Ljung-Box p < :data:`COLOURED_P`), or None.

    Parameters
    ----------
    diagnostics : FitDiagnostics
    skip : sequence of str
        Outputs not judged: those fitted to rounding (their residuals are
        rounding, coloured whatever the model).

    Returns
    -------
    str or None
    """
    p = [v for k, v in diagnostics.ljung_box_p.items() if k not in skip]
    if not p or not all(v < COLOURED_P for v in p):
        return None
    return (f"the residuals are coloured on every output (Ljung-Box p < {COLOURED_P:g}): "
            "unmodelled dynamics, an input delay not given (FlightData(input_delays=...)) or "
            "process noise (turbulence; filter_error models it) are in them, and the "
            "Cramer-Rao bounds understate the scatter (result.std_corrected, of "
            "OutputErrorOptions(colored_residuals=True), allows for the colour)")


def channel_faults(diagnostics, units=None, skip=()):
    """The messages of the channels whose fit is not credible, one per channel.

    In order of the rules, the first that holds names the cause:

    1. the residual's constant and trend carry more than
       :data:`DOMINANT_SHARE` of its sum of squares (the constant not
       counted for an output whose bias is estimated): a constant offset,
       or a trend when the slope carries at least :data:`TREND_FRACTION`
       of what the two explain;
    2. the fit error exceeds :data:`MAX_NOISE_TO_SIGNAL` times the measured
       signal's RMS about its mean (the channel weighted out), with a
       flipped sign suspected when measured and fitted signals correlate
       below :data:`FLIPPED_CORRELATION`.

    Parameters
    ----------
    diagnostics : FitDiagnostics
        Of the estimate.
    units : mapping of str to str, optional
        The unit of each output, printed with its numbers (else the
        numbers are in the output's units, and the message says so).
    skip : collection of str
        Outputs not judged (fitted to rounding: noise-free data).

    Returns
    -------
    list of str
        ``"<output>: <cause>: <remedy>"`` per failing channel.
    """
    faults = []
    for k in diagnostics.outputs:
        if k in skip:
            continue
        unit = None if units is None else units.get(k)
        message = _offset_or_trend(diagnostics, k, unit) or _weighted_out(diagnostics, k, unit)
        if message:
            faults.append(message if unit else f"{message} (values in the output's units)")
    return faults


def _amount(value, unit):
    """`value` to three significant digits, with its unit if known."""
    return f"{value:#.3g} {unit}" if unit else f"{value:#.3g}"


def _offset_or_trend(d, k, unit):
    """The message of rule 1 for output `k`, or None."""
    constant = 0.0 if k in d.biased else d.constant_share[k]
    explained = constant + d.trend_share[k]
    if not explained > DOMINANT_SHARE:
        return None
    share = f"{explained:.0%} of its residual sum of squares"
    if d.trend_share[k] >= TREND_FRACTION * explained:
        rate = f"{unit}/s" if unit else "per s"
        return (f"{k}: a trend of {d.trend[k]:#.3g} {rate} in the residual ({share}): detrend "
                f"the channel or check the sensor for a drift; {_SLOW_GUST}")
    return (f"{k}: a constant {_amount(d.mean[k], unit)} offset ({share}): estimate a bias "
            f"(Nuisance(output_bias=[{k!r}]); in an identify file, [nuisance] output_bias = "
            f"[\"{k}\"]) or subtract the trim; {_SLOW_GUST}")



def _weighted_out(d, k, unit):
    """The message of rule 2 for output `k`, or None."""
    if not d.noise_to_signal[k] > MAX_NOISE_TO_SIGNAL:
        return None
    message = (f"{k}: its estimated noise ({_amount(d.noise_std[k], unit)}) exceeds its signal "
               f"({_amount(d.signal_rms[k], unit)} RMS about its mean): the fit is worse than "
               f"the mean and the channel is weighted out ({d.likelihood_share[k]:.1%} of the "
               "information)")
    if d.correlation[k] < FLIPPED_CORRELATION:
        message += (f"; it runs against the model (correlation {d.correlation[k]:.2f}): a sign "
                    "convention flipped?")
    return message
