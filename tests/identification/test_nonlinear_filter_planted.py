"""filter_error of a nonlinear model with nuisance options, against a simulated truth.

Reference: a record of the nonlinear aircraft simulated with known process
noise (``process_noise_record`` of test_nonlinear_filter: Runge-Kutta 4 on a
grid ten times finer, unit-intensity white noise held over each substep),
its elevator delayed, its initial state off the trim and a bias on one
measurement; the estimates are compared with the truth and their bounds.
"""

import numpy as np
from test_nonlinear import EXTRA
from test_nonlinear_filter import F_TRUE, process_noise_record

import unsteady_ss as us


def test_planted_output_bias_and_initial_state_with_a_known_delay_recovered():
    # reference: the truth of a record simulated with known F, its elevator delayed by
    # half a sample, started off the trim and measured with a bias on alpha
    # (process_noise_record). The delay is known; fitted without it, the record fits
    # worse
    names = ["CL_alpha", "Cm_alpha", "Cm_alpha2", "Cm_q", "Cm_de"]
    builder = us.NonlinearLongitudinalBuilder(us.navion("complete"), EXTRA, names=names)
    truth = builder.values()
    offset = {"alpha": 0.02, "q": -0.01}
    data = process_noise_record(2, F_TRUE, n=301, delay=0.025, dx0=offset, bias={"alpha": 0.01})
    assert data.refinement == 2
    start, noise = {k: 1.1 * v for k, v in truth.items()}, {k: 0.005 for k in F_TRUE}
    estimate = us.Nuisance(output_bias=["alpha"], initial_state=True)
    fit = us.filter_error(builder, start, data, process_noise=noise, estimate=estimate)
    assert fit.success, fit.message
    x0 = np.array(builder.trim().state) + [offset.get(s, 0.0) for s in fit.filter_states]
    checks = {**truth, **{f"F[{k}]": v for k, v in F_TRUE.items()},
              "bias[alpha] of manoeuvre 0": 0.01,
              **{f"x0[{s}] of manoeuvre 0": v for s, v in zip(fit.filter_states, x0,
                                                                strict=True)}}
    values = {**fit.params, **{f"F[{k}]": v for k, v in fit.process_noise.items()},
              "bias[alpha] of manoeuvre 0": fit.biases[0]["alpha"],
              **{f"x0[{s}] of manoeuvre 0": v for s, v in zip(fit.filter_states,
                                                                fit.initial_states[0],
                                                                strict=True)}}
    for name, want in checks.items():
        assert abs(values[name] - want) < 3.0 * fit.std[name], (name, values[name], want)
    blind = us.filter_error(builder, start, us.FlightData(
        data.time, data.inputs, data.outputs, initial_state=data.initial_state),
        process_noise=noise, estimate=estimate)
    assert blind.cost > fit.cost + 20.0, (blind.cost, fit.cost)
