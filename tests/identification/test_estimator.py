"""Tests of the output-error estimator and of the paper's experiment.

References: known true parameters (noise-free data must give them back);
the spread of estimates over independent noise seeds (a Monte-Carlo
estimate of the covariance, independent of the Cramér-Rao formula); the
paper's Table 1 for the direction of the quasi-steady estimator's bias.
"""

import concurrent.futures

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss import FlightData, Nuisance, OutputErrorOptions, output_error
from unsteady_ss.paper.experiment import (
    TABLE1_PARAMETERS,
    elevator_input,
    monte_carlo,
    simulate_flight_data,
    table1,
)
from unsteady_ss.paper.reference_data import PAPER_TABLE1

AC = us.navion()
FITS = us.fit_aerodynamics(AC)
TRUE = {k: AC.value(f) for k, f in TABLE1_PARAMETERS.items()}
START = {k: 0.8 * v for k, v in TRUE.items()}
QS = us.LongitudinalModel(AC, "quasisteady").builder()
US = us.LongitudinalModel(AC, "unsteady", FITS).builder()


def _data(builder, kind="3211", duration=20.0, noise=0.0, seed=0, x0=None, bias=None,
          amplitude=np.radians(1.0)):
    t = np.arange(0, duration, 1 / 40)
    de = elevator_input(kind, t, amplitude=amplitude)
    sys = builder({})
    y = control.forced_response(sys, t, de, X0=0 if x0 is None else x0).outputs
    rng = np.random.default_rng(seed)
    outs = {}
    for name, sigma in us.paper.experiment.NOISE_STD.items():
        outs[name] = y[sys.output_labels.index(name)] + noise * rng.normal(0, sigma, t.size)
        if bias:
            outs[name] = outs[name] + bias.get(name, 0.0)
    return FlightData(t, {"elevator": de}, outs)


@pytest.mark.parametrize("builder", [QS, US], ids=["quasisteady", "unsteady"])
@pytest.mark.parametrize("sensitivity", ["equations", "finite_difference"])
def test_noise_free_data_give_the_true_parameters(builder, sensitivity):
    res = output_error(builder, START, _data(builder),
                       options=OutputErrorOptions(sensitivity=sensitivity))
    assert res.success, res.message
    for k, v in TRUE.items():
        assert res.params[k] == pytest.approx(v, rel=1e-6)


def test_sensitivity_equations_and_finite_differences_agree_and_equations_simulate_less():
    data = _data(QS, noise=1.0, seed=3)
    a = output_error(QS, START, data, options=OutputErrorOptions(sensitivity="equations"))
    b = output_error(QS, START, data, options=OutputErrorOptions(sensitivity="finite_difference"))
    for k in TRUE:
        assert a.params[k] == pytest.approx(b.params[k], rel=1e-7)
        assert a.std[k] == pytest.approx(b.std[k], rel=1e-5)
    assert a.simulations < b.simulations / 4


def test_spread_over_seeds_matches_cramer_rao():
    # 40 independent noise seeds, the model is exact (quasi-steady on
    # quasi-steady): the sample std of the estimates must match the mean
    # Cramér-Rao std. With 40 samples the sample std is within about +-35 %
    # (3 sigma) of the true one.
    def one(seed):
        return output_error(QS, START, _data(QS, duration=15.0, noise=1.0, seed=seed))

    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        runs = list(pool.map(one, range(40)))
    assert all(r.success for r in runs)
    for k in TRUE:
        est = np.array([r.params[k] for r in runs])
        crs = np.mean([r.std[k] for r in runs])
        ratio = est.std(ddof=1) / crs
        assert 0.65 < ratio < 1.35, (k, ratio)
        assert abs(est.mean() - TRUE[k]) < 3 * crs / np.sqrt(40) + 1e-12  # unbiased


