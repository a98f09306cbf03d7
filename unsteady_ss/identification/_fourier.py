"""Finite Fourier integrals of sampled records (:func:`fourier_transform`, :class:`FrequencyData`).

The transform of a signal ``x(t)`` sampled at ``t_k = t_0 + k dt`` (``k =
0 ... M``) is the finite Fourier integral over the record, with the time
measured from its first sample (the phase reference is ``t_0``)::

    X(omega) = integral_0^T x(t_0 + s) exp(-j omega s) ds,   T = M dt.

The plain sum ``dt sum_k x_k exp(-j omega k dt)`` (the DFT, at any
frequency) is this integral only to first order in ``dt``: a record that
does not start and end at zero is off by about ``dt (x_0 + x_M) / 2``. Here
a measured output is taken as the cubic through each four neighbouring
samples, and its integral is the sum weighted by ``W(theta)``, ``theta =
omega dt``, with end corrections on the first and last four samples
(Press et al., Numerical Recipes in C, 2nd ed. 1992, Sec. 13.9, Eq. 13.9.13
with ``theta`` of the opposite sign for ``exp(-j omega t)``; Klein and
Morelli 2006, Ch. 7 on the finite Fourier transform of flight data).
The error is then of fourth order in ``dt`` for a smooth signal. An input
is by default what :class:`FlightData` says it is, linear between its
samples (the first-order hold the models are simulated with): its
integral is exact with the weights of the linear interpolant (the same
section, ``W = 2 (1 - cos theta) / theta^2`` and one end correction), so
that a model's ``Y = H(j omega) U`` holds between the transforms of its
simulated output and of its input. The sum itself is a chirp-z
transform (:func:`scipy.signal.czt`) on a uniform frequency grid (any
start and step), an FFT where that grid is the bins of a DFT of the
record (zero-padded, :data:`DFT_PHASE_ATOL`), and one chirp-z point per
frequency on a grid that is not uniform. The end weights of a record
length and grid are made once (:data:`CHIRP_Z_PLANS`).

References
----------
W. H. Press, S. A. Teukolsky, W. T. Vetterling and B. P. Flannery,
"Numerical Recipes in C", 2nd ed., Cambridge University Press 1992, Sec. 13.9
(Eqs. 13.9.13-13.9.14 and the routine ``dftcor``).
V. Klein and E. A. Morelli, "Aircraft System Identification", AIAA 2006, Ch. 7.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping

import numpy as np
import scipy.fft
import scipy.signal

from .._optional import optional_module
from .._record import ComplexVector, Record
from .._validation import as_choice, as_complex_array, as_instance, as_names, as_sorted_times
from ._flight_data import FlightData

__all__ = ["CHIRP_Z_KEPT_POINTS", "CHIRP_Z_PLANS", "DFT_PHASE_ATOL", "FREQUENCY_DATA_FORMAT", "FrequencyData", "INPUT_HOLDS",
           "MIN_TRANSFORM_SAMPLES", "SERIES_THETA", "UNIFORM_GRID_RTOL", "fourier_transform",
           "sampled_sums"]

#: How :func:`fourier_transform` takes the inputs between their samples.
INPUT_HOLDS = ("linear", "cubic")

#: Format tag of :meth:`FrequencyData.to_dict`.
FREQUENCY_DATA_FORMAT = "unsteady_ss.FrequencyData/1"

#: Fewest samples of a record transformed: the end corrections use four
#: samples at each end, and need them apart.
MIN_TRANSFORM_SAMPLES = 8

#: Below this ``|omega dt|`` the weights are their Taylor series (to
#: ``theta^7``, Numerical Recipes' ``dftcor``): the closed forms divide by
#: ``theta^4`` and lose ``1e-16 / theta^4`` to cancellation (5e-12 at 0.1,
#: where the series' truncation error is 8e-13; checked against 50-digit
#: mpmath in the tests).
SERIES_THETA = 0.1

#: A frequency grid whose steps agree to this (relative to the mean step)
#: is uniform: one chirp-z transform computes it.
UNIFORM_GRID_RTOL = 1e-9

#: A uniform grid is a DFT's bins (one FFT, in ``sampled_sums``) where
#: their phases ``omega t`` over the record are the grid's to this [rad]:
#: the sums then differ from the grid's by at most this times ``sum |x_k|``,
#: a chirp-z transform's own rounding on a record of a thousand samples.
DFT_PHASE_ATOL = 1e-12

#: Chirp-z transforms, and end weights, kept set up (by record length and
#: frequency grid): several records of one length on one grid set one up.
CHIRP_Z_PLANS = 16
#: Largest transform (record samples plus frequencies) whose chirp-z plan is
#: kept: a plan holds an FFT of about twice that many complex numbers, so the
#: kept plans stay under about 40 MB; longer records set theirs up each time.
CHIRP_Z_KEPT_POINTS = 1 << 16


class FrequencyData(Record, format=FREQUENCY_DATA_FORMAT):
    """Fourier transforms of one manoeuvre's inputs and outputs on a frequency grid.

    Parameters
    ----------
    omega : array_like, shape (K,)
        Frequencies [rad/s], strictly increasing (negative ones allowed).
    inputs : dict of str -> array_like (K,)
        Complex transforms of the inputs by name, at `omega` [input unit * s].
    outputs : dict of str -> array_like (K,)
        Complex transforms of the outputs by name [output unit * s].

    Raises
    ------
    TypeError
        For mappings that are not mappings, names that are not nonempty
        str, transforms that are not numbers.
    ValueError
        For `omega` not strictly increasing or not finite, empty
        mappings, transforms not finite or not of the length of `omega`.

    See Also
    --------
    fourier_transform : the transforms of a :class:`FlightData` record.
    estimate_frequency_response : a measured frequency response.

    Notes
    -----
    A :class:`~unsteady_ss._record.Record`: frozen, with lossless
    :meth:`to_dict` / :meth:`from_dict` and :meth:`save` / :meth:`load`
    (each transform as its real and imaginary parts).

    Examples
    --------
    >>> import unsteady_ss as us
    >>> fd = us.FrequencyData([1.0, 2.0], {"elevator": [1 + 1j, 0.5]}, {"q": [2j, -1.0]})
    >>> complex(fd.outputs["q"][0]), us.FrequencyData.from_dict(fd.to_dict()) == fd
    (2j, True)
    """

    omega: np.ndarray
    inputs: dict[str, ComplexVector]
    outputs: dict[str, ComplexVector]

    def __post_init__(self):
        omega = as_sorted_times(self.omega, "omega", min_length=1, nonnegative=False)
        object.__setattr__(self, "omega", omega)
        for what in ("inputs", "outputs"):
            mapping = as_instance(getattr(self, what), what, Mapping,
                                  "a nonempty dict of name -> complex transform", nonempty=True)
            as_names(mapping, f"{what} (its keys, the signal names)")
            clean = {}
            for name, values in mapping.items():
                arr = as_complex_array(values, f"{what}[{name!r}]")
                if arr.shape != omega.shape:
                    raise ValueError(f"{what}[{name!r}] must have one value per frequency of "
                                     f"omega ({omega.size}); got the shape {arr.shape}")
                clean[name] = arr
            object.__setattr__(self, what, clean)

    def to_pandas(self):
        """Return the transforms as a ``pandas.DataFrame`` (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``omega`` [rad/s] (``"omega"``); complex columns
            ``("input", name)`` and ``("output", name)``, inputs first.

        Raises
        ------
        ImportError
            If pandas is not installed.

        See Also
        --------
        FlightData.to_pandas : the samples in time.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> frame = us.FrequencyData([1.0], {"u": [1j]}, {"y": [2.0]}).to_pandas()
        >>> frame.columns.tolist(), complex(frame.loc[1.0, ("input", "u")])
        ([('input', 'u'), ('output', 'y')], 1j)
        """
        pandas = optional_module("pandas")
        columns = {("input", k): v for k, v in self.inputs.items()}
        columns.update({("output", k): v for k, v in self.outputs.items()})
        frame = pandas.DataFrame(columns, index=pandas.Index(self.omega, name="omega"))
        frame.columns.names = ["kind", "signal"]
        return frame


def fourier_transform(data, omega, *, input_hold="linear"):
    """Return the finite Fourier integrals of a manoeuvre's inputs and outputs at `omega`.

    Each output, as the cubic through its samples, is integrated against
    ``exp(-j omega s)`` over the record, ``s`` the time from the first
    sample (the module notes): a chirp-z transform of the samples with
    fourth-order end corrections, exact to ``O(dt^4)`` for smooth signals
    where the plain DFT is only ``O(dt)``. Each input is integrated as it
    drives a model, linear between samples (exactly), or as a cubic. An
    input with a known delay (``FlightData(input_delays=...)``) is
    integrated delayed, ``u(t - tau)``, as the time-domain estimators drive
    the model with it: linear between the points of the grid ``r`` times
    finer (:meth:`FlightData.model_inputs`), exactly.

    Parameters
    ----------
    data : FlightData
        The manoeuvre (its inputs as recorded, less the trim).
    omega : array_like, shape (K,)
        Frequencies [rad/s], strictly increasing, within the Nyquist band
        ``|omega| <= pi / dt``; any grid (a uniform one is one chirp-z
        transform).
    input_hold : {"linear", "cubic"}
        The inputs between samples: linear (the first-order hold of
        :class:`FlightData`, default) or the cubic of the outputs.

    Returns
    -------
    FrequencyData
        The transforms [signal unit * s] by signal name.

    Raises
    ------
    TypeError
        If `data` is not a :class:`FlightData`, or `omega` not real numbers.
    ValueError
        For `omega` not strictly increasing, not finite or beyond the
        Nyquist frequency, a record of fewer than
        :data:`MIN_TRANSFORM_SAMPLES` samples, an unknown `input_hold`, or
        ``input_hold="cubic"`` for a record with input delays.

    See Also
    --------
    FrequencyData : the record returned.
    estimate_frequency_response : frequency responses from windowed spectra.
    scipy.signal.czt : the chirp-z transform used.

    Examples
    --------
    The transform of ``exp(-t)`` over 10 s is ``(1 - exp(-(1 + j omega) 10)) /
    (1 + j omega)``:

    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> t = np.arange(0.0, 10.0 + 1e-9, 0.1)
    >>> data = us.FlightData(t, {"u": np.zeros(t.size)}, {"y": np.exp(-t)})
    >>> fd = us.fourier_transform(data, [0.5, 2.0])
    >>> s = 1.0 + 1j * fd.omega
    >>> exact = (1.0 - np.exp(-10.0 * s)) / s
    >>> bool(np.max(np.abs(fd.outputs["y"] - exact)) < 1e-5)
    True
    """
    as_instance(data, "data", FlightData, "a FlightData record")
    omega = as_sorted_times(omega, "omega", min_length=1, nonnegative=False)
    hold = as_choice(input_hold, "input_hold", INPUT_HOLDS)
    if data.time.size < MIN_TRANSFORM_SAMPLES:
        raise ValueError(f"data must hold at least {MIN_TRANSFORM_SAMPLES} samples for the "
                         f"transform's end corrections; got {data.time.size}")
    dt = data.dt
    nyquist = np.pi / dt
    if np.max(np.abs(omega)) > nyquist * (1.0 + UNIFORM_GRID_RTOL):
        raise ValueError(f"omega must be within the Nyquist band |omega| <= pi / dt = "
                         f"{nyquist:.6g} rad/s; got {float(np.max(np.abs(omega)))!r}")
    if data.input_delays and hold != "linear":
        raise ValueError("input_hold='cubic' cannot delay the inputs exactly; a record with "
                         "input_delays takes the linear hold (the first-order hold the "
                         "time-domain estimators delay)")
    if data.input_delays:  # the delayed inputs, on the finer grid, and the outputs apart
        ins = data.model_inputs(list(data.inputs)).T
        return _made(omega, dict(zip(data.inputs, _transform(ins, dt / data.refinement, omega,
                                                             hold))),
                     dict(zip(data.outputs, _transform(np.stack(list(data.outputs.values())),
                                                       dt, omega, "cubic"))))
    x = np.stack(list(data.inputs.values()) + list(data.outputs.values()))
    n_in = len(data.inputs)
    transforms = _transform(x, dt, omega, [hold] * n_in + ["cubic"] * len(data.outputs))
    return _made(omega, dict(zip(data.inputs, transforms[:n_in])),
                 dict(zip(data.outputs, transforms[n_in:])))


def _transform(x, dt, omega, holds):
    """The finite Fourier integrals of the rows of `x` (samples `dt` apart), each by its hold.

    `holds` one hold for every row, or one per row (one chirp-z transform
    of every row, the end corrections by hold).
    """
    sums = sampled_sums(x, dt, omega)
    holds = [holds] * x.shape[0] if isinstance(holds, str) else holds
    out = np.empty(sums.shape, dtype=complex)
    for kind in dict.fromkeys(holds):
        rows = np.array([h == kind for h in holds])
        out[rows] = _finite_integral(x[rows], sums[rows],
                                     _end_weights(x.shape[-1], dt, omega.tobytes(), kind))
    return out


def _made(omega, inputs, outputs):
    """The :class:`FrequencyData` of transforms made here from checked data, not checked again.

    `omega` checked, the transforms complex rows of its length, by the
    record's names: its fields frozen as any record's (the base's
    ``__post_init__``), without the public constructor's checks.
    """
    made = object.__new__(FrequencyData)
    for name, value in (("omega", omega), ("inputs", inputs), ("outputs", outputs)):
        object.__setattr__(made, name, value)
    Record.__post_init__(made)
    return made


def sampled_sums(x, dt, omega):
    """The sums ``sum_k x[..., k] exp(-j omega k dt)`` at each `omega`, by chirp-z transforms.

    `x` of shape ``(..., N)``; the result ``(..., K)``. A uniform `omega`
    (steps equal within :data:`UNIFORM_GRID_RTOL`) is one transform: an
    FFT if it lies on the bins of a DFT of the record zero-padded to at most
    twice ``N + K`` samples (to :data:`DFT_PHASE_ATOL`), else a chirp-z
    transform; any other grid one transform of one point per frequency.
    """
    x = np.asarray(x)
    plan = _grid_plan(x.shape[-1], dt, omega.tobytes())
    if plan is not None:
        step, bins = plan
        if bins is not None:  # X_m is bin b_m of the DFT of `length` samples
            length, index, half = bins
            real = half and not np.iscomplexobj(x)
            return (scipy.fft.rfft if real else scipy.fft.fft)(x, n=length)[..., index]
        # X_m = sum_k x_k A^-k W^(mk): A = exp(j omega_0 dt), W = exp(-j step dt)
        return _chirp_z(x.shape[-1], omega.size, np.exp(-1j * step * dt),
                        np.exp(1j * omega[0] * dt))(x, axis=-1)
    return np.concatenate([scipy.signal.czt(x, 1, 1.0, np.exp(1j * w * dt), axis=-1)
                           for w in omega], axis=-1)


@functools.lru_cache(maxsize=CHIRP_Z_PLANS)
def _grid_plan(n, dt, grid):
    """How :func:`sampled_sums` transforms `n` samples `dt` apart onto `grid` (its bytes).

    None for a grid that is not uniform (one transform per frequency), else
    its step and, where it is a DFT's bins (:func:`_dft_bins`), ``(length,
    bins, whether they lie in the real FFT's half)``; made once per record
    length, interval and grid (as the chirp-z transforms, :data:`CHIRP_Z_PLANS` kept).
    """
    omega = np.frombuffer(grid)
    if omega.size < 2:
        return None
    step = (omega[-1] - omega[0]) / (omega.size - 1)
    if not np.all(np.abs(np.diff(omega) - step) <= UNIFORM_GRID_RTOL * abs(step)):
        return None
    bins = _dft_bins(n, dt, omega, step)
    if bins is not None:
        bins = (*bins, bool(bins[1].max() <= bins[0] // 2))
        bins[1].flags.writeable = False  # kept: shared by the calls
    return step, bins


def _dft_bins(n, dt, omega, step):
    """The DFT length and the bins that are the uniform `omega` for `n` samples, or None.

    The bins' frequencies ``2 pi b / (length dt)`` are `omega`'s where their
    phases over the record differ by at most :data:`DFT_PHASE_ATOL`, the
    length (at least `n`: no sample wraps) at most twice ``n + K`` (dearer
    than the chirp-z transform's two beyond).
    """
    length = round(2 * np.pi / (step * dt))
    if not n <= length <= 2 * (n + omega.size):
        return None
    bins = np.rint(omega * length * dt / (2 * np.pi))
    if (n - 1) * dt * np.max(np.abs(omega - 2 * np.pi * bins / (length * dt))) > DFT_PHASE_ATOL:
        return None
    return length, bins.astype(int) % length


@functools.lru_cache(maxsize=CHIRP_Z_PLANS)
def _kept_chirp_z(n, m, w, a):
    """The chirp-z transform of `n` points to `m` (``scipy.signal.CZT``), made once per grid.

    Its set-up (the chirp and its FFT) costs several times one transform;
    records of one length on one frequency grid share it.
    """
    return scipy.signal.CZT(n, m, w, a)


def _chirp_z(n, m, w, a):
    """:func:`_kept_chirp_z`, kept only up to :data:`CHIRP_Z_KEPT_POINTS` points."""
    make = _kept_chirp_z if n + m <= CHIRP_Z_KEPT_POINTS else _kept_chirp_z.__wrapped__
    return make(n, m, w, a)


@functools.lru_cache(maxsize=CHIRP_Z_PLANS)
def _end_weights(samples, dt, grid, hold):
    """``dt W``, ``dt alpha_i`` (i, K) and ``exp(-j omega m dt)`` of `samples` samples on `grid`.

    `grid` the frequencies' bytes; made once per record length, interval,
    grid and hold (like the chirp-z transform, :data:`CHIRP_Z_PLANS` kept).
    """
    omega = np.frombuffer(grid)
    weight, alphas = (_weights if hold == "cubic" else _linear_weights)(-omega * dt)
    # Numerical Recipes' exp(+j omega t) weights at -theta
    end = np.exp(-1j * omega * (samples - 1) * dt)
    return dt * weight, dt * np.array(alphas), end


def _finite_integral(x, sums, weights):
    """Rows of `x` (samples dt apart) against exp(-j omega s): their `sums` and `weights`.

    `sums` are their :func:`sampled_sums`, `weights` the :func:`_end_weights`
    of the interpolation.
    """
    weight, alphas, end = weights
    j = alphas.shape[0]
    # Eq. 13.9.13: the first and the last j samples (x_m, x_m-1, ...) corrected
    return weight * sums + x[:, :j] @ alphas + end * (x[:, :-j - 1:-1] @ np.conj(alphas))


def _linear_weights(theta):
    """``W(theta)`` and ``alpha_0`` of the linear interpolant (Numerical Recipes Sec. 13.9)."""
    small = np.abs(theta) < SERIES_THETA
    t = np.where(small, SERIES_THETA, theta)
    closed = (2 * (1 - np.cos(t)) / t ** 2, (-(1 - np.cos(t)) + 1j * (t - np.sin(t))) / t ** 2)
    t = theta
    t2 = t * t
    series = (1 - t2 / 12 + t2 * t2 / 360 - t2 ** 3 / 20160,
              -1 / 2 + t2 / 24 - t2 * t2 / 720 + t2 ** 3 / 40320
              + 1j * t * (1 / 6 - t2 / 120 + t2 * t2 / 5040 - t2 ** 3 / 362880))
    weight, alpha = (np.where(small, a, b) for a, b in zip(series, closed))
    return weight, [alpha]


def _weights(theta):
    """``W(theta)`` and the end weights ``alpha_0 ... alpha_3`` (Eq. 13.9.14; below SERIES_THETA dftcor's series)."""
    small = np.abs(theta) < SERIES_THETA
    t = np.where(small, SERIES_THETA, theta)  # the closed forms, away from their cancellation
    c, s, c2, s2 = np.cos(t), np.sin(t), np.cos(2 * t), np.sin(2 * t)
    t2, t4 = t * t, t ** 4
    closed = ((6 + t2) / (3 * t4) * (3 - 4 * c + c2),
              ((-42 + 5 * t2 + (6 + t2) * (8 * c - c2)) + 1j * (-12 * t + 6 * t ** 3
                                                              + (6 + t2) * s2)) / (6 * t4),
              (14 * (3 - t2) - 7 * (6 + t2) * c + 1j * (30 * t - 5 * (6 + t2) * s)) / (6 * t4),
              (-4 * (3 - t2) + 2 * (6 + t2) * c + 1j * (-12 * t + 2 * (6 + t2) * s)) / (3 * t4),
              (2 * (3 - t2) - (6 + t2) * c + 1j * (6 * t - (6 + t2) * s)) / (6 * t4))
    t = theta
    t2 = t * t
    t4, t6 = t2 * t2, t2 * t2 * t2
    series = (1 - 11 / 720 * t4 + 23 / 15120 * t6,
              -2 / 3 + t2 / 45 + 103 / 15120 * t4 - 169 / 226800 * t6
              + 1j * t * (2 / 45 + 2 / 105 * t2 - 8 / 2835 * t4 + 86 / 467775 * t6),
              7 / 24 - 7 / 180 * t2 + 5 / 3456 * t4 - 7 / 259200 * t6
              + 1j * t * (7 / 72 - t2 / 168 + 11 / 72576 * t4 - 13 / 5987520 * t6),
              -1 / 6 + t2 / 45 - 5 / 6048 * t4 + t6 / 64800
              + 1j * t * (-7 / 90 + t2 / 210 - 11 / 90720 * t4 + 13 / 7484400 * t6),
              1 / 24 - t2 / 180 + 5 / 24192 * t4 - t6 / 259200
              + 1j * t * (7 / 360 - t2 / 840 + 11 / 362880 * t4 - 13 / 29937600 * t6))
    weight, *alphas = (np.where(small, a, b) for a, b in zip(series, closed))
    return weight, alphas
