"""Known input time delays: ``FlightData(..., input_delays={...})``.

Reference: ``control.forced_response`` (python-control's own discretisation)
on a grid forty times finer than the samples, with the delayed input
``u(t - tau)`` evaluated there; the grid holds every breakpoint ``t_k + tau``
of the delayed piecewise-linear input, so its linear interpolation is exact
and the reference is the exact response, to python-control's rounding.
"""

import re

import control
import numpy as np
import pytest

import test_state_bias as sp
from unsteady_ss import FlightData, Nuisance, OutputErrorOptions, output_error
from unsteady_ss.identification import _evaluator
from unsteady_ss.identification._flight_data import MAX_DELAY_REFINEMENT

DT = 0.02


def _two_input_model(p):
    """Short period with a second (flap-like) input on the alpha equation."""
    p = {**sp.TRUE, **p}
    sys = sp.short_period(p)
    b = np.hstack([sys.B, [[p.get("z_f", -0.3)], [p.get("m_f", 2.0)]]])
    return control.ss(sys.A, b, sys.C, np.zeros((2, 2)), states=["alpha", "q"],
                      inputs=["elevator", "flap"], outputs=["alpha", "q"])


def _inputs(t):
    return {"elevator": sp._elevator("3211", t), "flap": 0.01 * np.sin(1.3 * t) * (t > 0.5)}


def _reference(delays, t, factor=40):
    """The exact response at the samples from a `factor` times finer control.forced_response."""
    fine = np.linspace(t[0], t[-1], factor * (t.size - 1) + 1)
    u = _inputs(t)
    drive = np.vstack([np.interp(fine - delays.get(k, 0.0), t, u[k]) for k in u])
    y = control.forced_response(_two_input_model(sp.TRUE), fine, drive).outputs
    return {"alpha": np.asarray(y[0, ::factor]), "q": np.asarray(y[1, ::factor])}


def _estimate_outputs(data):
    """The model's outputs at the truth through output_error's own evaluation (0 iterations)."""
    res = output_error(_two_input_model, {"m_q": sp.TRUE["m_q"]}, data,
                       options=OutputErrorOptions(max_iterations=1, min_snr=0))
    return res.fitted[0], res


def test_input_delays_are_exact_between_samples():
    t = np.arange(0, 6 + DT / 2, DT)
    delays = {"elevator": 0.05, "flap": 0.013}  # 2.5 and 0.65 samples: r = 20
    exact = _reference(delays, t)
    data = FlightData(t, _inputs(t), exact, input_delays=delays)
    assert data.refinement == 20
    fitted, res = _estimate_outputs(data)
    for k in exact:
        scale = np.abs(exact[k]).max()
        assert np.max(np.abs(fitted[k] - exact[k])) < 1e-9 * scale, k
    # the naive alternative (delayed input sampled at t_k, then linear
    # between samples) misses the sub-sample breakpoints: 1e-4 of the peak
    naive = FlightData(t, {k: np.interp(t - delays[k], t, v) for k, v in _inputs(t).items()},
                       exact)
    wrong, _ = _estimate_outputs(naive)
    assert np.max(np.abs(wrong["q"] - exact["q"])) > 1e-4 * np.abs(exact["q"]).max()


def test_an_input_delay_of_a_25th_of_a_sample_grid_is_exact():
    # 0.0104 s at dt = 0.02 s is 0.52 = 13/25 samples: r = 25; the reference
    # grid, 50 times finer, holds every breakpoint
    t = np.arange(0, 4 + DT / 2, DT)
    delays = {"flap": 0.0104}
    exact = _reference(delays, t, factor=50)
    data = FlightData(t, _inputs(t), exact, input_delays=delays)
    assert data.refinement == 25
    fitted, _ = _estimate_outputs(data)
    for k in exact:
        assert np.max(np.abs(fitted[k] - exact[k])) < 1e-9 * np.abs(exact[k]).max(), k


def test_input_delays_whole_samples_and_zero():
    t = np.arange(0, 4 + DT / 2, DT)
    exact = _reference({"elevator": 0.04}, t)
    data = FlightData(t, _inputs(t), exact, input_delays={"elevator": 0.04, "flap": 0.0})
    assert data.refinement == 1
    fitted, _ = _estimate_outputs(data)
    assert np.max(np.abs(fitted["q"] - exact["q"])) < 1e-9 * np.abs(exact["q"]).max()


def test_output_error_with_known_delays_recovers_the_truth():
    t = np.arange(0, 8 + DT / 2, DT)
    delays = {"elevator": 0.05}
    data = FlightData(t, _inputs(t), _reference(delays, t), input_delays=delays)
    start = {k: 0.8 * v for k, v in sp.TRUE.items()}
    res = output_error(_two_input_model, start, data)
    assert res.success, res.message
    for k, v in sp.TRUE.items():
        assert res.params[k] == pytest.approx(v, rel=1e-6), k
    ignored = output_error(_two_input_model, start, FlightData(t, _inputs(t), data.outputs))
    assert max(ignored.noise_cov.values()) > 1e6 * max(res.noise_cov.values())


