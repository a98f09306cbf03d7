"""The paper's parameter-estimation experiment (Sec. VI, Tables 1 and 2).

Simulated flight data of the Navion from the unsteady model (Eq. 25-28 with
lag states), sampled at 40 per second with Gaussian measurement noise of
stated size and seed; the parameters ``(C_La)_inf,t, C_mq, C_zde, C_mde``
estimated by :func:`unsteady_ss.output_error` with the quasi-steady model
(the paper's Table 1), with quasi-steady data as the reference case, and
with the unsteady model as the estimator.

Inputs (:func:`elevator_input`): the paper's Fig. 6 uses an impulse; here
``"pulse"`` is a 1-degree, 0.1 s rectangular pulse (a sampled impulse),
``"doublet"`` a 1-degree doublet of 2 x 0.5 s and ``"3211"`` a 1-degree
3-2-1-1 of unit 0.3 s, each starting at 1 s (the named patterns of
:func:`unsteady_ss.multistep` at the units of :data:`INPUT_UNITS`). The tables use the 3-2-1-1 by
default: it excites the short period far better than the pulse (standard
deviations 5 to 7 times smaller at the same noise), so that, as in the
paper's Table 1, the bias of the quasi-steady estimator stands well above
its scatter; the pulse and the doublet are available everywhere. Measured outputs ``u, alpha, q,
theta`` with noise standard deviations :data:`NOISE_STD` (about 0.05 m/s,
0.05 deg, 0.1 deg/s, 0.05 deg), and the accelerometer outputs with
:data:`ACCELEROMETER_NOISE_STD` (0.05 m/s^2 on ``a_x`` and ``a_z``).

Measured outputs (:data:`OUTPUT_SETS`): the paper does not state them.
:func:`tables_by_outputs` runs Tables 1 and 2 for four sets; the set
``alpha, q, a_z`` (:data:`PAPER_OUTPUTS`) reproduces the paper's Table 1
best (over 20 noise seeds the quasi-steady estimator's mean bias is 0.99,
0.86, 0.98 and 1.21 times the paper's for ``CLa_t, Cmq, Czde, Cmde``,
against 0.62, 1.08, 0.33, 0.52 without ``a_z``), and the main job
(:mod:`unsteady_ss.paper.reproduce`) writes it as Table 1;
``table1(outputs=PAPER_OUTPUTS)`` computes it.
:class:`ParameterModel` is :class:`unsteady_ss.ParameterModel`
(any aircraft parameter by name), kept here for existing imports.
"""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import os
import sys as _sys
import threading

import numpy as np

from .._optional import optional_module
from .._threads import limit_process_blas, single_blas_thread
from .._validation import as_choice, as_float_array, as_int, as_positive_scalar
from ..aircraft import Aircraft, navion
from ..aircraft import AERODYNAMICS, fit_aerodynamics
from ..aircraft import TABLE1_ALIASES, ParameterModel
from .._units import STANDARD_GRAVITY
from ..identification import FlightData, multistep, output_error
from ..lti import simulate
from ._monte_carlo_result import MonteCarloResult

__all__ = [
    "TABLE1_PARAMETERS",
    "NOISE_STD",
    "ACCELEROMETER_NOISE_STD",
    "MEASURED_OUTPUTS",
    "OUTPUT_SETS",
    "PAPER_OUTPUTS",
    "INPUT_KINDS",
    "INPUT_UNITS",
    "CASES",
    "ParameterModel",
    "elevator_input",
    "simulate_flight_data",
    "estimate_case",
    "table1",
    "tables_by_outputs",
    "monte_carlo",
]

#: Estimated parameters: name -> Aircraft field.
TABLE1_PARAMETERS = TABLE1_ALIASES
#: Measurement-noise standard deviations (SI: m/s, rad, rad/s, rad).
NOISE_STD = {"u": 0.05, "alpha": np.radians(0.05), "q": np.radians(0.1),
             "theta": np.radians(0.05)}
