"""Benchmark: output-error estimation of the four Table 1 parameters, and of twelve.

30 s of simulated unsteady Navion data at 40 samples/s (3-2-1-1 elevator,
the experiment's noise and seed), estimated with the quasi-steady model (the
paper's Table 1 case) from 0.8 x the true values, and with the unsteady
model, its downwash lag constants and nine derivatives free
(:data:`UNSTEADY_PARAMETERS`, from 0.8 x its own values; not affine in
three of them, so its ``least_squares`` Jacobian takes the matrix
derivatives at every point):

* ``unsteady_ss.output_error`` (Gauss-Newton, sensitivity equations), at its
  default tolerances;
* the same with finite-difference sensitivities;
* ``scipy.optimize.least_squares`` (trust-region reflective, at equal
  accuracy, below, and at scipy's default tolerances) on the residuals weighted by the
  known noise standard deviations, (a) with 2-point finite differences and
  (b) handed the package's analytic Jacobian: the sensitivity equations
  (``simulate_with_sensitivities_trusted``, the kernel ``output_error``
  runs) with the matrix derivatives by forward differences of the builder
  (the model is affine in these parameters, as ``output_error``
  confirms), the residuals and the Jacobian from one
  simulation per point (cached). (b) is timed twice: end to end, the
  matrix derivatives (five builds) computed inside the timing as
  ``output_error`` computes its own, and with them handed over for free;
  (c) the same Jacobian from a simulation of its own (residuals by
  ``simulate``, as a user handing ``jac=`` would typically write it).

Equal accuracy: each estimate's distance from its own method's optimum
(the same method run to tolerances of 1e-15), in standard deviations of
the estimate, is printed with the times: a ratio between methods means
something only at comparable distances. ``least_squares`` runs at the
loosest ftol = xtol that ends at most twice as far from its optimum as
``output_error`` does from its own, and also at scipy's defaults (which
land some 25 times closer, for one more evaluation).

Where the time goes: one counted run of each method gives its builder
calls (those for the builder's stated matrix derivatives apart: ``2+1d``),
simulations and sensitivity simulations; times the best time of
one of each (measured alone), they are the time every method spends in the
package's shared primitives, and the rest is the optimiser's own work
(with the primitives' extra cost inside a run). For ``output_error`` both
are also timed directly: the time inside its builder calls and
sensitivity simulations during a run, and the same estimate with every
build and simulation answered from memory (its own work; the memo keys a
simulation by ``A`` and ``B``, enough here, where C, D and the matrix
derivatives do not change).

Interleaved repeats, minimum wall time of each; ``least_squares`` runs
with BLAS limited to one thread, as the package's kernels run (on a
2-core machine at load 4 its second thread made the 12-parameter
finite-difference fit 5.8 times slower, 1.77 s against 0.31 s, which
flattered the ratios). Then the time of building
each model through ``connect_blocks`` (the package's direct interconnection)
against ``control.interconnect`` of the same blocks, and the cost per
Gauss-Newton iteration of ``output_error`` for records of N = 1.2e3, 1.2e4
and 1.2e5 samples (30, 300 and 3000 s), which should grow linearly in N.

Run: ``python benchmarks/bench_estimation.py [--repeat 5] [--no-long]``
"""

import argparse
import contextlib
import time
from typing import NamedTuple

import numpy as np
from scipy import optimize
from threadpoolctl import threadpool_limits

import control

import _record
import _timing
import unsteady_ss as us
from unsteady_ss.aero import _plunge as plunge
from unsteady_ss.aircraft import _longitudinal as longitudinal
from unsteady_ss.identification import _evaluator as evaluator
from unsteady_ss.lti import connect_blocks, connect_named, simulate_with_sensitivities_trusted
from unsteady_ss.paper.experiment import NOISE_STD, TABLE1_PARAMETERS, simulate_flight_data

OUTPUTS = ["u", "alpha", "q", "theta"]


def matrices(sys):
    return [np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D)]


