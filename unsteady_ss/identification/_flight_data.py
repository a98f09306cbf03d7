"""One manoeuvre of flight-test data: sampled inputs and measured outputs.

Known input time delays (``FlightData(..., input_delays={"elevator": 0.05})``)
are exact for the first-order-hold input: the delayed input ``u(t - tau)``
of a piecewise-linear ``u`` is piecewise linear again, with its breakpoints
at ``t_k + tau``, between the samples. :meth:`FlightData.model_inputs`
therefore resamples every input on a grid ``r`` times finer, with ``r`` the
least integer up to :data:`MAX_DELAY_REFINEMENT` that puts every breakpoint
on the grid (each delay a multiple of ``dt / r``); on that grid linear
interpolation is exact, and the simulated outputs at every ``r``-th point
are the exact response at the samples. Before the record a delayed input
holds its first sample.

The trim
--------
The models are perturbation models; a record carries totals (an
accelerometer reads 1 g in level flight, a vane the trim angle of
attack, the elevator its trim deflection). ``FlightData(..., trim={"n_z":
1.0, "elevator": -0.03})`` subtracts the recorded value of each signal
named at the trim from its samples, so that :attr:`FlightData.inputs`,
:attr:`FlightData.outputs` and :meth:`FlightData.model_inputs` (the
delayed inputs) hold what the model sees, and keeps the trim in
``FlightData.trim``. The signs and units are those of
``unsteady_ss.OUTPUT_UNITS`` (``n_z``
[g] positive up, ``a_z`` [m/s^2] positive down; the total load factor is
``n_z`` with the trim 1.0, ``cos(gamma)`` in a climb). The record holds
the perturbations, computed once: its JSON (:meth:`FlightData.to_dict`)
holds them and the trim with ``trim_subtracted=True``, so that reading it
back subtracts nothing again and gives the record bit for bit. The
recorded samples are ``data.outputs[k] + data.trim[k]`` (``inputs``
alike), to the rounding of one subtraction and one addition (within two
units in the last place of the larger of the sample and the trim).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping

import numpy as np

from .._defaults import UNIFORM_SPACING_RTOL
from .._frozen import ReadOnlyDict
from .._optional import optional_module
from .._record import Record
from .._validation import (
    as_finite_scalar,
    as_flag,
    as_float_array,
    as_instance,
    as_names,
    as_positive_scalar,
    as_uniform_times,
)
from ._flight_plot import plot_flight_data
from ._frames import frame_signals
from ._signals import MIN_PIECE_SAMPLES, checked_time, time_pieces

__all__ = ["DELAY_GRID_RTOL", "FLIGHT_DATA_FORMAT", "FlightData", "MAX_DELAY_REFINEMENT",
           "flight_record"]

#: Format tag of :meth:`FlightData.to_dict` (the lossless JSON of the record),
#: checked by :meth:`FlightData.from_dict`.
FLIGHT_DATA_FORMAT = "unsteady_ss.FlightData/1"

#: Finest refinement of the sample grid for input delays: each delay must be
#: a multiple of ``dt / r`` for some ``r`` up to this (0.25 ms at 40 Hz, 0.2
#: ms at 50 Hz: finer than a delay is known from a flight-test rig); the
#: simulations then run on ``r`` times as many points (a 30 s record at 40 Hz
#: and r = 100: 120,000 points, a few ms per simulation).
MAX_DELAY_REFINEMENT = 100

#: A delay is a multiple of ``dt / r`` when ``tau r / dt`` is within this of
#: an integer (relative): decimal delays and sample intervals such as
#: 0.05 s / 0.02 s are not exact binary fractions.
DELAY_GRID_RTOL = 1e-9


class FlightData(Record, format=FLIGHT_DATA_FORMAT):
    """One manoeuvre: sampled inputs and measured outputs.

    Parameters
    ----------
    time : array_like, shape (N,)
        Uniformly spaced sample times [s]; they may start before 0 (a
        trigger) or be Unix time stamps (uniform then to their float64
        resolution, 2.4e-7 s at 1.7e9 s: see :attr:`dt`).
    inputs : dict of str -> array_like (N,)
        Input histories by the model's input names (e.g. ``"elevator"`` [rad]),
        linear between samples.
    outputs : dict of str -> array_like (N,)
        Measured outputs by the model's output names, in the models' units
        (``q`` [rad/s], ``alpha`` [rad], ``u`` [m/s], ...).
    initial_state : dict or array_like, optional
        The known state at ``time[0]``: ``{state name: value}`` (states not
        named start at 0) or an array of the model's state length (its
        order), in the states' units. Default: at rest.
        :func:`unsteady_ss.output_error` starts the manoeuvre there (and,
        with ``estimate=Nuisance(initial_state=True)``, starts the estimate
        of it there).
    input_delays : dict of str -> float, optional
        Known time delay [s] (>= 0) of each input named, e.g. a control
        surface measured ahead of where it acts: the model is driven by
        ``u(t - tau)``, exact for the first-order hold (see the module
        notes). Each delay must be shorter than the record
        (``time[-1] - time[0]``) and a multiple of ``dt / r`` for an integer
        ``r <= MAX_DELAY_REFINEMENT``. Default: no delays.
    trim : dict of str -> float, optional
        The recorded value at the trim point of each signal named (an
        input or an output, in the signal's units here: SI, the models'),
        subtracted from its samples, e.g. ``{"n_z": 1.0}`` for a total
        load factor (1 g in level flight) or ``{"elevator": -0.03}`` for
        a trimmed elevator; the signs are those of
        ``unsteady_ss.OUTPUT_UNITS``.
        ``unsteady_ss.LongitudinalModel.trim_outputs`` gives what a
        model's instruments read at trim. A signal both an input and an
        output is trimmed as both. Default (or ``{}``): the samples are
        perturbations already, no trim. `initial_state` is a perturbation
        state, never trimmed.
    trim_subtracted : bool, optional
        True if the samples given are the perturbations already and
        `trim` is only to be kept (as :meth:`from_dict` reads a saved
        record, and ``dataclasses.replace`` keeps a trimmed record's
        samples); default False: `trim` is subtracted. The record holds
        True whenever it has a trim (None without), so another trim is
        not given by ``dataclasses.replace(data, trim=...)`` (it would
        relabel the same perturbations) but by a record made again from
        the recorded samples.

    Raises
    ------
    TypeError
        For samples that are not real numbers, mappings that are not
        mappings (or are empty), or names that are not nonempty str.
    ValueError
        For fewer than three samples, time not strictly increasing or not
        uniformly spaced, a signal of another length than `time`, a NaN,
        an initial state, a delay or a trim of an unknown name, a
        non-finite trim, a negative delay or one not shorter than the
        record, or delays that no refinement ``r`` puts on one grid.

    See Also
    --------
    read_flight_data : one manoeuvre from a CSV, ASCII or MATLAB file.
    output_error : estimates a model's parameters from one or several.
    multistep : an input for a simulated manoeuvre.

    Notes
    -----
    The record keeps its own read-only copies (arrays and mappings): the
    data that were checked stay the data that are used. It is a
    :class:`~unsteady_ss._record.Record`: :meth:`to_dict` / :meth:`from_dict`
    and :meth:`save` / :meth:`load` give it a lossless JSON form (every
    sample bit for bit; a file saved before records had a trim reads as
    a record without one), and two records are equal when every sample
    (as the model sees it), the initial state, the delays and the trim
    are. With a trim, the samples held are the perturbations (the module
    notes: the recorded ones are ``outputs[k] + trim[k]`` to rounding).

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> t = np.arange(0.0, 2.0, 0.05)
    >>> de = us.multistep(t, "doublet", unit=0.5, amplitude=np.radians(2.0))
    >>> data = us.FlightData(t, {"elevator": de}, {"q": 0.1 * np.sin(t)},
    ...                      input_delays={"elevator": 0.025})
    >>> data.dt, data.refinement, list(data.outputs)
    (0.05, 2, ['q'])
    >>> us.FlightData.from_dict(data.to_dict()) == data  # every sample bit for bit
    True

    A total load factor (1 g in level flight) and a trimmed elevator, as
    recorded; the model sees the perturbations:

    >>> n_z = 1.0 + 0.05 * np.sin(t)
    >>> trimmed = us.FlightData(t, {"elevator": de - 0.03}, {"n_z": n_z},
    ...                         trim={"n_z": 1.0, "elevator": -0.03})
    >>> float(trimmed.outputs["n_z"][0]), dict(trimmed.trim)
    (0.0, {'n_z': 1.0, 'elevator': -0.03})
    >>> bool(np.allclose(trimmed.outputs["n_z"] + trimmed.trim["n_z"], n_z, rtol=0, atol=1e-15))
    True
    >>> us.FlightData.from_dict(trimmed.to_dict()) == trimmed
    True
    """

    time: np.ndarray
    inputs: dict[str, np.ndarray]
    outputs: dict[str, np.ndarray]
    initial_state: object | None = None
    input_delays: dict[str, float] | None = None
    trim: dict[str, float] | None = None
    trim_subtracted: bool | None = None

    def __post_init__(self):
        t = as_uniform_times(self.time, "time", min_length=3, detail="a gap in the data?",
                             nonnegative=False)
        object.__setattr__(self, "time", t)  # then frozen (copied, read-only) by Record
        for what in ("inputs", "outputs"):
            mapping = as_instance(getattr(self, what), what, Mapping,
                                  "a nonempty dict of name -> samples", nonempty=True)
            as_names(mapping, f"{what} (its keys, the signal names)")
            clean = {}
            for name, values in mapping.items():
                clean[name] = as_float_array(values, f"{what}[{name!r}]", shape=t.shape,
                                             shape_of="time")
            object.__setattr__(self, what, clean)
        trim = _trim(self.trim, self.inputs, self.outputs)
        subtracted = self.trim_subtracted is not None and as_flag(self.trim_subtracted,
                                                                   "trim_subtracted")
        for what in ("inputs", "outputs"):
            signals = getattr(self, what)
            if trim and not subtracted:
                signals = {k: v - trim[k] if k in trim else v for k, v in signals.items()}
            object.__setattr__(self, what, ReadOnlyDict(signals))
        object.__setattr__(self, "trim", trim)
        object.__setattr__(self, "trim_subtracted", True if trim else None)
        object.__setattr__(self, "initial_state", _initial_state(self.initial_state))
        delays = _input_delays(self.input_delays, self.inputs, float(t[-1] - t[0]))
        object.__setattr__(self, "input_delays", delays)
        object.__setattr__(self, "_refinement", _refinement(delays, self.dt))

    @property
    def refinement(self):
        """The factor ``r`` of the finer grid that the delays need (1 without delays)."""
        return self._refinement

    def model_inputs(self, input_labels):
        """Return the inputs that drive the model, delayed, on the grid ``r`` times finer.

        Parameters
        ----------
        input_labels : sequence of str
            The model's inputs, in order.

        Returns
        -------
        ndarray, shape ((N - 1) r + 1, len(input_labels))
            At the times ``time[0] + i dt / r`` [s] (:attr:`refinement`);
            every ``r``-th row is a sample time. In the inputs' units.

        Raises
        ------
        TypeError
            If `input_labels` is a str or holds other than nonempty str.
        ValueError
            For a name that is not an input of the data, or named twice.

        See Also
        --------
        refinement : the factor ``r`` that the input delays need.
        unsteady_ss.simulate : runs a model on such inputs.

        Examples
        --------
        >>> import numpy as np
        >>> import unsteady_ss as us
        >>> t = np.arange(4) * 0.1
        >>> data = us.FlightData(t, {"elevator": [0.0, 1.0, 1.0, 0.0]}, {"q": np.zeros(4)},
        ...                      input_delays={"elevator": 0.05})
        >>> u = data.model_inputs(["elevator"])  # u(t - 0.05) every 0.05 s
        >>> u.shape, np.round(u.ravel(), 12).tolist()
        ((7, 1), [0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 0.5])
        """
        input_labels = as_names(input_labels, "input_labels (inputs of the data)",
                                choices=tuple(self.inputs))
        r = self._refinement
        n = self.time.size
        # in samples from time[0], not in s: exact for Unix time stamps too,
        # which float64 holds to 2.4e-7 s only; fine[::r] are the samples
        fine = np.arange((n - 1) * r + 1) / r
        delays = self.input_delays or {}
        columns = []
        for k in input_labels:
            u = self.inputs[k]
            # u(t - tau): linear between grid points (breakpoints on the grid);
            # before the record np.interp holds the first sample
            columns.append(np.interp(fine - delays.get(k, 0.0) / self.dt, np.arange(n), u)
                           if r > 1 or k in delays else u)
        return np.column_stack(columns) if columns else np.empty((fine.size, 0))

    def initial_state_vector(self, state_labels):
        """Return the known initial state as an array in the order of `state_labels`.

        Parameters
        ----------
        state_labels : sequence of str
            The model's states.

        Returns
        -------
        ndarray or None
            In the states' units (states not named by a dict at 0); None if
            no initial state was given (the manoeuvre starts at rest).

        Raises
        ------
        ValueError
            For a state name the model does not have, an array of another
            length, or a state named twice in `state_labels`.
        TypeError
            If `state_labels` is a string or holds other than str.

        See Also
        --------
        output_error : starts each manoeuvre at this state.

        Examples
        --------
        >>> import numpy as np
        >>> import unsteady_ss as us
        >>> t = np.arange(3) * 0.1
        >>> data = us.FlightData(t, {"elevator": np.zeros(3)}, {"q": np.zeros(3)},
        ...                      initial_state={"theta": 0.02})
        >>> data.initial_state_vector(["u", "alpha", "q", "theta"]).tolist()
        [0.0, 0.0, 0.0, 0.02]
        """
        labels = list(as_names(state_labels, "state_labels"))
        if self.initial_state is None:
            return None
        if isinstance(self.initial_state, ReadOnlyDict):
            as_names(self.initial_state, "initial_state (names of the model's states)", labels)
            x0 = np.zeros(len(labels))
            for key, value in self.initial_state.items():
                x0[labels.index(key)] = value
            return x0
        if self.initial_state.size != len(labels):
            raise ValueError(f"initial_state must have one value per state of the model "
                             f"({len(labels)}); got {self.initial_state.size}")
        return np.array(self.initial_state)

    @property
    def dt(self):
        """Sample interval [s]: the first step, or the mean step if they differ.

        They differ by more than
        :data:`~unsteady_ss._defaults.UNIFORM_SPACING_RTOL` only for times
        whose float64 resolution is coarser (Unix time stamps: 2.4e-7 s at
        1.7e9 s, 1e-5 of a 0.02 s step); the mean step ``(time[-1] -
        time[0]) / (N - 1)``, N - 1 times over, is off the record's length
        by that resolution.
        """
        t = self.time
        first, mean = float(t[1] - t[0]), float(t[-1] - t[0]) / (t.size - 1)
        return first if abs(first - mean) <= UNIFORM_SPACING_RTOL * mean else mean

    def to_pandas(self):
        """Return the samples as a ``pandas.DataFrame`` (needs pandas, the "pandas" extra).

        Returns
        -------
        pandas.DataFrame
            Indexed by ``time`` [s] (``"time"``); the columns are the pairs
            ``("input", name)`` and ``("output", name)``, inputs first (a
            signal may be both an input and an output), in the signals'
            units; as the model sees them, less the ``trim``.

        Raises
        ------
        ImportError
            If pandas is not installed.

        See Also
        --------
        from_dataframe : the other way: the record of such a frame.
        read_flight_data : the other way in, from a file.

        Examples
        --------
        >>> import numpy as np
        >>> import unsteady_ss as us
        >>> t = np.arange(3) * 0.1
        >>> frame = us.FlightData(t, {"elevator": [0.0, 0.01, 0.0]}, {"q": [0.0, 0.0, 0.002]}
        ...                       ).to_pandas()
        >>> frame.columns.tolist()
        [('input', 'elevator'), ('output', 'q')]
        >>> float(frame.loc[0.1, ("input", "elevator")])
        0.01
        """
        pandas = optional_module("pandas")
        columns = {("input", k): v for k, v in self.inputs.items()}
        columns.update({("output", k): v for k, v in self.outputs.items()})
        frame = pandas.DataFrame(columns, index=pandas.Index(self.time, name="time"))
        frame.columns.names = ["kind", "signal"]
        return frame


    @classmethod
    def from_dataframe(cls, frame, *, time=None, inputs, units=None, columns=None,
                       time_resolution=None, initial_state=None, input_delays=None, trim=None,
                       gaps="refuse"):
        """Return the manoeuvre that a ``pandas.DataFrame`` holds (needs pandas, the "pandas" extra).

        The frame's columns are read as :func:`read_flight_data` reads a
        file's: the same units, the same checks, every error naming the
        column (and row).

        Parameters
        ----------
        frame : pandas.DataFrame
            One row per sample. Its columns are signals by label, or the
            pairs ``("input", name)`` / ``("output", name)`` of
            :meth:`to_pandas` (then the names are the labels, and `inputs`
            must name exactly the ``"input"`` ones).
        time : label, optional
            The column that is the time. Default: the index (its label in
            `units` and messages is its name, ``"time"`` from
            :meth:`to_pandas`, or ``"index"`` if unnamed); a RangeIndex,
            row numbers, is refused.
        inputs : sequence of str
            The signal names that are model inputs; the other signals read
            are measured outputs.
        units : dict, optional
            ``{column label: unit}`` as in :func:`read_flight_data` (a unit
            of :data:`unsteady_ss._units.SIGNAL_UNITS`, converted to SI;
            a unit of the wrong dimension is refused). A unit a column's
            label declares (``"AOA [deg]"``, ``"t_ms"``) is applied as a
            file header's: `units` then must agree with it. The time's
            label takes a unit of time (``"ms"``).
        columns : dict, optional
            ``{column label: model signal name}`` of the columns to read
            (not the time). Default: every column, named by its label.
        time_resolution : float, optional
            As in :func:`read_flight_data`: the resolution [s] of the time
            stamps, within which they are taken as uniform.
        initial_state, input_delays : optional
            As in :class:`FlightData`.
        trim : dict of str -> float, optional
            As in :func:`read_flight_data`: ``{signal name: recorded value
            at trim}`` in SI units, after the conversion, subtracted.
        gaps : {"refuse", "split"}
            As in :func:`read_flight_data` (its notes): ``"refuse"``
            (default) refuses a NaN (or inf) and a missing time stamp;
            ``"split"`` drops the rows with a value missing in a column
            read and cuts the frame there and at the missing stamps into
            its gap-free pieces, on one sample interval, pieces of fewer
            than 10 samples dropped with a warning, `initial_state` the
            first piece's.

        Returns
        -------
        FlightData or list of FlightData
            In SI units, less the trim; with ``gaps="split"``, one per
            gap-free piece, in order.

        Warns
        -----
        UserWarning
            With ``gaps="split"``, naming the time spans of the pieces
            dropped as too short.

        Raises
        ------
        ImportError
            If pandas is not installed.
        TypeError
            For a `frame` that is no DataFrame, arguments of the wrong type.
        ValueError
            Naming the column: one the frame lacks or holds twice, one not
            of real numbers (a datetime time included), a NaN (and its
            row), a unit unknown or of the wrong dimension, or that
            contradicts its label's, or an ambiguous label without one;
            the index as the time when it is a RangeIndex; a signal both
            an input and an output of :meth:`to_pandas` (a signal name
            twice);
            fewer than three rows, a time not uniformly spaced; two-level
            columns whose kinds disagree with `inputs`. With
            ``gaps="split"``: no piece long enough left, or an
            `initial_state` given when the first row is not in the first
            piece.

        See Also
        --------
        to_pandas : the other way; ``from_dataframe(data.to_pandas(),
            inputs=list(data.inputs))`` is `data` (without a trim: the
            frame holds the perturbations, and the trim is ``data.trim``).
        read_flight_data : the same from a CSV, ASCII or MATLAB file.

        Examples
        --------
        >>> import numpy as np, pandas as pd
        >>> import unsteady_ss as us
        >>> frame = pd.DataFrame({"t": [0.0, 0.02, 0.04], "de": [0.0, 1.0, 1.0],
        ...                       "q": [0.0, 0.0, 0.5]})
        >>> data = us.FlightData.from_dataframe(frame, time="t", inputs=["elevator"],
        ...                                     columns={"de": "elevator", "q": "q"},
        ...                                     units={"de": "deg", "q": "deg/s"})
        >>> data.dt, round(float(data.inputs["elevator"][1]), 6)  # 1 deg in rad
        (0.02, 0.017453)
        >>> us.FlightData.from_dataframe(data.to_pandas(), inputs=["elevator"]) == data
        True

        A frame with a row of NaN, cut there into its two pieces:

        >>> t = np.arange(30) * 0.02
        >>> frame = pd.DataFrame({"de": np.sin(t), "q": np.cos(t)}, index=pd.Index(t, name="t"))
        >>> frame.iloc[14] = np.nan
        >>> [p.time.size for p in us.FlightData.from_dataframe(frame, inputs=["de"],
        ...                                                    gaps="split")]
        [14, 15]
        """
        signals = frame_signals(frame, time=time, inputs=inputs, units=units, columns=columns,
                                time_resolution=time_resolution, gaps=gaps)
        return flight_record(*signals, gaps, stacklevel=3, initial_state=initial_state,
                             input_delays=input_delays, trim=trim)

    def plot(self, ax=None):
        """Plot the inputs and the outputs against time, one panel each, and return what it drew.

        Parameters
        ----------
        ax : sequence of matplotlib.axes.Axes, optional
            One Axes per signal, inputs first (``len(inputs) +
            len(outputs)``). Default: a new figure of that many panels,
            one above the other, sharing the time axis.

        Returns
        -------
        control.ControlPlot
            ``.lines`` (shape ``(n, 1)``: each entry the list of the one
            ``Line2D`` of a signal, its ``gid`` ``"input:name"`` or
            ``"output:name"``), ``.axes``, ``.figure``.

        Raises
        ------
        ValueError
            For `ax` of another number of Axes.
        TypeError
            For `ax` that are not Axes.

        See Also
        --------
        to_pandas : the samples as a table.
        unsteady_ss.paper.plotting : the package's other plots.

        Notes
        -----
        The axes are labelled with the signals' SI units where the
        longitudinal models give them (``q`` [rad/s], ``elevator`` [rad],
        ``n_z`` [g]); another signal's axis says its unit is the model's.
        The plot computes nothing: it draws the samples as they are held
        (the perturbations, less the ``trim``).

        Examples
        --------
        >>> import matplotlib.pyplot as plt
        >>> import numpy as np
        >>> import unsteady_ss as us
        >>> t = np.arange(0.0, 1.0, 0.05)
        >>> data = us.FlightData(t, {"elevator": 0.01 * np.sin(t)}, {"q": 0.1 * t})
        >>> cplt = data.plot()
        >>> cplt.axes.shape, cplt.axes[1, 0].get_ylabel()
        ((2, 1), 'q [rad/s]')
        >>> plt.close(cplt.figure)
        """
        return plot_flight_data(self.time, self.inputs, self.outputs, ax)


def _input_delays(value, inputs, duration):
    """None or a read-only ``{input: delay [s]}``, each named input known, delays >= 0.

    Each delay shorter than the record's `duration` [s] (within
    :data:`DELAY_GRID_RTOL`): a longer one holds the input at its first
    sample throughout the record.
    """
    if value is None:
        return None
    as_instance(value, "input_delays", Mapping, "a dict of input name -> delay [s]")
    as_names(value, "input_delays (inputs of the data)", choices=tuple(inputs))
    delays = {name: as_positive_scalar(delay, f"input_delays[{name!r}]", allow_zero=True)
              for name, delay in value.items()}
    for name, delay in delays.items():
        if delay >= duration * (1.0 - DELAY_GRID_RTOL):
            raise ValueError(f"input_delays[{name!r}] = {delay:g} s must be shorter than the "
                             f"record ({duration:g} s, time[0] to time[-1]): delayed by as much, "
                             "the input holds its first sample throughout and drives nothing")
    return ReadOnlyDict(delays)


def _refinement(delays, dt):
    """The least r <= MAX_DELAY_REFINEMENT with every delay a multiple of dt / r."""
    if not delays:
        return 1
    steps = {k: v / dt for k, v in delays.items()}

    def on_grid(x, r):
        return abs(x * r - round(x * r)) <= DELAY_GRID_RTOL * max(x * r, 1.0)

    for r in range(1, MAX_DELAY_REFINEMENT + 1):
        if all(on_grid(x, r) for x in steps.values()):
            return r
    # name a delay that no grid holds, else (each on its own grid, none common) the last
    bad = next((k for k, x in steps.items()
                if not any(on_grid(x, r) for r in range(1, MAX_DELAY_REFINEMENT + 1))),
               list(steps)[-1])
    raise ValueError(f"input_delays[{bad!r}] = {delays[bad]!r} s: the delays must be multiples of "
                     f"dt / r for one integer r <= {MAX_DELAY_REFINEMENT} (dt = {dt!r} s), for an "
                     f"exact first-order-hold input; round them to multiples of "
                     f"{dt / MAX_DELAY_REFINEMENT:.3g} s")


def _trim(value, inputs, outputs):
    """None (no trim, or ``{}``) or a read-only ``{signal: finite value}`` of known signals."""
    if value is None:
        return None
    as_instance(value, "trim", Mapping, "a dict of signal name -> its recorded value at trim")
    as_names(value, "trim (names of the inputs and outputs)",
             choices=tuple(dict.fromkeys([*inputs, *outputs])))
    return ReadOnlyDict({name: as_finite_scalar(x, f"trim[{name!r}]")
                         for name, x in value.items()}) or None


def _initial_state(value):
    """None, a read-only ``{name: float}`` or a 1-D float array (frozen by Record)."""
    if value is None:
        return None
    if isinstance(value, Mapping):
        as_names(value, "initial_state (its keys, the state names)")
        return ReadOnlyDict({name: as_finite_scalar(x, f"initial_state[{name!r}]")
                             for name, x in value.items()})
    return as_float_array(value, "initial_state", ndim=1)


def flight_record(signals, inputs, time, where, resolution, gaps, *, stacklevel, **fields):
    """Return the FlightData of a reader's `signals` (gaps ``"refuse"``), or its gap-free pieces.

    `signals` is ``{signal: samples in SI}`` of every row (NaN where a
    value is missing), `time` the time signal's name, `where` ``(column,
    places)`` that name it and its rows in messages, `resolution` the
    checked ``time_resolution``; `fields` the keywords of FlightData.
    With ``"split"``, the list of FlightData of the stretches that
    :func:`~._signals.time_pieces` cuts between the rows dropped (any value
    non-finite) and the missing stamps, each as the record's columns, delays
    and trim, the initial state the first's only (which must then start at
    the record's first row). Pieces of fewer than :data:`MIN_PIECE_SAMPLES`
    are dropped, warned `stacklevel` frames up (the user's call); a record
    without a gap is its one piece, whatever its length.
    """
    def data(rows, t, **given):
        return FlightData(t, {k: signals[k][rows] for k in inputs},
                          {k: v[rows] for k, v in signals.items() if k != time and k not in inputs},
                          **{**fields, **given})

    if gaps == "refuse":
        return data(slice(None), checked_time(signals[time], *where, resolution))
    rows = np.flatnonzero(np.logical_and.reduce([np.isfinite(v) for v in signals.values()]))
    pieces = time_pieces(signals[time][rows], rows, *where, resolution) if rows.size else []
    # a record without a gap is kept whatever its length, as "refuse" reads it
    least = 0 if len(pieces) == 1 and rows.size == signals[time].size else MIN_PIECE_SAMPLES
    short = [t for (a, b), t in pieces if b - a < least]
    if short:
        spans = [f"{t[0]:g} s" if t.size == 1 else f"{t[0]:g} to {t[-1]:g} s" for t in short]
        warnings.warn(f"{where[0]}: {len(short)} piece(s) between the record's gaps dropped, "
                      f"shorter than {MIN_PIECE_SAMPLES} samples: {', '.join(spans[:10])}"
                      f"{f' and {len(spans) - 10} more' if len(spans) > 10 else ''}",
                      UserWarning, stacklevel=stacklevel)
    kept = [(rows[a:b], t) for (a, b), t in pieces if b - a >= least]
    if not kept:
        raise ValueError(f"{where[0]}: no piece of {MIN_PIECE_SAMPLES} samples or more is left "
                         f"between the record's gaps ({rows.size} of {signals[time].size} rows "
                         "complete); nothing to estimate from")
    if fields.get("initial_state") is not None and kept[0][0][0] != 0:
        raise ValueError(f"initial_state is the state at the record's first row, but its first "
                         f"piece starts at {where[1][kept[0][0][0]]} ({kept[0][1][0]:g} s), the "
                         "rows before dropped: give that piece's initial state, or none "
                         "(estimate=Nuisance(initial_state=True))")
    return [data(r, t, **({} if j == 0 else {"initial_state": None}))
            for j, (r, t) in enumerate(kept)]
