"""Frequency-domain estimates of a delayed transfer function, and equation error against output error.

References. The delay case: the truth the data are simulated with
(``control.forced_response`` of ``b / (s^2 + c s + w2)`` on the sweep
shifted by ``tau``, a whole number of samples: the exact delayed response
of the linear-hold input), with white noise on the output; the estimates
(``tau`` among them) lie within a few Cramér-Rao bounds of it, and the
bounds agree with the scatter over 100 noise seeds (ratio within 0.8 to
1.25: the sampling spread of a standard deviation of 100 draws is 7 %).
The equation-error case: the short-period truth, and frequency-domain
output error on the same transforms (a second method, unbiased by noise
on the states): on low-noise data both agree within their bounds (and 1 %).
"""

import control
import numpy as np
import pytest
from _scatter_check import check_scatter

import unsteady_ss as us

DT = 0.02
T = np.arange(0.0, 40.0, DT)
SHIFT = 4  # samples: tau = 0.08 s
TRUTH = {"w2": 9.0, "c": 2.4, "b": 4.0, "tau": SHIFT * DT}
OMEGA = np.arange(6, 200) * 2 * np.pi / (T.size * DT)  # DFT bins, 0.94 to 31 rad/s


def delayed(p):
    return us.with_delay(control.tf([p["b"]], [1.0, p["c"], p["w2"]], inputs="elevator",
                                    outputs="q"), p["tau"])


def _sweep(band, amplitude=1.0, end=32.0):
    u = np.zeros(T.size)
    on = T <= end
    u[on] = us.frequency_sweep(T[on], band, amplitude, method="logarithmic")
    return u


U = _sweep((0.3, 12.0))
U_SHIFTED = np.concatenate([np.zeros(SHIFT), U[:-SHIFT]])
CLEAN = control.forced_response(delayed(TRUTH).sys, T, U_SHIFTED).outputs
CLEAN_FD = us.fourier_transform(us.FlightData(T, {"elevator": U}, {"q": CLEAN}), OMEGA)
START = {"w2": 6.0, "c": 1.5, "b": 3.0, "tau": 0.03}


def estimate(seed, noise=0.05):
    e = noise * np.random.default_rng(seed).standard_normal(T.size)
    noise_fd = us.fourier_transform(us.FlightData(T, {"elevator": U}, {"q": e}), OMEGA)
    fd = us.FrequencyData(OMEGA, CLEAN_FD.inputs,  # the transform is linear in the signal
                          {"q": CLEAN_FD.outputs["q"] + noise_fd.outputs["q"]})
    return us.frequency_output_error(delayed, START, fd)


def test_a_delayed_transfer_function_is_estimated_with_its_delay_within_the_bounds():
    clean = us.frequency_output_error(delayed, START, CLEAN_FD)
    assert clean.success
    for k, v in TRUTH.items():
        assert clean.params[k] == pytest.approx(v, rel=1e-4)
    runs = [estimate(seed) for seed in range(100)]
    check_scatter(runs, TRUTH, (0.8, 1.25))
    # the Padé state space of the estimate reproduces the data in time
    fit = delayed(runs[0].params).to_statespace()
    y = control.forced_response(fit, T, U).outputs
    assert np.sqrt(np.mean((y - CLEAN) ** 2)) < 0.02 * np.sqrt(np.mean(CLEAN ** 2))


def short_period(p):
    a = [[p["Za"], 1.0], [p["Ma"], p["Mq"]]]
    return control.ss(a, [[p["Zd"]], [p["Md"]]], np.eye(2), np.zeros((2, 1)),
                      inputs=["elevator"], outputs=["alpha", "q"], states=["alpha", "q"])


SP_TRUTH = {"Za": -1.2, "Zd": -0.1, "Ma": -8.0, "Mq": -1.5, "Md": -6.0}


def _short_period_records(noise, seed=3):
    rng = np.random.default_rng(seed)
    records = []
    for band in ((0.3, 8.0), (0.6, 12.0)):
        u = _sweep(band, 0.05)
        y = control.forced_response(short_period(SP_TRUTH), T, u).outputs
        measured = {k: y[i] + noise * rng.standard_normal(T.size)
                    for i, k in enumerate(["alpha", "q"])}
        records.append(us.fourier_transform(us.FlightData(T, {"elevator": u}, measured), OMEGA))
    return records


def test_equation_error_finds_the_truth_and_agrees_with_output_error_on_low_noise_data():
    records = _short_period_records(2e-4)
    start = {k: 0.5 * v for k, v in SP_TRUTH.items()}
    ee = us.frequency_equation_error(short_period, start, records)
    oe = us.frequency_output_error(short_period, start, records)
    assert ee.success and oe.success and ee.iterations <= 3
    assert tuple(ee.noise_cov) == ("alpha", "q")  # the two state equations
    for k, v in SP_TRUTH.items():
        assert abs(ee.params[k] - v) < 4 * ee.std[k]
        assert abs(ee.params[k] - oe.params[k]) < 2 * np.hypot(ee.std[k], oe.std[k])
        assert abs(ee.params[k] - oe.params[k]) < 0.01 * abs(v)
        assert ee.std[k] < 0.05 * abs(v)
    assert us.FrequencyOutputErrorResult.from_dict(ee.to_dict()) == ee


