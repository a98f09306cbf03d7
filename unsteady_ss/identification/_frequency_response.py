"""Frequency responses measured from flight data (:func:`estimate_frequency_response`).

Each window length cuts the records into overlapping segments (a Hann
taper, the segment mean removed), spread evenly from a record's first
sample to its last (hops of at most ``(1 - overlap)`` of the window); their Fourier sums at the frequencies
asked for (chirp-z transforms, :func:`~unsteady_ss.identification._fourier.sampled_sums`)
average into the spectral matrix of the inputs and the output (Welch's
method). With the inputs ``x_1 ... x_q`` and the output ``y``, ``S[a, b] =
sum conj(X_a) X_b`` over the segments:

* the response is the least-squares solution ``S_xx H = S_xy``: with
  several correlated inputs this is the multiple-input response of the
  conditioned spectra, each ``H_i`` the effect of ``x_i`` with the other
  inputs' part of it removed (Bendat and Piersol 2010, Ch. 7);
* the coherence of each input is the partial coherence, from the inverse
  ``P = S^-1``: ``gamma^2_iy = |P_iy|^2 / (P_ii P_yy)`` (the ordinary
  coherence ``|S_xy|^2 / (S_xx S_yy)`` for one input); the multiple
  coherence is ``1 - 1 / (S_yy P_yy)`` (Bendat and Piersol 2010, Ch. 7);
* the normalised random error of ``|H_i|`` is ``eps = sqrt(1 - gamma^2) /
  (|gamma| sqrt(2 n_d))`` [RE] (Bendat and Piersol 2010, Ch. 9; for several
  inputs with the partial coherence and ``n_d`` less ``q - 1``), with ``n_d`` the
  equivalent number of independent averages of the overlapped segments
  (Welch 1967: ``n / (1 + 2 sum_k (1 - k/n) rho_k^2)``, ``rho_k`` the
  correlation of the taper with itself ``k`` hops on).

A window of length ``T_w`` resolves frequencies from
:data:`MIN_PERIODS_PER_WINDOW` periods in it, ``omega >= 2 pi n / T_w``.
The composite response (the composite windows of Tischler and Remple
2012) weighs each window's estimate, where it
resolves the frequency, by ``1 / eps^2``; its coherence is the weighted
mean of the windows', and its random error the weighted mean of theirs:
the windows see the same data, their errors are correlated, and this
mean does not claim the smaller error that independent windows would
give.

References
----------
J. S. Bendat and A. G. Piersol, "Random Data", 4th ed., Wiley 2010.
P. D. Welch, "The use of fast Fourier transform for the estimation of power
spectra", IEEE Trans. Audio Electroacoustics 15 (1967) 70-73.
M. B. Tischler and R. K. Remple, "Aircraft and Rotorcraft System
Identification", 2nd ed., AIAA 2012.
"""

from __future__ import annotations

import control
import numpy as np
import scipy.signal

from .._validation import (as_in_interval, as_names, as_positive_scalar, as_sequence,
                           as_sorted_times)
from ._estimator import as_manoeuvres
from ._fourier import sampled_sums

__all__ = ["DEFAULT_FREQUENCIES", "DEFAULT_WINDOW_SHARES", "ERROR_FLOOR", "MIN_PERIODS_PER_WINDOW",
           "MIN_SEGMENTS", "estimate_frequency_response"]

#: A window resolves the frequencies of at least this many periods in it.
MIN_PERIODS_PER_WINDOW = 2.0

#: The default window lengths, as shares of the shortest record (the longest
#: gives four segments overlapped by half).
DEFAULT_WINDOW_SHARES = (0.4, 0.2, 0.1)

#: Points of the default frequency grid (log-spaced from the longest
#: window's lowest frequency to half the Nyquist frequency).
DEFAULT_FREQUENCIES = 100

#: Fewest equivalent averages of a window (Welch's, less ``q - 1`` for ``q``
#: inputs) for it to be used: fewer make the spectral matrix (near) singular,
#: the coherence 1 whatever the noise.
MIN_SEGMENTS = 2