def test_initial_state_and_bias_estimation():
    x0 = np.array([1.0, 0.02, -0.01, 0.01])
    bias = {"alpha": 0.003, "q": -0.002}
    data = _data(QS, x0=x0, bias=bias)
    # (a bias on u would be confounded with u's initial value: u is a pure
    # integrator that feeds nothing back; the estimator says so, below)
    res = output_error(QS, START, data,
                       estimate=Nuisance(initial_state=True, output_bias=["alpha", "q"]))
    assert res.success, res.message
    for k, v in TRUE.items():
        assert res.params[k] == pytest.approx(v, rel=1e-6)
    assert np.allclose(res.initial_states[0], x0, atol=1e-8)
    assert res.biases[0]["alpha"] == pytest.approx(0.003, abs=1e-9)
    assert res.biases[0]["q"] == pytest.approx(-0.002, abs=1e-9)
    # refused before iterating, naming the combination (x0[u] - bias[u] is free;
    # the first of the two equal entries is +1)
    with pytest.raises(ValueError, match=r"\+1 d\[x0\[u\] of manoeuvre 0\] -1 d\[bias\[u\] "):
        output_error(QS, START, data, estimate=Nuisance(initial_state=True, output_bias=True))
    both = output_error(QS, START, data, estimate=Nuisance(initial_state=True, output_bias=True),
                        options=OutputErrorOptions(check_identifiability=False))
    assert not both.success
    assert "x0[u] of manoeuvre 0" in both.message and "bias[u] of manoeuvre 0" in both.message
    assert both.extra.identifiability.rank == both.extra.identifiability.size - 1


def test_several_manoeuvres_at_once():
    both = [_data(QS, kind="doublet", noise=1.0, seed=5), _data(QS, kind="3211", noise=1.0, seed=6)]
    res = output_error(QS, START, both)
    single = output_error(QS, START, both[1])
    assert res.success
    for k in TRUE:
        assert res.std[k] < single.std[k]  # more data, tighter bounds
        assert abs(res.params[k] - TRUE[k]) < 4 * res.std[k]


def test_colored_residual_correction():
    # White noise: the correction changes little. Low-pass (AR(1), rho 0.95)
    # noise of the same variance: the corrected deviations are much larger.
    white = output_error(QS, START, _data(QS, noise=1.0, seed=7))
    for k in TRUE:
        assert 0.7 < white.std_corrected[k] / white.std[k] < 1.4
    base = _data(QS)
    rng = np.random.default_rng(8)
    colored = {}
    for name, z in base.outputs.items():
        e = rng.normal(0, 1, z.size)
        ar = np.zeros_like(e)
        for i in range(1, e.size):
            ar[i] = 0.95 * ar[i - 1] + e[i]
        colored[name] = z + us.paper.experiment.NOISE_STD[name] * ar / ar.std()
    res = output_error(QS, START, FlightData(base.time, base.inputs, colored))
    for k in TRUE:
        assert res.std_corrected[k] > 2.0 * res.std[k]


def test_bounds_are_respected():
    data = _data(QS, noise=1.0, seed=9)
    res = output_error(QS, START, data, bounds={"Cmq": (-15.0, None)})
    assert res.params["Cmq"] >= -15.0 - 1e-12
    with pytest.raises(ValueError, match="unknown parameter"):
        output_error(QS, START, data, bounds={"Cma": (0, 1)})


def test_unobservable_parameter_is_reported_not_estimated():
    def builder(p):
        return QS({k: v for k, v in p.items() if k != "dummy"})

    data = _data(QS, noise=1.0, seed=10)
    with pytest.raises(ValueError, match=r"rank 4 of 5.*: \+1 d\[dummy\]\. "):
        output_error(builder, {**START, "dummy": 1.0}, data)
    res = output_error(builder, {**START, "dummy": 1.0}, data,
                       options=OutputErrorOptions(check_identifiability=False))
    assert not res.success
    assert "singular" in res.message and "dummy" in res.message
    assert res.extra.identifiability.combinations == ("+1 d[dummy]",)  # a tuple


def test_diverging_start_is_never_a_silent_wrong_answer():
    data = _data(QS, noise=1.0, seed=11)
    # far from the truth (3.88, -18.1, -0.486, -1.07) but inside the
    # aircraft's plausible ranges (CLa_t at most 3 pi), so the first build passes
    far = {"CLa_t": 9.0, "Cmq": 60.0, "Czde": 5.0, "Cmde": 3.0}
    # C_mq = +60 is an unstable start (it grows by e^hundreds over the record)
    with pytest.raises(ValueError, match="initial: the starting model is unstable"):
        output_error(QS, far, data, options=OutputErrorOptions(max_iterations=30))
    far["Cmq"] = -60.0  # far but stable
    res = output_error(QS, far, data, options=OutputErrorOptions(max_iterations=30))
    if res.success:
        for k in TRUE:
            assert abs(res.params[k] - TRUE[k]) < 5 * res.std[k]
    else:
        assert any(text in res.message for text in (
            "no step lowers", "maximum number of iterations", "singular", "excitation",
            "outliers")), res.message