def test_equation_error_fits_only_the_equations_the_parameters_enter_and_names_bad_input():
    records = _short_period_records(1e-3)

    def pitch_only(p):
        return short_period({**SP_TRUTH, **p})

    res = us.frequency_equation_error(pitch_only, {"Ma": -5.0, "Mq": -1.0, "Md": -4.0}, records)
    assert tuple(res.noise_cov) == ("q",) and res.success
    for k in ("Ma", "Mq", "Md"):
        assert abs(res.params[k] - SP_TRUTH[k]) < 4 * res.std[k]
    with pytest.raises(TypeError, match="control.StateSpace"):
        us.frequency_equation_error(lambda p: delayed(TRUTH), {"b": 1.0}, CLEAN_FD)
    with pytest.raises(ValueError, match="lacks the model's states"):
        us.frequency_equation_error(short_period, SP_TRUTH, CLEAN_FD)
    with pytest.raises(ValueError, match="states"):
        us.frequency_equation_error(short_period, SP_TRUTH, records, states=["theta"])
    with pytest.raises(ValueError, match="no state equation"):
        us.frequency_equation_error(pitch_only, {"unused": 1.0}, records)


def test_the_state_space_path_agrees_with_the_generic_one_and_builds_p_plus_three_times():
    # reference: the same builder through the generic path (a zero delay: python-control's
    # evaluation at j omega and central differences of whole responses), a second method
    records = _short_period_records(2e-3)
    start = {k: 0.7 * v for k, v in SP_TRUTH.items()}
    fast = us.frequency_output_error(short_period, start, records)
    generic = us.frequency_output_error(lambda p: us.with_delay(short_period(p), 0.0), start,
                                        records)
    assert fast.success and generic.success and fast.extra.builds <= len(SP_TRUTH) + 3
    for k in SP_TRUTH:
        assert fast.params[k] == pytest.approx(generic.params[k], rel=1e-6)
        assert fast.std[k] == pytest.approx(generic.std[k], rel=1e-4)

    def bilinear(p):  # Ma * Mq enters A: not affine, every model built
        return short_period({**p, "Mq": p["Mq"] * p["Ma"] / SP_TRUTH["Ma"]})

    res = us.frequency_output_error(bilinear, start, records)
    assert res.success and res.extra.builds > 3 * len(SP_TRUTH)
    assert res.params["Za"] == pytest.approx(fast.params["Za"], rel=1e-6)


def test_a_builder_of_frequency_response_data_gives_the_transfer_functions_estimate():
    # reference: the same model as a transfer function (python-control evaluates both)
    def as_frd(p):
        return control.frd(delayed({**p, "tau": 0.0}).sys, OMEGA)

    clean = {"w2": 9.0, "c": 2.4, "b": 4.0}
    y = control.forced_response(delayed({**clean, "tau": 0.0}).sys, T, U).outputs
    noise = 0.05 * np.random.default_rng(8).standard_normal(T.size)
    fd = us.fourier_transform(us.FlightData(T, {"elevator": U}, {"q": y + noise}), OMEGA)
    start = {"w2": 6.0, "c": 1.5, "b": 3.0}
    by_frd = us.frequency_output_error(as_frd, start, fd)
    by_tf = us.frequency_output_error(lambda p: delayed({**p, "tau": 0.0}).sys, start, fd)
    assert by_frd.success and by_tf.success
    for k in start:
        assert by_frd.params[k] == pytest.approx(by_tf.params[k], rel=1e-8)
        assert abs(by_frd.params[k] - clean[k]) < 4 * by_frd.std[k]


def test_a_delay_started_at_zero_is_differentiated_one_sided():
    # with_delay refuses a negative delay: the derivative at tau = 0 is a forward difference
    res = us.frequency_output_error(delayed, {**START, "tau": 0.0}, CLEAN_FD)
    assert res.success and res.params["tau"] == pytest.approx(TRUTH["tau"], rel=1e-4)
    with pytest.raises(ValueError, match="tau"):
        us.with_delay(delayed(TRUTH).sys, -1e-9)


def _cost(sys, records):
    """``K log det S`` of a model's residuals, by python-control's evaluation at j omega."""
    v = np.concatenate([np.stack([rec.outputs[k] for k in ("alpha", "q")])
                        - sys(1j * rec.omega, squeeze=False)[:, 0] * rec.inputs["elevator"]
                        for rec in records], axis=1)
    return v.shape[1] * np.linalg.slogdet(v @ v.conj().T / v.shape[1])[1]