class LeastSquaresProblem:
    """Weighted residuals and their analytic Jacobian for least_squares.

    `affine`: the matrix derivatives are those at the start (the Table 1
    model is affine in its parameters); otherwise they are forward
    differences of the builder at every point (the unsteady model's lag
    constants multiply its lift slopes), p more builds per Jacobian.
    """

    def __init__(self, builder, names, data, start, affine=True):
        self.builder, self.names, self.affine = builder, names, affine
        self.z = np.column_stack([data.outputs[k] for k in OUTPUTS])
        self.sigma = np.array([NOISE_STD[k] for k in OUTPUTS])
        self.u, self.dt = data.inputs["elevator"][:, None], data.dt
        sys = builder(start)
        self.idx = [sys.output_labels.index(k) for k in OUTPUTS]
        self.derivs = self._derivatives(start, matrices(sys))  # the start's, once
        self.simulations = 0  # of the model alone (simulate)
        self.sensitivity_simulations = 0  # with the sensitivity equations
        self._cache = (None, None)

    def _derivatives(self, params, base):
        """Forward differences of the matrices at `params` (matrices `base`), per parameter."""
        derivs = []
        for k in self.names:
            h = 1e-6 * max(1.0, abs(params[k]))
            shifted = matrices(self.builder({**params, k: params[k] + h}))
            derivs.append(tuple((m2 - m) / h for m2, m in zip(shifted, base, strict=True)))
        return derivs

    def _full(self, x):
        return matrices(self.builder(dict(zip(self.names, x, strict=True))))

    def _mats(self, x):
        a, b, c, d = self._full(x)
        return a, b, c[self.idx], d[self.idx]

    def residuals(self, x):
        self.simulations += 1
        a, b, c, d = self._mats(x)
        y = us.simulate(a, b, c, d, self.u, self.dt)
        return ((self.z - y) / self.sigma).ravel()

    def residuals_with_jacobian(self, x):
        full = self._full(x)
        a, b, c, d = full[0], full[1], full[2][self.idx], full[3][self.idx]
        own = self.derivs if self.affine else self._derivatives(
            dict(zip(self.names, x, strict=True)), full)
        derivs = [(da, db, dc[self.idx], dd[self.idx]) for da, db, dc, dd in own]
        self.sensitivity_simulations += 1
        y, sens = simulate_with_sensitivities_trusted(a, b, c, d, derivs, self.u, self.dt, None, 0)
        jac = -np.stack([(s / self.sigma).ravel() for s in sens], axis=1)
        self._cache = (np.array(x), jac)
        return ((self.z - y) / self.sigma).ravel()

    def fresh_jacobian(self, x):
        """The Jacobian from its own simulation (no cache)."""
        self.residuals_with_jacobian(x)
        return self._cache[1]

    def jacobian(self, x):
        if self._cache[0] is None or not np.array_equal(self._cache[0], x):
            self.residuals_with_jacobian(x)
        return self._cache[1]


#: Tolerances of the reference runs: each method to its own optimum.
TIGHT = 1e-15


#: Tolerances tried for least_squares's ftol = xtol, loosest first: the first
#: whose estimate is as close to its optimum as output_error's is to its own
#: (within a factor ACCURACY_FACTOR) is the one at equal accuracy.
TOLERANCES = (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)
#: How much farther from its optimum least_squares may end and still count
#: as equally accurate (the distances come in steps of the iteration's rate).
ACCURACY_FACTOR = 2.0


def _least_squares(fun, x0, jac, tol=None):
    """scipy's trust-region reflective method at ftol = xtol = `tol` (None: its defaults)."""
    tols = {} if tol is None else {"ftol": tol, "xtol": tol}
    return optimize.least_squares(fun, x0, jac=jac, method="trf", **tols)


def _methods(builder, start, data, problem, tol=None):
    """The timed methods: name -> callable returning (estimate vector, iterations, simulations).

    least_squares at ftol = xtol = `tol` (equal accuracy), and two of them
    also at scipy's default tolerances.
    """
    names = list(start)
    x0 = np.array([start[k] for k in names])

    def ours(**kw):
        res = us.output_error(builder, start, data, **kw)
        return np.array([res.params[k] for k in names]), res.iterations, res.simulations

    def scipy_run(make_problem, fun, jac, tol=tol):
        def run():
            p = make_problem()
            p.simulations = p.sensitivity_simulations = 0
            with threadpool_limits(limits=1, user_api="blas"):  # as the package's kernels run
                r = _least_squares(getattr(p, fun), x0,
                                   jac if jac == "2-point" else getattr(p, jac), tol)
            return r.x, int(r.nfev), p.simulations + p.sensitivity_simulations
        return run

    given = lambda: problem  # noqa: E731 - the derivatives computed once, outside the timing
    fresh = lambda: LeastSquaresProblem(builder, names, data, start, problem.affine)  # noqa: E731
    return {
        "output_error": ours,
        "output_error_fd": lambda: ours(
            options=us.OutputErrorOptions(sensitivity="finite_difference")),
        "least_squares_fd": scipy_run(given, "residuals", "2-point"),
        "least_squares_jac_end_to_end": scipy_run(fresh, "residuals_with_jacobian", "jacobian"),
        "least_squares_jac": scipy_run(given, "residuals_with_jacobian", "jacobian"),
        "least_squares_jac_separate": scipy_run(given, "residuals", "fresh_jacobian"),
        "least_squares_fd_scipy_defaults": scipy_run(given, "residuals", "2-point", None),
        "least_squares_jac_end_to_end_scipy_defaults": scipy_run(
            fresh, "residuals_with_jacobian", "jacobian", None),
    }


