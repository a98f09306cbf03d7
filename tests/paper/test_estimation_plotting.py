"""plot_estimation_fit (several manoeuvres, residuals) and plot_estimation_convergence.

The drawn data are checked against what was plotted: the measured samples
and the result's fitted outputs and residuals, scaled to the labelled unit
(alpha, q in deg, deg/s: x 180/pi).
"""

import control
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import unsteady_ss as us  # noqa: E402
from unsteady_ss import FlightData, output_error  # noqa: E402
from unsteady_ss.paper.estimation_plotting import (  # noqa: E402
    plot_estimation_convergence,
    plot_estimation_fit,
)

TRUE = {"m_alpha": -8.0, "m_q": -2.5}


def _model(p):
    return control.ss([[-1.2, 1.0], [p["m_alpha"], p["m_q"]]], [[-0.15], [-11.0]], np.eye(2),
                      np.zeros((2, 1)), states=["alpha", "q"], inputs=["elevator"],
                      outputs=["alpha", "q"])


@pytest.fixture(scope="module")
def run():
    rng = np.random.default_rng(2)
    t = np.arange(0, 5, 0.02)
    data = []
    for amp in (0.02, -0.03):
        u = amp * ((t > 0.5) & (t < 1.5))
        y = control.forced_response(_model(TRUE), t, u).outputs
        z = {k: y[i] + rng.normal(0, 2e-4, t.size) for i, k in enumerate(("alpha", "q"))}
        data.append(FlightData(t, {"elevator": u}, z))
    return {"data": data, "result": output_error(_model, {"m_alpha": -6.0, "m_q": -2.0}, data)}


def test_plot_estimation_fit_draws_one_column_per_manoeuvre_with_residuals(run):
    out = plot_estimation_fit(run["result"], run["data"], title="two manoeuvres")
    assert isinstance(out, control.ControlPlot)
    assert out.axes.shape == out.lines.shape == (5, 2)  # elevator; alpha, q: fit, residual
    res = run["result"]
    for j, m in enumerate(run["data"]):
        (elevator,) = out.lines[0, j]
        np.testing.assert_allclose(elevator.get_ydata(), np.degrees(m.inputs["elevator"]))
        measured, fitted = out.lines[3, j]  # q
        np.testing.assert_allclose(measured.get_ydata(), np.degrees(m.outputs["q"]))
        np.testing.assert_allclose(fitted.get_ydata(), np.degrees(res.fitted[j]["q"]))
        (resid,) = out.lines[4, j]
        np.testing.assert_allclose(resid.get_ydata(), np.degrees(res.residuals[j]["q"]))
        assert out.axes[-1, j].get_xlabel() == "time [s]"
    assert out.axes[0, 0].get_ylabel() == "elevator [deg]"
    assert out.axes[1, 0].get_ylabel() == "alpha [deg]"
    assert out.axes[4, 0].get_ylabel() == "q residual [deg/s]"
    plt.close(out.figure)


def test_plot_estimation_fit_refuses_bad_arguments_naming_them(run):
    with pytest.raises(TypeError, match="result must be an OutputErrorResult; got list"):
        plot_estimation_fit(run["data"], run["result"])  # the order (data, result): no shim
    with pytest.raises(TypeError, match="result must be an OutputErrorResult; got dict"):
        plot_estimation_fit({"a": 1}, run["data"])  # was: "'dict' object is not subscriptable"
    with pytest.raises(TypeError, match="data must be a FlightData or a list of FlightData"):
        plot_estimation_fit(run["result"], {"elevator": []})
    with pytest.raises(ValueError, match=r"^window must satisfy start < end; got \(2.0, 1.0\)$"):
        plot_estimation_fit(run["result"], run["data"], window=(2.0, 1.0))
    with pytest.raises(ValueError, match="window must be one of 'manoeuvre'"):
        plot_estimation_fit(run["result"], run["data"], window="input")
    plt.close("all")


def test_plot_estimation_fit_single_manoeuvre_on_given_axes(run):
    single = (output_error(_model, TRUE, run["data"][0]), run["data"][0])
    fig, axes = plt.subplots(2, 1)
    out = plot_estimation_fit(*single, ax=axes, residuals=False, inputs=False)
    assert out.figure is fig and out.lines.shape == (2, 1)
    assert us.plot_estimation_fit is plot_estimation_fit
    with pytest.raises(ValueError, match="ax must hold 5 x 1 Axes"):
        plot_estimation_fit(*single, ax=axes)
    with pytest.raises(TypeError, match="ax must be matplotlib Axes; got str"):  # not its .figure
        plot_estimation_fit(*single, ax=["a", "b"], residuals=False, inputs=False)
    with pytest.raises(ValueError, match="data has 1 manoeuvres but the result 2"):
        plot_estimation_fit(run["result"], run["data"][0])
    plt.close("all")