@pytest.mark.parametrize(
    ("make", "match"),
    [(lambda t, z: FlightData(t, {"elevator": z}, {"q": np.where(t > 1, np.nan, z)}), "must be finite"),
     (lambda t, z: FlightData(t, {"elevator": z}, {"q": z[:-3]}), r"outputs\[.q.\] must have the shape \(\d+,\) of time"),
     (lambda t, z: FlightData(np.r_[t[:10], t[12:]], {"elevator": np.r_[z[:10], z[12:]]},
                              {"q": np.r_[z[:10], z[12:]]}), "uniformly spaced"),
     (lambda t, z: FlightData(t, {}, {"q": z}), "nonempty dict")],
)
def test_bad_data_are_clear_errors(make, match):
    t = np.arange(0, 5, 1 / 40)
    with pytest.raises((ValueError, TypeError), match=match):
        make(t, np.sin(t))


def test_no_excitation_and_unknown_names_are_errors():
    t = np.arange(0, 5, 1 / 40)
    zero = FlightData(t, {"elevator": np.zeros_like(t)}, {"q": np.zeros_like(t)})
    with pytest.raises(ValueError, match="do not excite the model"):
        output_error(QS, START, zero)
    data = FlightData(t, {"elevator": np.sin(t)}, {"w": np.sin(t)})
    with pytest.raises(ValueError, match=r"data\[0\]'s outputs \(the default outputs\) "
                                         r"must be one of .*; got 'w'"):
        output_error(QS, START, data)
    data = FlightData(t, {"stick": np.sin(t)}, {"q": np.sin(t)})
    with pytest.raises(ValueError, match=r"lack the model inputs \['elevator'\]"):
        output_error(QS, START, data)


def test_table1_reproduces_the_papers_findings():
    tables = table1(fits=FITS)
    t1 = tables.table1
    qu, uu = t1.quasisteady_on_unsteady, t1.unsteady_on_unsteady
    for k, (true, paper_est, _) in PAPER_TABLE1.items():
        assert qu[k].true == true
        # the quasi-steady estimator's bias points the way the paper's does
        assert np.sign(qu[k].estimate - true) == np.sign(paper_est - true)
        # the unsteady estimator recovers the true value within 3 std
        assert abs(uu[k].estimate - true) < 3 * uu[k].std
    # the large biases stand far above the scatter, as in the paper
    assert abs(qu["CLa_t"].estimate - 3.88) > 5 * qu["CLa_t"].std
    assert abs(qu["Cmq"].estimate + 18.10) > 5 * qu["Cmq"].std
    corr = np.asarray(tables.table2.correlation)
    assert np.allclose(corr, corr.T) and np.allclose(np.diag(corr), 1.0)
    assert tables.table2.parameters == tuple(TABLE1_PARAMETERS)


def test_monte_carlo_runs_through_any_executor_and_reports_progress():
    seen = []
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        mc = monte_carlo(range(3), cases=("unsteady_on_unsteady",), executor=pool,
                         progress=lambda done, total: seen.append((done, total)))
    assert seen[-1] == (3, 3) and not mc.failed
    entry = mc.results[("unsteady_on_unsteady", "3211")].summary
    assert entry["Cmq"].n == 3 and np.isfinite(entry["Cmq"].sample_std)
    with pytest.raises(ValueError, match="cases must be"):
        monte_carlo([1], cases=("nope",))


def test_simulated_flight_data_noise_and_seed():
    a = simulate_flight_data(AC, aerodynamics="quasisteady", duration=5.0, seed=1)
    b = simulate_flight_data(AC, aerodynamics="quasisteady", duration=5.0, seed=1)
    c = simulate_flight_data(AC, aerodynamics="quasisteady", duration=5.0,
                             noise_std={k: 0.0 for k in us.paper.experiment.NOISE_STD})
    assert np.array_equal(a.outputs["q"], b.outputs["q"])
    assert a.dt == pytest.approx(1 / 40)
    noise = a.outputs["q"] - c.outputs["q"]
    assert noise.std() == pytest.approx(np.radians(0.1), rel=0.15)
    with pytest.raises(ValueError, match="kind must be one of"):
        elevator_input("step", a.time)