#: Accelerometer noise [m/s^2; n_z in g]: 0.05 m/s^2 (0.005 g), the order
#: of a flight-test servo accelerometer's noise, gives ``a_z`` of the
#: 3-2-1-1 response (RMS 0.50 m/s^2) a signal-to-noise ratio of 10, between
#: those of ``q`` (8) and ``u`` (15) at :data:`NOISE_STD`: a sensor of the
#: same class as the others.
ACCELEROMETER_NOISE_STD = {"a_x": 0.05, "a_z": 0.05, "n_z": 0.05 / STANDARD_GRAVITY}
#: The default measured outputs of :func:`simulate_flight_data`.
MEASURED_OUTPUTS = ("u", "alpha", "q", "theta")
#: Output sets of :func:`tables_by_outputs`, by their key in results.json.
OUTPUT_SETS = {",".join(s): s for s in (MEASURED_OUTPUTS, ("u", "alpha", "q", "theta", "a_z"),
                                        ("alpha", "q", "theta", "a_z"), ("alpha", "q", "a_z"))}
#: The output set judged the paper's (see the module notes): Tables 1 and 2.
PAPER_OUTPUTS = ("alpha", "q", "a_z")
#: Noise draw order: the rigid-body outputs first (so that the data of
#: :data:`MEASURED_OUTPUTS` are those of earlier versions), then the
#: accelerometers; every set of a seed shares the same noise.
_NOISE_ORDER = MEASURED_OUTPUTS + tuple(ACCELEROMETER_NOISE_STD)
INPUT_KINDS = ("pulse", "doublet", "3211")
#: case -> (aerodynamics of the data, aerodynamics of the estimator)
CASES = {
    "quasisteady_on_unsteady": ("unsteady", "quasisteady"),
    "quasisteady_on_quasisteady": ("quasisteady", "quasisteady"),
    "unsteady_on_unsteady": ("unsteady", "unsteady"),
    # the textbook quasi-steady model with the alpha-dot derivatives of the
    # downwash lag (issue 13): how much of the paper's bias does it remove?
    "alpha_dot_on_unsteady": ("unsteady", "quasisteady_alpha_dot"),
}
SAMPLE_RATE = 40.0  # per second, as in the paper
#: Longest simulated record [s] (144,000 samples at 40/s).
MAX_DURATION = 3600.0
_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


#: The unit time [s] of each :func:`elevator_input` (a named pattern of
#: :func:`unsteady_ss.multistep`): a 0.1 s pulse, a doublet of 2 x 0.5 s, a
#: 3-2-1-1 of unit 0.3 s.
INPUT_UNITS = {"pulse": 0.1, "doublet": 0.5, "3211": 0.3}


def elevator_input(kind, timepts, *, amplitude=np.radians(1.0), start=1.0):
    """Return an elevator history of the experiment [rad].

    Parameters
    ----------
    kind : {"pulse", "doublet", "3211"}
        The pattern, at its unit time of :data:`INPUT_UNITS`.
    timepts : array_like
        [s].
    amplitude : float
        [rad] (default 1 degree).
    start : float
        [s].

    Returns
    -------
    ndarray
        :func:`unsteady_ss.multistep` of the pattern.

    See Also
    --------
    unsteady_ss.multistep : any pattern, unit and amplitude.
    """
    as_choice(kind, "kind", INPUT_KINDS)
    return multistep(timepts, kind, INPUT_UNITS[kind], amplitude, start)