def test_an_affine_builder_is_called_p_plus_two_times_and_a_refused_affine_estimate_is_refit():
    # reference: the builder's calls, counted by a wrapper: the start, its p forward
    # differences and the one build at the estimate that confirms the affine form. A builder
    # that refuses the affine form's estimate (Md below -5.5, the data's -6.0) is fitted by
    # building its models: python-control's evaluation of the model it builds at the returned
    # estimate gives the reported cost (a built model's, not the affine prediction's)
    records = _short_period_records(2e-3)
    start = {k: 0.7 * v for k, v in SP_TRUTH.items()}
    calls = []

    def counted(p):
        calls.append(p)
        return short_period(p)

    res = us.frequency_output_error(counted, start, records)
    assert res.success and len(calls) == res.extra.builds == len(SP_TRUTH) + 2
    assert res.cost_history[-1] == pytest.approx(_cost(short_period(res.params), records),
                                                 rel=1e-9)

    def bounded(p):
        if p["Md"] < -5.5:
            raise ValueError(f"Md must be >= -5.5; got {p['Md']}")
        return short_period(p)

    capped = us.frequency_output_error(bounded, start, records)
    assert capped.params["Md"] >= -5.5 and capped.extra.builds > 3 * len(SP_TRUTH)
    assert capped.cost_history[-1] == pytest.approx(_cost(bounded(capped.params), records),
                                                    rel=1e-9)
    assert capped.cost_history[-1] < capped.cost_history[0]


def test_the_fit_diagnostics_of_parts_on_one_frequency_array_are_each_part_s_own():
    # reference: the same parts each on a copy of its frequencies (every part's statistics
    # computed alone, as for records on different time arrays)
    from unsteady_ss.identification._diagnostics import fit_diagnostics

    rng = np.random.default_rng(2)
    first, second = np.linspace(1.0, 9.0, 40), np.linspace(0.5, 12.0, 60)
    times = [first, first, second, second]
    parts = [rng.standard_normal((t.size, 2)) for t in times]
    fits = [p + rng.standard_normal(p.shape) for p in parts]
    args = (parts, fits, [p - f for p, f in zip(parts, fits)], np.array([0.5, 2.0]),
            np.array([[1.0, 2.0], [3.0, 0.5]]), ["y", "z"])
    shared = fit_diagnostics(times, *args)
    apart = fit_diagnostics([t.copy() for t in times], *args)
    assert shared == apart and shared.manoeuvre_samples == (40, 40, 60, 60)


def test_a_builder_affine_only_near_the_start_is_fitted_to_the_truth():
    # reference: the truth the noise-free data are simulated with (control.forced_response
    # of the builder's own model at a = 2.5, b = 3). The builder is affine for a < 1.9 only:
    # the first step of the fit started at a = 0.05 stays there, so the affine form passes
    # its first check and fails the final one, and the fit resumes building every model
    def lag(p):
        a = p["a"] + 5.0 * max(p["a"] - 1.9, 0.0) ** 2
        return control.ss([[-a]], [[p["b"]]], [[1.0]], [[0.0]], inputs="u", outputs="y")

    t = np.arange(0.0, 60.0, 0.02)
    u = us.frequency_sweep(t, (0.2, 8.0), 1.0) * (t < 50.0)
    y = control.forced_response(lag({"a": 2.5, "b": 3.0}), t, u).outputs
    fd = us.fourier_transform(us.FlightData(t, {"u": u}, {"y": y}),
                              np.arange(10, 400) * 2 * np.pi / 60.0)
    res = us.frequency_output_error(lag, {"a": 0.05, "b": 1.0}, fd)
    assert res.success
    assert res.params["a"] == pytest.approx(2.5, rel=1e-5)  # not 4.3, the affine form's
    assert res.params["b"] == pytest.approx(3.0, rel=1e-5)


def test_a_known_input_delay_of_the_record_is_applied_to_its_transform():
    # Regression: FlightData.input_delays were dropped by fourier_transform, and the
    # undelayed model was fitted to the delayed response (w2 7.50 for 9, b 3.33 for 4,
    # "converged"). The truth: the simulation of the undelayed plant on the input
    # shifted by tau (above); the record holds the input as measured, with its delay.
    record = us.FlightData(T, {"elevator": U}, {"q": CLEAN}, input_delays={"elevator": SHIFT * DT})
    fd = us.fourier_transform(record, OMEGA)

    def plain(p):
        return control.tf([p["b"]], [1.0, p["c"], p["w2"]], inputs="elevator", outputs="q")

    start = {k: v for k, v in START.items() if k != "tau"}
    est = us.frequency_output_error(plain, start, fd)
    assert est.success
    for k in start:
        assert est.params[k] == pytest.approx(TRUTH[k], rel=1e-4)