def test_weak_excitation_is_not_reported_as_success():
    # Review reproducer: a 0.001-degree 3-2-1-1 buries the response in noise;
    # whatever the optimiser does, the result must not claim success.
    data = _data(QS, duration=30.0, noise=1.0, seed=12, amplitude=np.radians(0.001))
    res = output_error(QS, START, data, bounds={"CLa_t": (0.1, None)})
    assert not res.success
    assert "too little excitation" in res.message
    assert max(res.extra.signal_to_noise.values()) < 3


def _refusing(limit):
    """The quasi-steady builder, refusing CLa_t above `limit`."""
    def builder(p):
        if p["CLa_t"] > limit:
            raise ValueError(f"CLa_t > {limit} refused")
        return QS(p)

    return builder


def test_a_step_the_builder_refuses_is_a_failed_step_not_a_crash():
    data = _data(QS, noise=1.0, seed=13)
    res = output_error(_refusing(4.5), {**START, "CLa_t": 4.4}, data)
    assert res.success and res.params["CLa_t"] == pytest.approx(3.88, abs=4 * res.std["CLa_t"])


def test_parameter_model_rejects_unknown_names():
    with pytest.raises(ValueError, match=r"unknown parameters \['Cmx'\]"):
        QS({"Cmx": 1.0})


def test_outliers_are_reported_not_silently_fitted():
    data = _data(QS, noise=1.0, seed=14)
    spiked = {k: v.copy() for k, v in data.outputs.items()}
    spiked["q"][[200, 400, 650]] += 100 * us.paper.experiment.NOISE_STD["q"]
    spiked_data = FlightData(data.time, data.inputs, spiked)
    # three spikes in 4 outputs x 801 samples (0.09 %): a warning, the estimate stands
    res = output_error(QS, START, spiked_data)
    assert res.success and res.extra.outliers["q"] == 3
    assert res.extra.warnings and "outliers" in res.message
    # with no tolerance for outliers: a failure naming them
    res = output_error(QS, START, spiked_data, options=OutputErrorOptions(max_outlier_fraction=0.0))
    assert not res.success and "outliers" in res.message
    # more than the default 0.5 % (16 of 3204): 5 spikes of 60 sigma on each output
    many = {k: v + np.where(np.arange(v.size) % 160 == 80, 60 * us.paper.experiment.NOISE_STD[k],
                            0.0) for k, v in data.outputs.items()}
    res = output_error(QS, START, FlightData(data.time, data.inputs, many))
    assert not res.success and "more than 0.50% of the samples" in res.message
    clean = output_error(QS, START, data)
    assert clean.success and not any(clean.extra.outliers.values())


def _breaking(broken):
    """The quasi-steady builder, returning `broken(model)` once Cmq is below -16.

    The start is Cmq = -14.5 and the estimate -18.1, so the first trial
    step (the one that confirms the affine form) already breaks the
    contract; the derivative builds near the start do not.
    """
    def builder(p):
        model = QS(p)
        return broken(model) if p["Cmq"] < -16.0 else model

    return builder


def _renamed(model):
    return control.ss(model.A, model.B, model.C, model.D, inputs=model.input_labels,
                      outputs=[f"{k}_2" for k in model.output_labels], states=model.state_labels)


def _one_more_state(model):
    n = model.nstates
    a = np.block([[model.A, np.zeros((n, 1))], [np.zeros((1, n)), -np.ones((1, 1))]])
    return control.ss(a, np.vstack([model.B, np.zeros((1, model.ninputs))]),
                      np.hstack([model.C, np.zeros((model.noutputs, 1))]), model.D,
                      inputs=model.input_labels, outputs=model.output_labels)


@pytest.mark.parametrize("sensitivity", ["equations", "finite_difference"])
@pytest.mark.parametrize(("broken", "match"), [
    (_renamed, "builder must return models with the same outputs in the same order"),
    (_one_more_state, "builder must return models with the same states in the same order"),
])
def test_a_builder_breaking_the_contract_in_a_trial_step_is_an_error(broken, match, sensitivity):
    # Regression: the trial step once caught these ValueErrors as a refusal
    # of the parameters and reported "no step lowers the cost".
    data = _data(QS, noise=1.0, seed=17)
    with pytest.raises(ValueError, match=match):
        output_error(_breaking(broken), START, data,
                     options=OutputErrorOptions(sensitivity=sensitivity))