class CountingBuilder:
    """The builder, counting its calls, those for its matrix derivatives apart (bounds passed on)."""

    def __init__(self, builder):
        self.builder, self.calls, self.bounds = builder, 0, builder.bounds
        self.derivative_calls = 0

    def __call__(self, params):
        self.calls += 1
        return self.builder(params)

    def matrix_derivatives(self, params):
        self.derivative_calls += 1
        return self.builder.matrix_derivatives(params)


def operation_counts(builder, start, data, tol, affine):
    """Per method: builds, model simulations and sensitivity simulations (one counted run)."""
    counts = {}
    for name in _methods(builder, start, data, LeastSquaresProblem(builder, list(start), data,
                                                                   start, affine)):
        counter = CountingBuilder(builder)
        problem = LeastSquaresProblem(counter, list(start), data, start, affine)
        counter.calls = counter.derivative_calls = 0  # the handed-over ones are not counted
        out = _methods(counter, start, data, problem, tol)[name]()
        if name.startswith("output_error"):
            sens = out[2] if name == "output_error" else 0
            plain = out[2] - sens
        else:
            plain, sens = problem.simulations, problem.sensitivity_simulations
            if name.startswith("least_squares_jac_end_to_end"):  # its own problem: sensitivity runs
                plain, sens = 0, out[2]
        counts[name] = {"builds": counter.calls, "derivative_calls": counter.derivative_calls,
                        "simulations": plain, "sensitivity_simulations": sens}
    return counts


def unit_costs(builder, start, data, problem, repeat=30):
    """Milliseconds of one build, one simulation and one sensitivity simulation (4 parameters)."""
    a, b, c, d = problem._mats(np.array(list(start.values())))
    derivs = [(da, db, dc[problem.idx], dd[problem.idx]) for da, db, dc, dd in problem.derivs]
    return {"build_ms": _best_ms(lambda: builder(start), repeat),
            "derivatives_ms": _best_ms(lambda: builder.matrix_derivatives(start), repeat),
            "simulation_ms": _best_ms(lambda: us.simulate(a, b, c, d, problem.u, problem.dt),
                                      repeat),
            "sensitivity_simulation_ms": _best_ms(lambda: simulate_with_sensitivities_trusted(
                a, b, c, d, derivs, problem.u, problem.dt, None, 0), repeat)}


class _Through:
    """`builder` answered through ``call(params)``, its derivatives through ``derivatives``."""

    def __init__(self, builder, call, derivatives):
        self.bounds, self._call, self._derivatives = builder.bounds, call, derivatives

    def __call__(self, params):
        return self._call(params)

    def matrix_derivatives(self, params):
        return self._derivatives(params)


@contextlib.contextmanager
def _sensitivity_simulations(replace):
    """The estimator's sensitivity simulation is ``replace(original)`` inside."""
    original = evaluator.simulate_with_sensitivities_trusted
    evaluator.simulate_with_sensitivities_trusted = replace(original)
    try:
        yield
    finally:
        evaluator.simulate_with_sensitivities_trusted = original