#: The composite's weights ``1 / eps^2`` take eps no smaller than this
#: (noise-free data have eps = 0).
ERROR_FLOOR = 1e-12


def estimate_frequency_response(data, input, output, omega=None, *, windows=None, overlap=0.5):
    """Return the measured frequency response of `output` to `input`, with coherence and error.

    Overlapped, tapered segments of several window lengths give each a
    spectral estimate; their composite is the response returned (the
    module notes). With several inputs, each input's response is
    conditioned on the others (the multiple-input response).

    Parameters
    ----------
    data : FlightData or sequence of FlightData
        The manoeuvres (of one sample interval); their segments average.
        The inputs are taken as recorded (a record's ``input_delays`` are
        not applied): the measured response includes a delay.
    input : str or sequence of str
        The input(s), all used together.
    output : str or sequence of str
        The output(s); each is estimated on its own.
    omega : array_like, optional
        Frequencies [rad/s], strictly increasing, each at least the
        lowest of the longest window used (``2 pi MIN_PERIODS_PER_WINDOW / T_w``)
        and below the Nyquist frequency. Default:
        :data:`DEFAULT_FREQUENCIES` log-spaced from there to half the
        Nyquist frequency.
    windows : sequence of float, optional
        Window lengths [s], each within the shortest record; default
        :data:`DEFAULT_WINDOW_SHARES` of the shortest record. A window
        of fewer than ``MIN_SEGMENTS + q - 1`` equivalent averages (``q``
        the inputs; the module notes) is not used.
    overlap : float
        Share of a window that the next segment overlaps, in [0, 0.9].

    Returns
    -------
    control.FrequencyResponseData
        Outputs by inputs, at `omega`, named as in the data. It carries
        the attributes ``coherence`` (shape ``(outputs, inputs, K)``, the
        partial coherence with several inputs), ``multiple_coherence``
        (``(outputs, K)``), ``random_error`` (``(outputs, inputs, K)``, the
        normalised random error of the magnitude) and ``windows`` (the
        window lengths used [s]). They are the object's own attributes:
        ``copy.copy``, ``copy.deepcopy`` and pickling keep them;
        arithmetic on the response (``2 * frd``, ``feedback``) makes a new
        object without them.

    Raises
    ------
    TypeError
        For data that are not FlightData, names that are not str.
    ValueError
        For an unknown signal, records of different sample intervals,
        windows longer than a record or that give too few segments, a
        frequency below the lowest of the longest window used or beyond the
        Nyquist frequency, an overlap out of range, a record too short for
        the default grid, inputs whose spectral matrix is singular (an
        input never excited, or collinear inputs).

    See Also
    --------
    plot_measured_response : the response with its coherence, against models.
    fourier_transform : the finite Fourier integrals of a record.
    multisine : inputs designed for it.

    Examples
    --------
    A first-order lag ``1 / (s + 1)`` driven by noise, measured without
    noise: coherence 1, the response that of the lag.

    >>> import control, numpy as np
    >>> import unsteady_ss as us
    >>> t = np.arange(0.0, 200.0, 0.05)
    >>> u = np.random.default_rng(0).standard_normal(t.size)
    >>> y = control.forced_response(control.tf([1], [1, 1]), t, u).outputs
    >>> data = us.FlightData(t, {"u": u}, {"y": y})
    >>> frd = us.estimate_frequency_response(data, "u", "y", [0.5, 1.0, 2.0])
    >>> bool(np.all(frd.coherence > 0.99))
    True
    >>> bool(np.allclose(frd.frequency_response([1.0]).magnitude, 1 / np.sqrt(2), rtol=0.03))
    True
    """
    records = _records(data)
    inputs = list(as_names([input] if isinstance(input, str) else input, "input",
                           choices=tuple(records[0].inputs), nonempty=True))
    outputs = list(as_names([output] if isinstance(output, str) else output, "output",
                            choices=tuple(records[0].outputs), nonempty=True))
    for k, rec in enumerate(records[1:], 1):
        as_names(inputs, f"input (inputs of data[{k}])", choices=tuple(rec.inputs))
        as_names(outputs, f"output (outputs of data[{k}])", choices=tuple(rec.outputs))
    dt = records[0].dt
    overlap = as_in_interval(overlap, "overlap", 0.0, 0.9)
    lengths = _windows(windows, records, dt)
    dofs = {w: _averages(records, w, overlap, dt) - (len(inputs) - 1) for w in lengths}
    used = [w for w in lengths if dofs[w] >= MIN_SEGMENTS]
    if not used:
        raise ValueError(f"windows {[round(w, 6) for w in lengths]} give too few segments "
                         f"({MIN_SEGMENTS} + {len(inputs) - 1} equivalent averages at least "
                         "for this many inputs): shorten them or raise the overlap")
    lowest = 2 * np.pi * MIN_PERIODS_PER_WINDOW / max(used)
    nyquist = np.pi / dt
    if omega is None and lowest >= nyquist / 2:
        raise ValueError(f"data: the longest window used ({max(used):g} s) resolves from "
                         f"{lowest:.4g} rad/s, above half the Nyquist frequency "
                         f"({nyquist / 2:.4g} rad/s), where the default grid ends: the record "
                         "is too short for it; give omega, or longer windows and records")
    if omega is None:
        omega = np.geomspace(lowest, nyquist / 2, DEFAULT_FREQUENCIES)
    omega = as_sorted_times(omega, "omega", min_length=1)
    if omega[0] < lowest * (1 - 1e-12) or omega[-1] > nyquist:
        raise ValueError(f"omega must be within [{lowest:.4g}, {nyquist:.4g}] rad/s (two periods "
                         f"in the longest window used, {max(used):g} s, to the Nyquist "
                         f"frequency); got [{omega[0]:g}, {omega[-1]:g}]")
    try:
        estimates = [_window_estimate(records, inputs, outputs, omega, w, overlap, dofs[w])
                     for w in used]
    except np.linalg.LinAlgError:
        raise ValueError(f"input {inputs}: the inputs' spectral matrix is singular (an input "
                         "without excitation at some of omega, or inputs that move together: "
                         "one is a linear combination of the others); give inputs with "
                         "excitation of their own") from None
    response, coherence, multiple, error = _composite(estimates, used, omega)
    frd = control.FrequencyResponseData(response, omega, inputs=inputs, outputs=outputs)
    frd.coherence, frd.multiple_coherence, frd.random_error = coherence, multiple, error
    frd.windows = tuple(used)
    return frd