def simulate_flight_data(aircraft=None, *, aerodynamics="unsteady", input_kind="pulse",
                         duration=30.0, noise_std=None, seed=1978, fits=None, outputs=None,
                         elevator=None):
    """Simulated, noisy flight data of the experiment.

    Parameters
    ----------
    aircraft : Aircraft, optional
        Default :func:`unsteady_ss.navion` (its parameters are the "true"
        values).
    aerodynamics : {"unsteady", "quasisteady"}
    input_kind : {"pulse", "doublet", "3211"}
    duration : float
        [s] at 40 samples per second.
    noise_std : dict, optional
        Per measured output, exactly those of `outputs` (default
        :data:`NOISE_STD` and :data:`ACCELEROMETER_NOISE_STD`); zeros for
        noise-free data.
    seed : int
        Seed of ``numpy.random.default_rng``. The noise of every output is
        drawn in one order (:data:`MEASURED_OUTPUTS`, then ``a_x, a_z,
        n_z``) whichever are measured, so that the output sets of one seed
        share their noise.
    fits : AerodynamicFits, optional
    outputs : sequence of str, optional
        Measured outputs, from ``u, alpha, q, theta, a_x, a_z, n_z``
        (default :data:`MEASURED_OUTPUTS`).
    elevator : callable, optional
        ``elevator(timepts) -> ndarray`` [rad], an input of one's own
        instead of `input_kind`'s.

    Returns
    -------
    FlightData
    """
    aircraft = navion() if aircraft is None else _check_aircraft(aircraft)
    as_choice(aerodynamics, "aerodynamics", AERODYNAMICS)
    as_choice(input_kind, "input_kind", INPUT_KINDS)
    duration = as_positive_scalar(duration, "duration")
    if duration < 1.0 / SAMPLE_RATE:  # a record needs two samples
        raise ValueError(f"duration must be at least one sample interval, {1.0 / SAMPLE_RATE:g} s "
                         f"(a record of two samples at {SAMPLE_RATE:g}/s); got {duration!r}")
    if duration > MAX_DURATION:
        raise ValueError(f"duration must be at most {MAX_DURATION:g} s (an hour of data at "
                         f"{SAMPLE_RATE:g}/s); got {duration!r}")
    seed = as_int(seed, "seed", minimum=0)
    outputs = _output_names(outputs)
    defaults = {**NOISE_STD, **ACCELEROMETER_NOISE_STD}
    noise_std = {k: defaults[k] for k in outputs} if noise_std is None else noise_std
    if not isinstance(noise_std, dict) or set(noise_std) != set(outputs):
        raise ValueError(f"noise_std must give the outputs {sorted(outputs)}; got "
                         f"{noise_std!r}")
    noise_std = {k: as_positive_scalar(v, f"noise_std[{k!r}]", allow_zero=True)
                 for k, v in noise_std.items()}
    if elevator is not None and not callable(elevator):
        raise TypeError(f"elevator must be a callable timepts -> ndarray; got "
                        f"{type(elevator).__name__}")
    t = np.arange(0.0, duration + 0.5 / SAMPLE_RATE, 1.0 / SAMPLE_RATE)
    elevator = elevator_input(input_kind, t) if elevator is None else as_float_array(
        elevator(t), "elevator(timepts)", ndim=1)
    if elevator.shape != t.shape:
        raise ValueError(f"elevator(timepts) must have one value per sample ({t.size}); got "
                         f"{elevator.shape}")
    sys = ParameterModel(aircraft, aerodynamics, fits)({})
    y = simulate(np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C), np.asarray(sys.D),
                 elevator[:, None], t[1] - t[0])
    rng = np.random.default_rng(seed)
    noise = {name: rng.standard_normal(t.size) for name in _NOISE_ORDER}
    return FlightData(t, {"elevator": elevator},
                      {name: y[:, sys.output_labels.index(name)] + noise_std[name] * noise[name]
                       for name in outputs})


def _output_names(outputs):
    """`outputs` as a tuple of measurable output names (default :data:`MEASURED_OUTPUTS`)."""
    if outputs is None:
        return MEASURED_OUTPUTS
    if isinstance(outputs, (str, bytes)) or not isinstance(outputs, (list, tuple)) or not outputs:
        raise TypeError(f"outputs must be a nonempty list or tuple of output names; got "
                        f"{outputs!r}")
    for name in outputs:
        as_choice(name, "outputs", _NOISE_ORDER)
    if len(set(outputs)) != len(outputs):
        raise ValueError(f"outputs must name each output once; got {list(outputs)}")
    return tuple(outputs)