def own_work_ms(builder, start, data, repeat=20, *, simulations=True):
    """Milliseconds of ``output_error`` with its builds (and simulations) answered from memory.

    The estimate is run once to record every model and sensitivity
    simulation it asks for; the timed runs find them recorded, so what
    remains is the estimator's own work (checks, normal equations, steps,
    statistics, the result). With ``simulations=False`` only the builds
    are remembered: the floor of ``output_error`` with this simulator if
    the builder cost nothing.
    """
    models, runs = {}, {}

    def build(params, method=builder):
        key = (method is builder, *sorted(params.items()))
        if key not in models:
            models[key] = method(params)
        return models[key]

    def remembering(simulate_sens):
        def remembered(a, b, *args):
            key = (a.tobytes(), b.tobytes())
            if key not in runs:
                runs[key] = simulate_sens(a, b, *args)
            return runs[key]
        return remembered

    memo = _Through(builder, build, lambda params: build(params, builder.matrix_derivatives))
    replace = remembering if simulations else (lambda original: original)
    with _sensitivity_simulations(replace):
        return _best_ms(lambda: us.output_error(memo, start, data), repeat)


def decompose(best, counts, costs):
    """Per method: ms in builds and simulations, and the rest (the optimiser's own work)."""
    rows = {}
    for k, n in counts.items():
        shared = (n["builds"] * costs["build_ms"]
                  + n["derivative_calls"] * costs["derivatives_ms"] + n["simulations"] * costs["simulation_ms"]
                  + n["sensitivity_simulations"] * costs["sensitivity_simulation_ms"])
        rows[k] = {**n, "builds_and_simulations_ms": shared, "rest_ms": 1e3 * best[k] - shared}
    return rows


def _optima(builder, start, data, problem):
    """Each method's own optimum: output_error and least_squares run to tolerances of 1e-15."""
    x0 = np.array(list(start.values()))
    tight = us.output_error(builder, start, data,
                            options=us.OutputErrorOptions(ftol=TIGHT, xtol=TIGHT))
    theirs = optimize.least_squares(problem.residuals_with_jacobian, x0, jac=problem.jacobian,
                                    method="trf", xtol=TIGHT, ftol=TIGHT, gtol=TIGHT).x
    return np.array([tight.params[k] for k in start]), theirs


def matched_tolerance(problem, x0, theirs, std, target):
    """The loosest of :data:`TOLERANCES` that brings least_squares within `target` std of its optimum."""
    for tol in TOLERANCES:
        x = _least_squares(problem.residuals_with_jacobian, x0, problem.jacobian, tol).x
        if np.max(np.abs(x - theirs) / std) <= target:
            return tol
    return TOLERANCES[-1]


def inside_ms(builder, start, data):
    """Milliseconds spent inside builder calls and sensitivity simulations during one estimate."""
    spent = {"builds_inside_ms": 0.0, "sensitivity_simulations_inside_ms": 0.0}

    def timed(key):
        def wrap(fn):
            def call(*args):
                t0 = time.perf_counter()
                try:
                    return fn(*args)
                finally:
                    spent[key] += 1e3 * (time.perf_counter() - t0)
            return call
        return wrap

    timed_builder = _Through(builder, timed("builds_inside_ms")(builder),
                             timed("builds_inside_ms")(builder.matrix_derivatives))
    best = None
    with _sensitivity_simulations(timed("sensitivity_simulations_inside_ms")):
        for _ in range(5):  # the run with the least time inside the primitives
            spent.update(dict.fromkeys(spent, 0.0))
            us.output_error(timed_builder, start, data)
            if best is None or sum(spent.values()) < sum(best.values()):
                best = dict(spent)
    return best


#: The 12-parameter unsteady case: the unsteady Navion's downwash lag constants
#: (Eq. 16: f, g, h) and nine derivatives free. Its matrices are affine in all
#: but f, g and the tail lift slope, which multiply each other in the tail's
#: lift (the builder states its derivatives, so ``output_error`` asks it for
#: the model and its derivatives once per evaluation, where the affine
#: 4-parameter case needs no call).
UNSTEADY_PARAMETERS = ("f", "g", "h", "cx_u", "cz_u", "cm_u", "cx_alpha", "cm_alpha", "cm_q",
                       "cz_delta_e", "cm_delta_e", "tail_lift_slope")


class Case(NamedTuple):
    """An estimation problem of the comparison."""

    label: str
    builder: object
    start: dict
    data: object
    affine: bool  # whether least_squares's matrix derivatives may be the start's