def test_input_delays_are_validated():
    t = np.arange(0, 1, DT)
    u, z = _inputs(t), {"alpha": np.zeros(t.size)}
    with pytest.raises(ValueError, match=r"input_delays \(inputs of the data\) must be one of "
                                         r"'elevator', 'flap'; got 'rudder'"):
        FlightData(t, u, z, input_delays={"rudder": 0.1})
    with pytest.raises(ValueError, match=r"input_delays\['elevator'\]"):
        FlightData(t, u, z, input_delays={"elevator": -0.01})
    with pytest.raises(ValueError, match=rf"input_delays\['flap'\] = 0.0137 s.*r <= "
                                         rf"{MAX_DELAY_REFINEMENT}"):
        FlightData(t, u, z, input_delays={"elevator": 0.01, "flap": 0.0137})
    with pytest.raises(TypeError, match="input_delays must be a dict"):
        FlightData(t, u, z, input_delays=[0.1])
    # a delay beyond the record (a delay in ms given as s) left the model only the first
    # sample; 1e308 s raised an OverflowError
    duration = float(t[-1] - t[0])
    for delay in (duration, duration + DT, 1e308):  # as long as the record drives nothing too
        with pytest.raises(ValueError, match=re.escape(f"input_delays['elevator'] = {delay:g} s "
                                                       f"must be shorter than the record "
                                                       f"({duration:g} s")):
            FlightData(t, u, z, input_delays={"elevator": delay})
    data = FlightData(t, u, z, input_delays={"elevator": 0.01})
    with pytest.raises(TypeError):
        data.input_delays["elevator"] = 0.0  # read-only, like the rest of the record


@pytest.mark.parametrize("delay", [0.98, 50.0, 1e300])
def test_an_input_delay_as_long_as_the_record_is_refused_naming_it_and_the_record(delay):
    # audit: a delay of the record's length or longer (50 s, even 1e300 s,
    # on a 0.98 s record) was accepted; the delayed input then holds its
    # first sample throughout, and the estimator's later refusal (the data
    # identify nothing) did not name the delay
    t = np.arange(0, 1, DT)  # 50 samples: the record lasts 49 * 0.02 = 0.98 s
    u, z = _inputs(t), {"alpha": np.zeros(t.size)}
    with pytest.raises(ValueError, match=r"input_delays\['flap'\] = .* s must be shorter than "
                                         r"the record \(0\.98 s"):
        FlightData(t, u, z, input_delays={"elevator": 0.0, "flap": delay})
    assert FlightData(t, u, z, input_delays={"flap": 0.96}).input_delays["flap"] == 0.96


def test_input_delays_with_finite_differences_initial_states_and_constants():
    t = np.arange(0, 6 + DT / 2, DT)
    delays = {"elevator": 0.05}
    rng = np.random.default_rng(7)
    data = FlightData(t, _inputs(t), {k: v + rng.normal(0, 0.05 * v.std(), v.size)
                                      for k, v in _reference(delays, t).items()},
                      input_delays=delays)
    start = {k: 0.8 * v for k, v in sp.TRUE.items()}
    kw = {"estimate": Nuisance(initial_state=True, state_bias=["q"])}
    eq = output_error(_two_input_model, start, data, **kw)
    fd = output_error(_two_input_model, start, data, **kw,
                      options=OutputErrorOptions(sensitivity="finite_difference"))
    assert eq.success and fd.success
    for k in eq.params:
        assert fd.params[k] == pytest.approx(eq.params[k], rel=1e-5, abs=1e-8), k


@pytest.mark.parametrize("pieces", [1, 7])
def test_a_delayed_record_simulated_in_pieces_is_exact(monkeypatch, pieces):
    # audit: the grid r times finer was simulated whole, every sensitivity
    # kept on it (2e4 samples at r = 100: 2e6 rows each, 1 GB); it now runs
    # in pieces of STREAM_SAMPLES samples, each started from the state and
    # state sensitivities where the last ended. Made small here, so that the
    # record runs in several pieces (the last one shorter): the outputs must
    # still be the exact response (control.forced_response on a grid 40
    # times finer), and the sensitivities those of finite differences, with
    # the initial states and a state-equation constant estimated too.
    t = np.arange(0, 6 + DT / 2, DT)  # 301 samples
    monkeypatch.setattr(_evaluator, "STREAM_SAMPLES", -(-(t.size - 1) // pieces))
    delays = {"elevator": 0.05, "flap": 0.013}  # r = 20
    exact = _reference(delays, t)
    data = FlightData(t, _inputs(t), exact, input_delays=delays)
    fitted, _ = _estimate_outputs(data)
    for k in exact:
        assert np.max(np.abs(fitted[k] - exact[k])) < 1e-9 * np.abs(exact[k]).max(), k
    rng = np.random.default_rng(7)
    noisy = FlightData(t, _inputs(t), {k: v + rng.normal(0, 0.05 * v.std(), v.size)
                                       for k, v in exact.items()}, input_delays=delays)
    start = {k: 0.8 * v for k, v in sp.TRUE.items()}
    kw = {"estimate": Nuisance(initial_state=True, state_bias=["q"])}
    eq = output_error(_two_input_model, start, noisy, **kw)
    fd = output_error(_two_input_model, start, noisy, **kw,
                      options=OutputErrorOptions(sensitivity="finite_difference"))
    assert eq.success and fd.success, (eq.message, fd.message)
    for k in eq.params:
        assert fd.params[k] == pytest.approx(eq.params[k], rel=1e-5, abs=1e-8), k
        assert fd.std[k] == pytest.approx(eq.std[k], rel=1e-4), k