def test_plot_estimation_convergence_from_history(run):
    res = run["result"]
    out = plot_estimation_convergence(res)
    assert isinstance(out, control.ControlPlot) and out.axes.shape == (2, 1)
    (cost,) = out.lines[0, 0]
    costs = np.array([h.cost for h in res.history])
    # the last iterate (J - J_final = 0, off a log axis) is left out, not floored at 1e-308
    assert cost.get_xdata().tolist() == list(range(res.iterations))
    drawn = costs[:-1] - costs[-1]
    drawn[drawn <= 8 * np.finfo(float).eps * abs(costs[-1])] = np.nan  # rounding, not drawn
    np.testing.assert_allclose(cost.get_ydata(), drawn)
    low, high = out.axes[0, 0].get_ylim()
    assert np.log10(high / low) < 20  # was: 1e17 ... 1e-300
    m_q = out.lines[1, 0][1]
    path = np.array([h.params["m_q"] for h in res.history])
    np.testing.assert_allclose(m_q.get_ydata()[0], abs(path[0] - res.params["m_q"]) / res.std["m_q"])
    assert out.axes[1, 0].get_xlabel() == "iteration [-]"
    with pytest.raises(ValueError, match=r"names must be one of 'm_alpha', 'm_q'; got 'x'"):
        plot_estimation_convergence(res, names=["x"])
    plt.close("all")


def test_plot_estimation_convergence_refuses_a_string_or_repeated_names(run):
    res = run["result"]
    name = res.names[0]
    with pytest.raises(TypeError, match="names must be a list of names"):
        plot_estimation_convergence(res, names=name)  # was: read letter by letter
    with pytest.raises(ValueError, match=r"names names \['" + name + r"'\] more than once"):
        plot_estimation_convergence(res, names=[name, name])  # was: two identical lines
    out = plot_estimation_convergence(res, names=[name])
    assert [line.get_label() for line in out.lines[1, 0]] == [name]
    plt.close("all")


def test_plot_estimation_convergence_refuses_a_result_without_history():
    # a result made by hand (as in OutputErrorResult.to_pandas's example) has no iterations
    res = us.OutputErrorResult(
        params={"Cmq": -12.3}, std={"Cmq": 0.4}, std_corrected=None, corr=[[1.0]],
        cov=[[0.16]], names=["Cmq"], noise_cov={"q": 1e-6}, residuals=(), fitted=(),
        initial_states=None, biases=None, cost_history=[0.0], iterations=0,
        simulations=1, success=True, message="made by hand")
    assert res.history == ()
    figures = plt.get_fignums()
    with pytest.raises(ValueError, match="^result has no history to plot$"):
        plot_estimation_convergence(res)
    assert plt.get_fignums() == figures  # refused before a figure was made


def test_plot_estimation_fit_window_as_start_and_end_zooms_every_panel(run):
    # x from 1 s to 3 s on every panel; the y axis fitted to the samples drawn there (the
    # measured q and its fit: their extremes within the window, 5 % padded)
    out = plot_estimation_fit(run["result"], run["data"], window=(1, 3.0))
    assert all(ax.get_xlim() == (1.0, 3.0) for ax in out.axes.flat)
    for j, m in enumerate(run["data"]):
        inside = (m.time >= 1.0) & (m.time <= 3.0)
        shown = np.degrees(np.concatenate([m.outputs["q"][inside],
                                           run["result"].fitted[j]["q"][inside]]))
        pad = 0.05 * (shown.max() - shown.min())
        np.testing.assert_allclose(out.axes[3, j].get_ylim(), (shown.min() - pad,
                                                               shown.max() + pad), rtol=1e-12)
    plt.close(out.figure)


@pytest.mark.parametrize("window, rows", [
    ((2.0, 3.0), [0]),  # the elevator is held at 0 there: a flat line, nothing to fit
    ((6.0, 8.0), range(5)),  # past the end of the record (4.98 s): no sample in any panel
])
def test_a_window_with_no_spread_of_samples_keeps_the_whole_records_y_axis(run, window, rows):
    # nothing to fit the y axis to: it stays matplotlib's own of every sample, as the plot
    # of the whole record (window=None) has it (a zero-height y axis would be refused)
    whole = plot_estimation_fit(run["result"], run["data"])
    out = plot_estimation_fit(run["result"], run["data"], window=window)
    assert all(ax.get_xlim() == window for ax in out.axes.flat)
    for row in rows:
        for j in range(len(run["data"])):
            assert out.axes[row, j].get_ylim() == whole.axes[row, j].get_ylim()
    plt.close(whole.figure)
    plt.close(out.figure)


def test_manoeuvre_window_of_a_record_whose_inputs_never_move_is_the_whole_record():
    from unsteady_ss.paper.estimation_plotting import manoeuvre_window

    t = np.arange(2.0, 30.0, 0.5)  # a trimmed elevator, held: no manoeuvre to centre on
    data = FlightData(t, {"elevator": np.full(t.size, 0.01), "throttle": np.zeros(t.size)},
                      {"q": np.sin(t)})
    assert manoeuvre_window(data) == (2.0, 29.5)