def cases(ac, fits):
    """The Table 1 case and the 12-parameter unsteady case, on the same unsteady data."""
    data = simulate_flight_data(ac, aerodynamics="unsteady", input_kind="3211", fits=fits)
    unsteady = us.LongitudinalModel(ac, "unsteady", fits)
    return [Case("table1", us.LongitudinalModel(ac, "quasisteady").builder(),
                 {k: 0.8 * ac.value(f) for k, f in TABLE1_PARAMETERS.items()}, data, True),
            Case("unsteady12", unsteady.builder(list(UNSTEADY_PARAMETERS)),
                 {k: 0.8 * v for k, v in unsteady.values(list(UNSTEADY_PARAMETERS)).items()},
                 data, False)]


def compare(case, repeat):
    """One case by every method: best times, counts, estimates, distances."""
    builder, start, data = case.builder, case.start, case.data
    problem = LeastSquaresProblem(builder, list(start), data, start, case.affine)
    est = us.output_error(builder, start, data)
    std = np.array([est.std[k] for k in start])
    ours, theirs = _optima(builder, start, data, problem)
    target = float(np.max(np.abs(np.array([est.params[k] for k in start]) - ours) / std))
    tol = matched_tolerance(problem, np.array(list(start.values())), theirs, std,
                            ACCURACY_FACTOR * target)
    methods = _methods(builder, start, data, problem, tol)
    best, out = _timing.interleaved_best(methods, repeat)
    distance = {k: float(np.max(np.abs(v[0] - (ours if k.startswith("output") else theirs))
                                / std)) for k, v in out.items()}
    between = float(np.max(np.abs(out["output_error"][0] - out["least_squares_jac"][0]) / std))
    parts = decompose(best, operation_counts(builder, start, data, tol, case.affine),
                      unit_costs(builder, start, data, problem))
    parts["output_error"].update(own_work_ms=own_work_ms(builder, start, data),
                                 free_builds_ms=own_work_ms(builder, start, data,
                                                            simulations=False),
                                 **inside_ms(builder, start, data))
    return {"best": best, "iterations": {k: v[1] for k, v in out.items()},
            "simulations": {k: v[2] for k, v in out.items()}, "distance": distance,
            "between": between, "parts": parts, "tolerance": tol}


def _best_ms(fn, repeat):
    """Best wall time of `fn` in milliseconds (after one warm-up call)."""
    fn()
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return 1e3 * best


def build_times(ac, fits, repeat=30):
    """Per model: ms for the whole build, and for connect_blocks against control.interconnect."""
    builders = {
        "quasisteady": lambda: us.longitudinal_model(ac, "quasisteady"),
        "quasisteady_alpha_dot": lambda: us.longitudinal_model(ac, "quasisteady_alpha_dot"),
        "unsteady": lambda: us.longitudinal_model(ac, "unsteady", fits=fits),
        "unsteady, gust": lambda: us.longitudinal_model(ac, "unsteady", fits=fits, gust=True),
        "plunge_tail_lift_model": lambda: us.plunge_tail_lift_model(time_base="half_chords"),
        "delay_tail_lift_model": lambda: us.delay_tail_lift_model(time_base="half_chords"),
    }
    rows = {}
    for label, build in builders.items():
        calls = []

        def spy(blocks, inputs, outputs, name):  # capture the blocks the builder connects
            calls.append((blocks, inputs, outputs, name))
            return connect_blocks(blocks, inputs, outputs, name)

        def kernel_spy(blocks, inputs, outputs, name):  # the aircraft's NamedBlock records
            calls.append(([b.to_statespace() for b in blocks], list(inputs), list(outputs), name))
            return connect_named(blocks, inputs, outputs, name)

        plunge.connect_blocks, longitudinal.connect_named = spy, kernel_spy
        try:
            build()
        finally:
            plunge.connect_blocks, longitudinal.connect_named = connect_blocks, connect_named
        blocks, inputs, outputs, name = calls[-1]
        rows[label] = {
            "model_ms": _best_ms(build, repeat),
            "connect_blocks_ms": _best_ms(lambda: connect_blocks(blocks, inputs, outputs, name),
                                          repeat),
            "control_interconnect_ms": _best_ms(lambda: control.interconnect(
                blocks, inplist=inputs, outlist=outputs, inputs=inputs, outputs=outputs,
                name=name), repeat)}
        r = rows[label]
        print(f"  {label:<24} model {r['model_ms']:7.3f} ms; connect_blocks "
              f"{r['connect_blocks_ms']:7.3f} ms, control.interconnect "
              f"{r['control_interconnect_ms']:7.3f} ms", flush=True)
    return rows