def test_an_overflowing_trial_model_is_a_failed_step():
    # From this start the first undamped steps make the model unstable
    # enough to overflow over the 20 s record (FloatingPointError in the
    # simulator): failed steps, damped further, until the search converges.
    data = _data(QS, noise=1.0, seed=11)
    res = output_error(QS, {"CLa_t": 0.5, "Cmq": -100.0, "Czde": 2.0, "Cmde": 1.0}, data,
                       options=OutputErrorOptions(max_iterations=30))
    assert res.success, res.message
    for k in TRUE:
        assert abs(res.params[k] - TRUE[k]) < 4 * res.std[k]


def test_builder_refusing_the_final_estimate_is_not_a_success():
    data = _data(QS, noise=1.0, seed=15)
    res = output_error(_refusing(3.5), {**START, "CLa_t": 3.2}, data)
    assert not res.success and "refuses the final estimate" in res.message


@pytest.mark.parametrize(("arguments", "error", "match"), [
    ({"data": None}, TypeError, "data must be a FlightData"),
    ({"data": 3.0}, TypeError, "data must be a FlightData"),
    ({"outputs": "q"}, TypeError, "outputs must be a list of names"),
    ({"outputs": [["q"]]}, TypeError, "outputs must be a nonempty string at every position"),
    ({"estimate": {"output_bias": None}}, TypeError, "output_bias must be True, False or"),
    ({"options": {"sensitivity": np.zeros(2)}}, ValueError, "sensitivity must be"),
    ({"options": {"colored_residuals": np.ones(2)}}, TypeError,
     "colored_residuals must be True or False"),
    ({"estimate": {"initial_state": "yes"}}, TypeError, "initial_state must be True or False"),
    ({"estimate": {"output_bias": True}, "options": {"maxiter": 3}}, TypeError,
     "unexpected keyword argument 'maxiter'"),
    ({"estimate": "yes"}, TypeError, "estimate must be a Nuisance"),
    ({"options": {}}, TypeError, "options must be an OutputErrorOptions"),
])
def test_bad_arguments_name_themselves(arguments, error, match):
    # "estimate" and "options" as dicts are the keywords of Nuisance and
    # OutputErrorOptions, made inside the raises block; "yes" and {} as given
    data = arguments.get("data", _data(QS))
    made = {"estimate": Nuisance, "options": OutputErrorOptions}
    with pytest.raises(error, match=match):
        kwargs = {k: made[k](**v) if k in made and v and isinstance(v, dict) else v
                  for k, v in arguments.items() if k != "data"}
        output_error(QS, START, data, **kwargs)


def test_discrete_time_builder_and_bad_bounds_are_errors():
    data = _data(QS, noise=1.0, seed=16)
    with pytest.raises(ValueError, match="continuous-time model"):
        output_error(lambda p: control.c2d(QS(p), 0.025), START, data)
    with pytest.raises(TypeError, match=r"bounds\['Cmq'\] must be a pair"):
        output_error(QS, START, data, bounds={"Cmq": (-20.0,)})
    with pytest.raises(ValueError, match=r"bounds\['Cmq'\] must be finite"):
        output_error(QS, START, data, bounds={"Cmq": (np.nan, 0.0)})


def test_monte_carlo_default_executor_spawns_local_processes():
    mc = monte_carlo([1, 2], cases=("quasisteady_on_quasisteady",), progress=False)
    assert mc.results[("quasisteady_on_quasisteady", "3211")].summary["CLa_t"].n == 2
    assert not mc.failed


def test_experiment_inputs_are_validated():
    t = np.arange(0, 5, 1 / 40)
    with pytest.raises(ValueError, match="amplitude must be finite"):
        elevator_input("3211", t, amplitude=np.nan)
    with pytest.raises(ValueError, match="timepts must be finite"):
        elevator_input("3211", np.r_[t, np.nan])
    with pytest.raises(ValueError, match="noise_std must give the outputs"):
        simulate_flight_data(AC, noise_std={"q": 0.1})
    with pytest.raises(ValueError, match=r"noise_std\['q'\] must be >= 0"):
        simulate_flight_data(AC, noise_std={**us.paper.experiment.NOISE_STD, "q": -1.0})