def estimate_case(case, *, aircraft=None, input_kind="3211", seed=1978, fits=None,
                  initial=None, duration=30.0, noise_std=None, outputs=None, parameters=None):
    """One case of Table 1: simulate data, estimate, return the result.

    Parameters
    ----------
    case : str
        A key of :data:`CASES`.
    aircraft : Aircraft, optional
        Default :func:`unsteady_ss.navion` (the true values).
    input_kind : {"pulse", "doublet", "3211"}
        Elevator input of :func:`elevator_input` (default ``"3211"``).
    seed : int
        Seed of the measurement noise.
    fits : AerodynamicFits, optional
        Reused (default: fitted here when a model is unsteady).
    initial : dict, optional
        Starting values (default: the true values of `parameters` times 0.8).
    duration : float
        Length of the manoeuvre [s].
    noise_std : dict, optional
        Noise standard deviation per output, as for
        :func:`simulate_flight_data` (default :data:`NOISE_STD`).
    outputs : sequence of str, optional
        Measured outputs (default :data:`MEASURED_OUTPUTS`).
    parameters : sequence of str, optional
        Estimated parameters, distinct names of :class:`ParameterModel`
        (default the four of Table 1, or the names of `initial`); with
        `initial` given too, the same names (else a ValueError).

    Returns
    -------
    dict
        ``{"true": ..., "result": OutputErrorResult, "data": FlightData}``.
        The estimator is bounded by :attr:`ParameterModel.bounds`.
    """
    as_choice(case, "case", tuple(CASES))
    aircraft = navion() if aircraft is None else _check_aircraft(aircraft)
    data_aero, model_aero = CASES[case]
    if fits is None and "unsteady" in (data_aero, model_aero):
        fits = fit_aerodynamics(aircraft)
    data = simulate_flight_data(aircraft, aerodynamics=data_aero, input_kind=input_kind,
                                duration=duration, noise_std=noise_std, seed=seed, fits=fits,
                                outputs=outputs)
    model = ParameterModel(aircraft, model_aero, fits)
    names = None if parameters is None else _parameter_names(parameters)
    if initial is None:
        true = model.values(list(TABLE1_PARAMETERS) if names is None else names)
        initial = {k: 0.8 * v for k, v in true.items()}
    else:
        if not isinstance(initial, dict) or not initial:
            raise TypeError("initial must be a nonempty dict of parameter name -> value")
        if names is not None and set(names) != set(initial):  # which would be estimated?
            raise ValueError(f"parameters {names} and the names of initial {list(initial)} "
                             "differ: give one of them, or both naming the same parameters")
        true = model.values(initial)
    result = output_error(model, initial, data, bounds=model.bounds_for(initial))
    return {"true": true, "result": result, "data": data}


def _parameter_names(parameters):
    """`parameters` as a nonempty list of distinct names (a repeat would be estimated once)."""
    if isinstance(parameters, (str, bytes)) or not hasattr(parameters, "__iter__"):
        raise TypeError(f"parameters must be a sequence of parameter names; got {parameters!r}")
    names = list(parameters)
    if not names or len(set(names)) != len(names):
        raise ValueError(f"parameters must name at least one parameter, each once; got {names}")
    return names


def table1(*, aircraft=None, input_kind="3211", seed=1978, fits=None, outputs=MEASURED_OUTPUTS):
    """Tables 1 and 2 as measured: every case of :data:`CASES`.

    Parameters
    ----------
    aircraft : Aircraft, optional
        Default :func:`unsteady_ss.navion`.
    input_kind : {"pulse", "doublet", "3211"}
        Elevator input (default ``"3211"``).
    seed : int
        Seed of the measurement noise.
    fits : AerodynamicFits, optional
        Reused by every case (default: fitted here).
    outputs : sequence of str
        Measured outputs (default :data:`MEASURED_OUTPUTS`; the main job
        writes :data:`PAPER_OUTPUTS`, the set judged the paper's, as its
        Table 1).

    Returns
    -------
    dict
        ``"table1"``: case -> parameter -> ``{"true", "estimate", "std",
        "std_corrected"}``; ``"table2"``: ``{"parameters", "correlation"}`` of
        the paper's case; ``"runs"``: the :func:`estimate_case` results.
    """
    aircraft = navion() if aircraft is None else aircraft
    fits = fit_aerodynamics(aircraft) if fits is None else fits
    runs, table = {}, {}
    for case in CASES:
        run = estimate_case(case, aircraft=aircraft, input_kind=input_kind, seed=seed, fits=fits,
                            outputs=outputs)
        res = run["result"]
        if not res.success:
            raise RuntimeError(f"case {case}: the estimator did not converge: {res.message}")
        runs[case] = run
        table[case] = {
            k: {"true": run["true"][k], "estimate": res.params[k], "std": res.std[k],
                "std_corrected": None if res.std_corrected is None else res.std_corrected[k]}
            for k in TABLE1_PARAMETERS}
    paper = runs["quasisteady_on_unsteady"]["result"]
    return {"table1": table,
            "table2": {"parameters": list(paper.names), "correlation": paper.corr.tolist()},
            "runs": runs}