def _records(data):
    """`data` as a list of FlightData of one sample interval."""
    records = as_manoeuvres(data, distinct=False)
    dt = records[0].dt
    for k, rec in enumerate(records[1:], 1):
        if not np.isclose(rec.dt, dt, rtol=1e-9, atol=0.0):
            raise ValueError(f"data[{k}] has the sample interval {rec.dt!r} s, data[0] {dt!r} s: "
                             "the manoeuvres must share one")
    return records


def _windows(windows, records, dt):
    """The window lengths [s], each of whole samples, within the shortest record."""
    shortest = min(rec.time[-1] - rec.time[0] for rec in records)
    if windows is None:
        return [share * shortest for share in DEFAULT_WINDOW_SHARES]
    given = [windows] if np.ndim(windows) == 0 else as_sequence(
        windows, "windows", "a length [s] or a list of lengths", nonempty=True)
    values = [as_positive_scalar(w, "windows") for w in given]
    for w in values:
        as_in_interval(w, "windows", 4 * dt, shortest, detail="[s] (four samples to the "
                       "shortest record)")
    return values


def _segments(length, overlap, dt):
    """A window's samples and largest hop [samples]."""
    n = int(round(length / dt)) + 1
    return n, max(1, int(round(n * (1 - overlap))))


def _starts(size, n, hop):
    """The first samples of the segments of `n` samples that cover a record of `size`: as
    few as hops of at most `hop` need from its first sample to its last, evenly spread
    (a record's end is never left out)."""
    count = -(-(size - n) // hop) + 1
    return np.round(np.linspace(0, size - n, count)).astype(int)


def _averages(records, length, overlap, dt):
    """The equivalent number of independent averages of a window over the records."""
    n, hop = _segments(length, overlap, dt)
    taper = scipy.signal.windows.hann(n)
    return sum(_equivalent_averages(taper, _starts(rec.time.size, n, hop)) for rec in records)


def _window_estimate(records, inputs, outputs, omega, length, overlap, dof):
    """One window's response, partial and multiple coherences, random errors (`dof`: its
    equivalent averages less ``q - 1``, :func:`_averages`)."""
    dt = records[0].dt
    n, hop = _segments(length, overlap, dt)
    taper = scipy.signal.windows.hann(n)
    sums = 0.0
    for rec in records:
        starts = _starts(rec.time.size, n, hop)
        signals = np.stack([rec.inputs[k] for k in inputs] + [rec.outputs[k] for k in outputs])
        segments = signals[:, starts[:, None] + np.arange(n)]  # (signals, segments, n)
        segments = (segments - segments.mean(axis=-1, keepdims=True)) * taper
        x = sampled_sums(segments, dt, omega)  # (signals, segments, K)
        sums = sums + np.einsum("ask,bsk->kab", np.conj(x), x)  # S[a, b] = sum conj(X_a) X_b
    q = len(inputs)
    response, coherence, error = [], [], []
    multiple = []
    for j in range(len(outputs)):
        pick = list(range(q)) + [q + j]
        s = sums[:, pick][:, :, pick]  # (K, q + 1, q + 1)
        h = np.linalg.solve(s[:, :q, :q], s[:, :q, q:])[:, :, 0]  # S_xx H = S_xy
        p = np.linalg.inv(s)
        diagonal = np.real(np.einsum("kii->ki", p))
        partial = np.clip(np.abs(p[:, :q, q]) ** 2 / (diagonal[:, :q] * diagonal[:, [q]]), 0, 1)
        response.append(h.T)
        coherence.append(partial.T)
        multiple.append(np.clip(1 - 1 / (np.real(s[:, q, q]) * diagonal[:, q]), 0, 1))
        # [RE]: Bendat and Piersol's random error of |H|, with the partial coherence
        error.append(np.sqrt(1 - partial.T) / np.sqrt(np.maximum(partial.T, 1e-300) * 2 * dof))
    return np.array(response), np.array(coherence), np.array(multiple), np.array(error)


def _equivalent_averages(taper, starts):
    """Welch's (1967) equivalent number of independent averages of segments at `starts`.

    ``K^2 / sum_ij rho(s_i - s_j)^2``, ``rho(d)`` the correlation of the taper
    with itself `d` samples on (0 from its length on): Welch's ``K / (1 + 2
    sum_k (1 - k/K) rho_k^2)`` for segments one hop apart, and exact for the
    starts as spread (a sample more or less between some).
    """
    energy = taper @ taper
    lags = np.abs(starts[:, None] - starts[None, :])
    unique, index = np.unique(lags, return_inverse=True)
    rho = np.array([taper[d:] @ taper[:taper.size - d] / energy if d < taper.size else 0.0
                    for d in unique])
    return starts.size ** 2 / np.sum(rho[index] ** 2)


def _composite(estimates, lengths, omega):
    """The windows' estimates weighted by 1 / eps^2 where each resolves the frequency."""
    total = [0.0, 0.0, 0.0, 0.0]
    weights_sum = 0.0
    for (response, coherence, multiple, error), length in zip(estimates, lengths):
        resolves = omega >= 2 * np.pi * MIN_PERIODS_PER_WINDOW / length * (1 - 1e-12)
        weight = resolves / np.maximum(error, ERROR_FLOOR) ** 2
        for i, value in enumerate((response, coherence, error)):
            total[i] = total[i] + weight * value
        total[3] = total[3] + weight.mean(axis=1) * multiple
        weights_sum = weights_sum + weight
    response, coherence, error = (t / weights_sum for t in total[:3])
    multiple = total[3] / weights_sum.mean(axis=1)
    return response, coherence, multiple, error