def per_iteration(ac, durations):
    """Seconds per Gauss-Newton iteration of output_error against the record length."""
    builder = us.LongitudinalModel(ac, "quasisteady").builder()
    start = {k: 0.8 * ac.value(f) for k, f in TABLE1_PARAMETERS.items()}
    rows = []
    for duration in durations:
        data = simulate_flight_data(ac, aerodynamics="quasisteady", input_kind="3211",
                                    duration=duration)
        t0 = time.perf_counter()
        res = us.output_error(builder, start, data)
        elapsed = time.perf_counter() - t0
        rows.append({"N": int(data.time.size), "seconds": elapsed, "iterations": res.iterations,
                     "seconds_per_iteration": elapsed / max(res.iterations, 1)})
        print(f"  N = {data.time.size:>6}: {elapsed:7.3f} s, {res.iterations} iterations, "
              f"{1e3 * rows[-1]['seconds_per_iteration']:8.2f} ms per iteration", flush=True)
    return rows


#: Each case's title in the printout and the summary.
TITLES = {"table1": "Table 1 case (4 parameters", "unsteady12": "12-parameter unsteady case "
          "(lag constants f, g, h and nine derivatives of the unsteady model"}


def _print_comparison(c, label):
    """The comparison's table, ratios and time split."""
    best, parts = c["best"], c["parts"]
    print(f"Output-error estimation, {TITLES[label]}), 30 s at 40/s (1201 samples x 4 outputs); "
          f"least_squares at ftol = xtol = {c['tolerance']:g} (equal accuracy) unless named")
    print(f"{'method':<44} {'time [s]':>9} {'iter/nfev':>9} {'sims':>5} {'from optimum [std]':>19}")
    for k in best:
        print(f"{k:<44} {best[k]:9.4f} {c['iterations'][k]:9d} {c['simulations'][k]:5d} "
              f"{c['distance'][k]:19.1e}")
    ratio = c["ratio"]
    print(f"speed-up of output_error: {ratio['least_squares_fd']:.1f}x over least_squares (FD), "
          f"{ratio['least_squares_jac_end_to_end']:.1f}x over least_squares with the analytic "
          f"Jacobian end to end, {ratio['least_squares_jac']:.1f}x when its matrix derivatives "
          f"are handed over (at scipy's defaults: {ratio['least_squares_fd_scipy_defaults']:.1f}x "
          f"and {ratio['least_squares_jac_end_to_end_scipy_defaults']:.1f}x)")
    print(f"output_error and least_squares estimates differ by {c['between']:.3f} std (their "
          "objectives differ: estimated against known noise covariance)")
    print(f"{'where the time goes':<44} {'builds':>7} {'sims':>5} {'sens sims':>9} "
          f"{'builds+sims [ms]':>17} {'rest [ms]':>10}")
    for k, r in parts.items():
        print(f"{k:<44} {_calls(r):>7} {r['simulations']:5d} {r['sensitivity_simulations']:9d} "
              f"{r['builds_and_simulations_ms']:17.2f} {r['rest_ms']:10.2f}")
    oe = parts["output_error"]
    print(f"output_error inside one run: builds {oe['builds_inside_ms']:.2f} ms, sensitivity "
          f"simulations {oe['sensitivity_simulations_inside_ms']:.2f} ms; its own work (builds "
          f"and simulations answered from memory) {oe['own_work_ms']:.2f} ms; with only the builds "
          f"from memory {oe['free_builds_ms']:.2f} ms, which would be "
          f"{1e3 * best['least_squares_fd'] / oe['free_builds_ms']:.1f}x and "
          f"{1e3 * best['least_squares_jac_end_to_end'] / oe['free_builds_ms']:.1f}x")


def _calls(r):
    """A method's builder calls: builds, and the calls for the matrix derivatives (``"2+1d"``)."""
    return f"{r['builds']}+{r['derivative_calls']}d" if r["derivative_calls"] else str(r["builds"])