def tables_by_outputs(*, aircraft=None, input_kind="3211", seed=1978, fits=None,
                      output_sets=None):
    """Tables 1 and 2 for each measured output set (the paper does not state its own).

    Parameters
    ----------
    aircraft : Aircraft, optional
    input_kind : {"pulse", "doublet", "3211"}
    seed : int
        One seed for every set: they share the noise of their common outputs.
    fits : AerodynamicFits, optional
    output_sets : sequence of sequence of str, optional
        Default the values of :data:`OUTPUT_SETS`.

    Returns
    -------
    dict
        ``"table1_by_outputs"`` and ``"table2_by_outputs"``: ``"u,alpha,..."``
        (the set joined by commas) -> the ``"table1"`` / ``"table2"`` of
        :func:`table1`; ``"runs"``: set -> :func:`table1`'s ``"runs"``.
    """
    aircraft = navion() if aircraft is None else _check_aircraft(aircraft)
    sets = list(OUTPUT_SETS.values()) if output_sets is None else output_sets
    if isinstance(sets, (str, bytes)) or not isinstance(sets, (list, tuple)) or not sets:
        raise TypeError(f"output_sets must be a nonempty list of output sets; got {sets!r}")
    sets = [_output_names(s) for s in sets]
    keys = [",".join(outputs) for outputs in sets]
    if len({frozenset(outputs) for outputs in sets}) != len(sets):  # the same set twice
        raise ValueError(f"output_sets must name each set once (in any order); got {keys}")
    fits = fit_aerodynamics(aircraft) if fits is None else fits
    out = {"table1_by_outputs": {}, "table2_by_outputs": {}, "runs": {}}
    for outputs in sets:
        key = ",".join(outputs)
        tables = table1(aircraft=aircraft, input_kind=input_kind, seed=seed, fits=fits,
                        outputs=outputs)
        out["table1_by_outputs"][key] = tables["table1"]
        out["table2_by_outputs"][key] = tables["table2"]
        out["runs"][key] = tables["runs"]
    return out


def _check_aircraft(aircraft):
    if not isinstance(aircraft, Aircraft):
        raise TypeError(f"aircraft must be an Aircraft; got {type(aircraft).__name__}")
    return aircraft


# --- The Monte-Carlo study (issue 15, item 2: chunked warm workers) ---

#: Worker processes of the default pool.
MONTE_CARLO_WORKERS = 2
#: Default chunks of seeds per worker: few enough that a warm worker's
#: fixed costs are paid rarely, enough for the progress report and for
#: balancing the load.
MONTE_CARLO_CHUNKS_PER_WORKER = 4
#: The aircraft and fits of a pool's worker, set once by its initializer.
_WORKER_MODEL = {}


def _seed_list(seeds):
    """The seeds as a nonempty list of ints >= 0, or a TypeError/ValueError naming them."""
    if isinstance(seeds, (str, bytes)) or not hasattr(seeds, "__iter__"):
        raise TypeError(f"seeds must be a sequence of integers; got {type(seeds).__name__}")
    seeds = [as_int(s, "seeds", minimum=0) for s in seeds]
    if not seeds:
        raise ValueError("seeds must not be empty")
    repeated = sorted({s for s in seeds if seeds.count(s) > 1})
    if repeated:  # the same noise twice would shrink the scatter
        raise ValueError(f"seeds must be distinct (a repeated seed repeats its noise and "
                         f"understates the scatter); got {repeated} more than once")
    return seeds


def _mc_init(aircraft, fits):
    """Initializer of a pool's worker: one BLAS thread, the model's fits kept."""
    limit_process_blas(1)
    _WORKER_MODEL["model"] = (aircraft, fits)


@single_blas_thread
def _mc_task(args):
    """One chunk of seeds: ``[(case, input_kind, seed, success, params, std), ...]``.

    ``args = (case, input_kind, seeds, model)``; ``model`` is ``(aircraft,
    fits)``, or None in a pool's worker (set by :func:`_mc_init`). One BLAS
    thread in every path (serial, pool, any executor), so that the results
    are the same bit for bit wherever a chunk runs.
    """
    case, input_kind, seeds, model = args
    aircraft, fits = _WORKER_MODEL["model"] if model is None else model
    out = []
    for seed in seeds:
        run = estimate_case(case, aircraft=aircraft, input_kind=input_kind, seed=seed,
                            fits=fits)
        res = run["result"]
        out.append((case, input_kind, seed, res.success, res.params, res.std))
    return out