def test_monte_carlo_runs_on_a_dask_distributed_executor():
    # issue 5: "the executor of a dask.distributed client must work unchanged"
    from distributed import Client

    with Client(processes=False, n_workers=1, threads_per_worker=2,
                dashboard_address="127.0.0.1:0") as client:
        mc = monte_carlo([1, 2], cases=("quasisteady_on_quasisteady",),
                         executor=client.get_executor(), progress=False)
    entry = mc.results[("quasisteady_on_quasisteady", "3211")].summary
    assert entry["CLa_t"].n == 2 and not mc.failed
    assert abs(entry["CLa_t"].mean - 3.88) < 4 * entry["CLa_t"].mean_cr_std


def _lag_in_units(scale):
    """``y' = -a y + b u`` with ``b`` given in units 1/`scale` as large (``b = b_given / scale``)."""
    def builder(p):
        return control.ss([[-p["a"]]], [[p["b"] / scale]], [[1.0]], [[0.0]], inputs=["u"],
                          outputs=["y"], states=["x"])
    return builder


def test_a_parameter_in_other_units_gives_the_same_estimate():
    # audit: the rank test inside the iteration was made on the unscaled
    # information matrix, so a parameter in units 1e9 times smaller (its
    # diagonal entry 1e-18 of the other's) was declared unidentifiable,
    # though the start check, on the unit-diagonal matrix, passed. The
    # estimate must not depend on the units: b in the rescaled units is
    # 1e9 times the unscaled b, and the standard deviation with it.
    t = np.arange(0.0, 6.0, 0.02)
    u = us.multistep(t, "3211", 0.4, 1.0, start=0.5)
    clean = control.forced_response(_lag_in_units(1.0)({"a": 2.0, "b": 1.5}), t, u).outputs
    data = FlightData(t, {"u": u}, {"y": clean + 0.02 * np.random.default_rng(4).standard_normal(
        t.size)})
    plain = output_error(_lag_in_units(1.0), {"a": 1.6, "b": 1.2}, data)
    scaled = output_error(_lag_in_units(1e9), {"a": 1.6, "b": 1.2e9}, data)
    assert plain.success and scaled.success, (plain.message, scaled.message)
    assert scaled.params["a"] == pytest.approx(plain.params["a"], rel=1e-6)
    assert scaled.params["b"] == pytest.approx(1e9 * plain.params["b"], rel=1e-6)
    assert scaled.std["b"] == pytest.approx(1e9 * plain.std["b"], rel=1e-5)


def test_fewer_samples_than_parameters_are_refused():
    # 4 samples of one output for the 4 parameters of START: no residual left
    t = np.arange(4) / 40
    data = FlightData(t, {"elevator": np.ones(4)}, {"q": np.ones(4)})
    with pytest.raises(ValueError, match=r"^too few samples \(4 x 1 outputs\) for 4 parameters$"):
        output_error(QS, START, data)


def test_an_overflowing_nonlinear_start_is_refused_naming_initial():
    # x' = a x^2 + 1 from 0 reaches infinity at t = pi / (2 sqrt(a)), 0.7 s for a = 5,
    # within the 2 s record; a nonlinear start has no eigenvalue test before its first
    # simulation
    def blowing_up(p):
        return control.nlsys(lambda t, x, u, q: np.array([q["a"] * x[0] ** 2 + u[0]]), None,
                             params=dict(p), states=["x"], inputs=["u"], outputs=["x"])

    t = np.arange(0.0, 2.0, 0.05)
    data = FlightData(t, {"u": np.ones_like(t)}, {"x": t})
    with pytest.raises(ValueError, match=r"^initial: the starting model's response overflows "
                                         r"\(.*\); the starting values give an unstable model"):
        output_error(blowing_up, {"a": 5.0}, data)


@pytest.mark.parametrize("error", [KeyError("Cmq"), KeyError()])
def test_a_key_error_of_the_builder_not_about_initial_reaches_the_caller(error):
    # a KeyError of a name initial does give (or of none) is the builder's own
    # fault: raised as it is, not reported as a name initial lacks
    def broken(p):
        raise error

    with pytest.raises(KeyError) as info:
        output_error(broken, START, _data(QS, duration=5.0))
    assert info.value is error