def _case_summary(c, label, repeat):
    """The benchmarks page's sentences of one case."""
    best, ratio, it, dist, oe = (c["best"], c["ratio"], c["iterations"], c["distance"],
                                 c["parts"]["output_error"])
    return (f"{TITLES[label]}, 1201 samples x 4 outputs, best of {repeat} "
            f"interleaved): `output_error` {1e3 * best['output_error']:.1f} ms "
            f"({it['output_error']} steps, {c['simulations']['output_error']} simulations, "
            f"{dist['output_error']:.0e} std from its optimum); `least_squares` at equal accuracy "
            f"(ftol = xtol = {c['tolerance']:g}, {dist['least_squares_jac']:.0e} std): 2-point FD "
            f"{1e3 * best['least_squares_fd']:.1f} ms, **{ratio['least_squares_fd']:.1f}x**; "
            f"the package's analytic Jacobian end to end "
            f"{1e3 * best['least_squares_jac_end_to_end']:.1f} ms, "
            f"**{ratio['least_squares_jac_end_to_end']:.1f}x** "
            f"({ratio['least_squares_jac']:.1f}x with its matrix derivatives handed over, "
            f"{ratio['least_squares_jac_separate']:.1f}x with a simulation of its own for the "
            f"Jacobian); at scipy's default tolerances {ratio['least_squares_fd_scipy_defaults']:.1f}x"
            f" and {ratio['least_squares_jac_end_to_end_scipy_defaults']:.1f}x. Builder calls + "
            "simulations + sensitivity simulations: "
            + "; ".join(f"{k} {_calls(r)} + {r['simulations']} + {r['sensitivity_simulations']}"
                        for k, r in c["parts"].items() if "defaults" not in k)
            + f". Inside one `output_error` run: builds {oe['builds_inside_ms']:.1f} ms, "
            f"sensitivity simulations {oe['sensitivity_simulations_inside_ms']:.1f} ms, its own "
            f"work {oe['own_work_ms']:.1f} ms; with every build free (from memory) it would take "
            f"{oe['free_builds_ms']:.1f} ms, "
            f"{1e3 * best['least_squares_fd'] / oe['free_builds_ms']:.1f}x and "
            f"{1e3 * best['least_squares_jac_end_to_end'] / oe['free_builds_ms']:.1f}x. ")


def _summary(compared, rows, scaling, builds, repeat):
    """The benchmarks page's line of this benchmark."""
    return ("".join(_case_summary(c, label, repeat) for label, c in compared.items())
            + "Per iteration (Table 1 case): "
            + ", ".join(f"{1e3 * r['seconds_per_iteration']:.1f} ms at N = {r['N']}" for r in rows)
            + " (per sample, relative to N = 1201: " + " / ".join(f"{x:.2f}" for x in scaling)
            + "). Model builds " + ", ".join(
                f"{k} {v['model_ms']:.2f} ms (connect_blocks {v['connect_blocks_ms']:.2f} ms, "
                f"control.interconnect {v['control_interconnect_ms']:.2f} ms)"
                for k, v in builds.items()))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--no-long", action="store_true", help="skip the N = 1.2e5 record")
    args = parser.parse_args()
    ac = us.navion()
    fits = us.fit_aerodynamics(ac)
    compared = {}
    for case in cases(ac, fits):
        c = compared[case.label] = compare(case, args.repeat)
        c["ratio"] = {k: v / c["best"]["output_error"] for k, v in c["best"].items()}
        _print_comparison(c, case.label)
    print("model builds:")
    builds = build_times(ac, fits)
    print("cost per iteration against the record length:")
    durations = (30.0, 300.0) if args.no_long else (30.0, 300.0, 3000.0)
    rows = per_iteration(ac, durations)
    base = rows[0]["seconds_per_iteration"] / rows[0]["N"]
    scaling = [r["seconds_per_iteration"] / r["N"] / base for r in rows]
    summary = _summary(compared, rows, scaling, builds, args.repeat)
    figures = {label: {
        "seconds": c["best"], "iterations": c["iterations"], "simulations": c["simulations"],
        "ratio_to_output_error": c["ratio"], "distance_from_optimum_std": c["distance"],
        "least_squares_tolerance": c["tolerance"],
        "output_error_vs_least_squares_std": c["between"], "time_split": c["parts"]}
        for label, c in compared.items()}
    _record.record("bench_estimation", {
        **figures.pop("table1"), **figures, "per_iteration": rows, "builds_ms": builds,
        "per_sample_scaling": scaling, "repeat": args.repeat}, summary)
    print(summary)


if __name__ == "__main__":
    main()