class _Progress:
    """Progress of the study: a callable, tqdm on a terminal, or plain lines on stderr."""

    def __init__(self, progress, total):
        self.progress, self.total, self.done = progress, total, 0
        self.bar = None
        self.terminal = _sys.stderr.isatty()
        if progress is True and self.terminal:
            try:  # a bar where tqdm is installed (the "progress" extra)
                self.bar = optional_module("tqdm").tqdm(total=total, desc="Monte Carlo",
                                                        unit="estimate")
            except ImportError:  # plain lines instead
                self.bar = None

    def update(self, count):
        self.done += count
        if callable(self.progress):
            self.progress(self.done, self.total)
        elif self.bar is not None:
            self.bar.update(count)
        elif self.progress:
            start, end = ("\r", "") if self.terminal else ("", "\n")
            print(f"{start}Monte Carlo: {self.done}/{self.total} estimates", end=end,
                  file=_sys.stderr, flush=True)

    def close(self):
        if self.bar is not None:
            self.bar.close()
        elif self.progress is True and self.terminal:
            print(file=_sys.stderr)


def _mc_pool(workers, aircraft, fits):
    """A pool of warm workers: forked where safe, else spawned.

    Forked (no import in the workers: the pool starts in milliseconds) when
    the process runs no other Python thread and the interpreter is older
    than 3.12, which deprecates forking a process that has threads (it
    counts the BLAS library's too); spawned otherwise (each worker then
    imports the package once, about a second).
    """
    safe_fork = ("fork" in multiprocessing.get_all_start_methods()
                 and threading.active_count() == 1 and _sys.version_info < (3, 12))
    context = multiprocessing.get_context("fork" if safe_fork else "spawn")
    return concurrent.futures.ProcessPoolExecutor(
        max_workers=workers, mp_context=context, initializer=_mc_init,
        initargs=(aircraft, fits))


def _mc_run(chunks, executor, workers, model, report):
    """Results of every chunk, in the order of `chunks` (not of completion)."""
    if executor is None and workers == 0:  # the serial loop, in this process
        results = []
        for case, kind, seeds in chunks:
            results.append(_mc_task((case, kind, seeds, model)))
            report.update(len(seeds))
        return results
    own = executor is None
    saved = {k: os.environ.get(k) for k in _THREAD_VARIABLES}
    if own:
        # one BLAS thread per worker (a spawned worker's numpy reads these at
        # import; a forked one is limited by the initializer), or the threads
        # spin against each other (10-100 times slower)
        os.environ.update({k: "1" for k in _THREAD_VARIABLES})
        executor = _mc_pool(workers, *model)
    try:
        futures = {executor.submit(_mc_task, (case, kind, seeds, None if own else model)): i
                   for i, (case, kind, seeds) in enumerate(chunks)}
        results = [None] * len(chunks)
        for fut in concurrent.futures.as_completed(futures):
            results[futures[fut]] = fut.result()
            report.update(len(chunks[futures[fut]][2]))
        return results
    finally:
        if own:
            executor.shutdown()
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v


def _mc_chunks(cases, input_kinds, seeds, chunksize):
    """``[(case, input_kind, seeds), ...]``: the study in chunks of `chunksize` seeds."""
    return [(c, k, seeds[i:i + chunksize]) for c in cases for k in input_kinds
            for i in range(0, len(seeds), chunksize)]


def _mc_check(cases, input_kinds, executor, progress, workers, chunksize):
    """Validated ``(workers, chunksize)`` (None: the defaults) of :func:`monte_carlo`."""
    for name, values, choices in (("cases", cases, tuple(CASES)),
                                  ("input_kinds", input_kinds, INPUT_KINDS)):
        if isinstance(values, str) or not isinstance(values, (list, tuple)) or not values:
            raise TypeError(f"{name} must be a nonempty list or tuple of names; got {values!r}")
        for value in values:
            as_choice(value, name, choices)
        if len(set(values)) != len(values):  # each seed would count twice in the scatter
            raise ValueError(f"{name} must name each once (a repeat runs every seed again and "
                             f"counts it twice); got {list(values)}")
    if executor is not None and not isinstance(executor, concurrent.futures.Executor):
        raise TypeError(f"executor must be a concurrent.futures.Executor; got "
                        f"{type(executor).__name__}")
    if not (isinstance(progress, bool) or callable(progress)):
        raise TypeError(f"progress must be True, False or a callable; got {progress!r}")
    if workers is not None and executor is not None:
        raise ValueError("give executor or workers, not both (workers sizes the default "
                         "process pool)")
    workers = MONTE_CARLO_WORKERS if workers is None else as_int(workers, "workers", minimum=0)
    if chunksize is not None:
        chunksize = as_int(chunksize, "chunksize", minimum=1)
    return workers, chunksize


