"""Input design in the frequency domain: multisines and frequency sweeps.

A multisine is a sum of harmonics of the record's fundamental ``2 pi / T``
(``T = N dt``, the record of ``N`` samples taken as one period), each of
equal power. With several inputs each input has harmonics of its own,
dealt out in turn over the band (input ``i`` takes every ``m``-th harmonic
from the ``i``-th): the inputs are then orthogonal over the period, in
time and in frequency, so that one manoeuvre excites several controls at
once and their effects stay apart (Morelli 2003). The phases set the peak
of the sum for its power: Schroeder's phases (Schroeder 1970) give a low
peak in closed form; the optimised phases start there and minimise a
high-order norm of the signal (the norm tends to its peak) by BFGS
(:func:`scipy.optimize.minimize`). The peak for the power is the relative
peak factor [RPF] (Morelli 2003): ``RPF = (max u - min u) / (2 sqrt(2)
rms(u))``, 1 for a single sine. Each input is then shifted in time,
within its period, by whole samples to start at its sample nearest zero
(Morelli 2003: the inputs start near zero, no step into a manoeuvre flown
from trim): the samples are a circular shift of the design's, so its
harmonics, their powers and its sampled peak factor are the design's. A
shift by a fraction of a sample would start at an exact zero but move
the samples on the waveform, and with harmonics near the Nyquist
frequency change the sampled peak factor (up to twice).

Sweeps (:func:`frequency_sweep`) are :func:`scipy.signal.chirp` signals,
their frequency linear or exponential in time over the band.

References
----------
M. R. Schroeder, "Synthesis of low-peak-factor signals and binary sequences
with low autocorrelation", IEEE Trans. Information Theory 16 (1970) 85-89.
E. A. Morelli, "Multiple input design for real-time parameter estimation in
the frequency domain", 13th IFAC Symposium on System Identification, 2003.
V. Klein and E. A. Morelli, "Aircraft System Identification", AIAA 2006, Ch. 9.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import scipy.optimize
import scipy.signal

from .._record import Record
from .._validation import (
    as_choice,
    as_flag,
    as_float_array,
    as_in_interval,
    as_names,
    as_positive_scalar,
    as_sorted_times,
    as_uniform_times,
)

__all__ = ["MULTISINE_FORMAT", "MULTISINE_PHASES", "Multisine", "PEAK_NORM_ORDER", "SWEEPS",
           "frequency_sweep", "multisine", "relative_peak_factor"]

#: Format tag of :meth:`Multisine.to_dict`.
MULTISINE_FORMAT = "unsteady_ss.Multisine/1"

#: The phase choices of :func:`multisine`.
MULTISINE_PHASES = ("optimized", "schroeder")

#: The kinds of :func:`frequency_sweep`, as :func:`scipy.signal.chirp` names them.
SWEEPS = ("linear", "logarithmic")

#: Order ``p`` of the norm ``(mean u^p)^(1/p)`` that the optimised phases
#: minimise: high enough to follow the peak (within 5 % of it for a
#: multisine of a few hundred samples), low enough to stay smooth.
PEAK_NORM_ORDER = 32


class Multisine(Record, format=MULTISINE_FORMAT):
    """A designed multisine: each input's samples, harmonics, phases and relative peak factor.

    Attributes
    ----------
    time : ndarray, shape (N,)
        The sample times [s].
    inputs : dict of str -> ndarray (N,)
        The input histories by name [the input's unit], peak ``amplitude``.
    frequencies : dict of str -> ndarray
        Each input's harmonics [rad/s]: multiples of ``2 pi / (N dt)``.
    phases : dict of str -> ndarray
        The phase [rad] of each harmonic: ``u = A sum_k cos(omega_k (t -
        t_0) + phi_k) / peak``.
    relative_peak_factor : dict of str -> float
        ``(max u - min u) / (2 sqrt(2) rms(u))`` of each input's samples.

    See Also
    --------
    multisine : designs one.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> ms = us.multisine(np.arange(0.0, 10.0, 0.05), ["u"], (1.0, 6.0), 0.1, phases="schroeder")
    >>> us.Multisine.from_dict(ms.to_dict()) == ms
    True
    """

    time: np.ndarray
    inputs: dict[str, np.ndarray]
    frequencies: dict[str, np.ndarray]
    phases: dict[str, np.ndarray]
    relative_peak_factor: dict[str, float]


def multisine(timepts, inputs, band, amplitude, *, phases="optimized", zero_start=True):
    """Return orthogonal multisines for `inputs`, each on its own harmonics in `band`.

    The harmonics ``k 2 pi / T`` (``T = N dt``, the whole record one
    period) within `band` are dealt out in turn to the inputs; each input
    is the equal-power sum of its harmonics with Schroeder's phases or
    phases optimised for a low relative peak factor (the module notes),
    scaled to the peak `amplitude`.

    Parameters
    ----------
    timepts : array_like, shape (N,)
        Uniformly spaced sample times [s].
    inputs : sequence of str
        The input names, in the order the harmonics are dealt.
    band : (float, float)
        The lowest and the highest frequency [rad/s], ``0 < low < high <=
        pi / dt``; they must hold at least one harmonic per input.
    amplitude : float or dict of str -> float
        The peak ``max |u|`` of each input (> 0; one for all, or by name).
    phases : {"optimized", "schroeder"}
        Schroeder's phases ``phi_k = -pi k^2 / M`` (``k = 1 ... M``, an
        input's ``M`` harmonics), or those phases optimised (default).
    zero_start : bool
        Shift each input in time by whole samples to start at its sample
        nearest zero (default; the phases become ``phi_k + omega_k tau``,
        ``tau`` that sample's time, and the samples are a circular shift
        of the design's: the same peak factor). It starts within about
        ``|u'| dt`` of zero; its last sample is ``u(T - dt)``, not zero.
        False keeps the phases as designed (the input may start at most
        of its peak).

    Returns
    -------
    Multisine
        The samples, harmonics, phases and relative peak factors.

    Raises
    ------
    TypeError
        For arguments of the wrong type.
    ValueError
        For times not uniform, a band out of order or beyond the Nyquist
        frequency, fewer harmonics in it than inputs, an amplitude not >
        0 or for an unknown input, an unknown `phases`.

    See Also
    --------
    relative_peak_factor : the peak factor of any signal.
    frequency_sweep : a linear or logarithmic sweep.
    multistep : steps, doublets and 3-2-1-1 inputs.
    estimate_frequency_response : the frequency responses such inputs measure.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> t = np.arange(0.0, 20.0, 0.02)
    >>> ms = us.multisine(t, ["elevator", "aileron"], (0.5, 10.0), np.radians(2.0))
    >>> [int(np.round(ms.frequencies[k][0] / (2 * np.pi / 20.0))) for k in ms.inputs]
    [2, 3]
    >>> bool(abs(np.dot(ms.inputs["elevator"], ms.inputs["aileron"])) < 1e-9)
    True
    >>> all(1.0 < r < 1.6 for r in ms.relative_peak_factor.values())
    True
    """
    t = as_uniform_times(timepts, "timepts", min_length=4, nonnegative=False)
    names = as_names(inputs, "inputs", nonempty=True)
    dt = (t[-1] - t[0]) / (t.size - 1)
    period = t.size * dt
    low, high = _band(band, dt)
    peaks = _amplitudes(amplitude, names)
    kind = as_choice(phases, "phases", MULTISINE_PHASES)
    shift = as_flag(zero_start, "zero_start")
    fundamental = 2 * np.pi / period
    harmonics = np.arange(int(np.ceil(low / fundamental - 1e-9)),
                          int(np.floor(high / fundamental + 1e-9)) + 1)
    harmonics = harmonics[harmonics > 0]
    if harmonics.size < len(names):
        raise ValueError(f"band ({low:g}, {high:g}) rad/s holds {harmonics.size} harmonic(s) of "
                         f"2 pi / T = {fundamental:.4g} rad/s; need at least one per input "
                         f"({len(names)}): widen the band or lengthen the record")
    s = t - t[0]
    out = {key: {} for key in ("inputs", "frequencies", "phases", "relative_peak_factor")}
    for i, name in enumerate(names):
        omega = harmonics[i::len(names)] * fundamental
        phi = -np.pi * np.arange(1, omega.size + 1) ** 2 / omega.size  # Schroeder 1970
        if kind == "optimized":
            phi = _optimised_phases(s, omega, phi)
        u = np.cos(np.outer(s, omega) + phi).sum(axis=1)
        if shift:  # whole samples to the one nearest zero: the samples rolled
            j = int(np.argmin(np.abs(u)))
            phi, u = _wrapped(phi + omega * s[j]), np.roll(u, -j)
        u *= peaks[name] / np.max(np.abs(u))
        for key, value in (("inputs", u), ("frequencies", omega), ("phases", phi),
                           ("relative_peak_factor", relative_peak_factor(u))):
            out[key][name] = value
    return Multisine(t, **out)


def relative_peak_factor(signal):
    """Return the relative peak factor ``(max - min) / (2 sqrt(2) rms)`` of a sampled signal.

    Parameters
    ----------
    signal : array_like, shape (N,)
        The samples (finite, not all zero).

    Returns
    -------
    float
        1 for a sine sampled at its peaks over whole periods; the rms is
        that of the samples (about the zero level, not the mean).

    Raises
    ------
    TypeError
        For samples that are not real numbers.
    ValueError
        For an empty, non-finite or all-zero signal.

    See Also
    --------
    multisine : reports the factor of each input.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> t = np.arange(0.0, 1.0, 0.01)
    >>> round(us.relative_peak_factor(np.sin(2 * np.pi * t)), 12)
    1.0
    """
    u = as_float_array(signal, "signal", ndim=1)
    rms = np.sqrt(np.mean(u * u))
    if rms == 0.0:
        raise ValueError("signal must not be all zero (its rms is 0)")
    return float((u.max() - u.min()) / (2 * np.sqrt(2) * rms))  # [RPF], Morelli 2003


def frequency_sweep(timepts, band, amplitude, method="linear"):
    """Return a frequency sweep ``A sin(phi(t))`` from ``band[0]`` to ``band[1]`` over `timepts`.

    The instantaneous frequency ``d phi / dt`` runs from the first to the
    second frequency of `band` between the first and the last sample:
    linearly in time, or exponentially (``"logarithmic"``: equal time per
    octave), starting at 0 with a rising slope (:func:`scipy.signal.chirp`).

    Parameters
    ----------
    timepts : array_like, shape (N,)
        Sample times [s], strictly increasing.
    band : (float, float)
        Start and end frequencies [rad/s], each > 0 and up to the Nyquist
        frequency ``pi / dt`` (a falling sweep has the first larger).
    amplitude : float
        The amplitude ``A`` (> 0).
    method : {"linear", "logarithmic"}
        How the frequency runs in time.

    Returns
    -------
    ndarray, shape (N,)

    Raises
    ------
    TypeError
        For arguments of the wrong type.
    ValueError
        For times not increasing, frequencies not > 0 or equal or above
        the Nyquist frequency of the largest step, an amplitude not > 0,
        an unknown `method`.

    See Also
    --------
    multisine : orthogonal multisines.
    multistep : steps, doublets and 3-2-1-1 inputs.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> t = np.arange(0.0, 10.0, 0.01)
    >>> u = us.frequency_sweep(t, (0.5, 10.0), 0.02, method="logarithmic")
    >>> bool(abs(u[0]) < 1e-17 and u[1] > 0 and np.max(np.abs(u)) <= 0.02)
    True
    """
    t = as_sorted_times(timepts, "timepts", nonnegative=False, min_length=2)
    start, end = _pair(band, "band")
    if start == end:
        raise ValueError(f"band must hold two different frequencies; got {start:g} twice")
    top = int(end > start)
    as_in_interval((start, end)[top], f"band[{top}]", 0.0, np.pi / np.max(np.diff(t)) * (1 + 1e-12),
                   closed=(False, True), detail="(up to the Nyquist frequency pi / dt of the "
                   "largest step of timepts: above it the samples alias)")
    amplitude = as_positive_scalar(amplitude, "amplitude")
    method = as_choice(method, "method", SWEEPS)
    s = t - t[0]
    return amplitude * scipy.signal.chirp(s, start / (2 * np.pi), s[-1], end / (2 * np.pi),
                                          method=method, phi=-90.0)  # cos(x - 90 deg) = sin x


def _optimised_phases(s, omega, start):
    """Phases minimising ``(mean u^p)^(1/p)`` of ``u = sum cos(omega s + phi)``, from `start`."""
    p = PEAK_NORM_ORDER
    scale = np.sqrt(omega.size / 2.0)  # the rms of u: the norm near 1, well scaled

    def norm_and_gradient(phi):
        arg = np.outer(s, omega) + phi
        u = np.cos(arg).sum(axis=1) / scale
        mean = np.mean(u ** p)
        value = mean ** (1.0 / p)
        gradient = value / mean * np.mean(u[:, None] ** (p - 1) * -np.sin(arg), axis=0) / scale
        return value, gradient

    best = scipy.optimize.minimize(norm_and_gradient, start, jac=True, method="BFGS")
    return _wrapped(best.x)


def _wrapped(phases):
    """`phases` [rad] wrapped into ``[-pi, pi)``."""
    return np.mod(phases + np.pi, 2 * np.pi) - np.pi


def _pair(value, name):
    """`value` as two finite floats, each > 0, or an error naming `name`."""
    pair = as_float_array(value, name, shape=(2,), shape_of="two frequencies [rad/s]")
    return tuple(as_positive_scalar(x, f"{name}[{i}]") for i, x in enumerate(pair))


def _band(band, dt):
    """`band` as ``0 < low < high <= pi / dt``, or an error naming `band`."""
    low, high = _pair(band, "band")
    as_in_interval(high, "band[1]", low, np.pi / dt * (1 + 1e-12), closed=(False, True),
                   detail="(above band[0], up to the Nyquist frequency pi / dt)")
    return low, high


def _amplitudes(amplitude, names):
    """``{input: peak > 0}`` from one number or a dict naming every input."""
    if isinstance(amplitude, Mapping):
        as_names(amplitude, "amplitude (its keys, the inputs)", choices=tuple(names))
        missing = [k for k in names if k not in amplitude]
        if missing:
            raise ValueError(f"amplitude must give every input's peak; missing {missing}")
        return {k: as_positive_scalar(amplitude[k], f"amplitude[{k!r}]") for k in names}
    peak = as_positive_scalar(amplitude, "amplitude")
    return dict.fromkeys(names, peak)