def monte_carlo(seeds, *, cases=("quasisteady_on_unsteady",), input_kinds=("3211",),
                aircraft=None, executor=None, progress=True, workers=None, chunksize=None):
    """Estimates over many noise seeds: bias against standard deviation.

    The seeds run in chunks (one task each) on warm workers: the
    aerodynamic fits are made once, here, and handed to each worker once
    (the pool's initializer), and every estimate runs with one BLAS thread,
    so that the results are the same bit for bit on any executor, any
    number of workers and in the serial loop (``workers=0``).

    Parameters
    ----------
    seeds : sequence of int
    cases : sequence of str
        Keys of :data:`CASES`.
    input_kinds : sequence of str
    aircraft : Aircraft, optional
    executor : concurrent.futures.Executor, optional
        Any executor (``client.get_executor()`` of ``dask.distributed``
        works unchanged); default a local process pool of `workers`.
    progress : bool or callable
        ``True`` reports to stderr (a tqdm bar on a terminal where tqdm is
        installed, else a line per chunk); a callable gets ``(done, total)``
        estimates after each chunk; ``False`` is silent.
    workers : int, optional
        Processes of the default pool (default :data:`MONTE_CARLO_WORKERS`);
        0 runs the serial loop in this process. Not with `executor`.
    chunksize : int, optional
        Seeds per task (default: :data:`MONTE_CARLO_CHUNKS_PER_WORKER`
        chunks per worker).

    Returns
    -------
    MonteCarloResult
        A read-only mapping ``(case, input_kind)`` -> parameter -> ``{"true",
        "mean", "bias", "sample_std", "mean_cr_std", "n"}``, plus
        ``"failed"``: the ``(case, input_kind, seed)`` runs that did not
        converge; ``.to_dict()`` / ``.save(path)`` give its JSON form.
    """
    aircraft = navion() if aircraft is None else _check_aircraft(aircraft)
    seeds = _seed_list(seeds)
    workers, chunksize = _mc_check(cases, input_kinds, executor, progress, workers, chunksize)
    if chunksize is None:
        chunksize = -(-len(seeds) // (MONTE_CARLO_CHUNKS_PER_WORKER * max(workers, 1)))
    fits = fit_aerodynamics(aircraft)
    chunks = _mc_chunks(cases, input_kinds, seeds, chunksize)
    report = _Progress(progress, len(seeds) * len(cases) * len(input_kinds))
    try:
        results = [r for chunk in _mc_run(chunks, executor, workers, (aircraft, fits), report)
                   for r in chunk]
    finally:
        report.close()
    return _mc_summary(results, cases, input_kinds, aircraft)


def _mc_summary(results, cases, input_kinds, aircraft):
    """The summary of :func:`monte_carlo` from its results in task order."""
    true = ParameterModel(aircraft, "quasisteady").values(TABLE1_PARAMETERS)  # Table 1's truth
    failed = [(c, k, s) for c, k, s, ok, _, _ in results if not ok]
    summary = {}
    for case in cases:
        for kind in input_kinds:
            rows = [r for r in results if r[0] == case and r[1] == kind and r[3]]
            entry = {}
            for name in TABLE1_PARAMETERS:
                est = np.array([r[4][name] for r in rows])
                crs = np.array([r[5][name] for r in rows])
                entry[name] = {
                    "true": true[name], "mean": float(est.mean()) if est.size else float("nan"),
                    "bias": float(est.mean() - true[name]) if est.size else float("nan"),
                    "sample_std": float(est.std(ddof=1)) if est.size > 1 else float("nan"),
                    "mean_cr_std": float(crs.mean()) if crs.size else float("nan"),
                    "n": int(est.size),
                }
            summary[(case, kind)] = entry
    return MonteCarloResult(summary, failed)


