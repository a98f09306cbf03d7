"""The plots read the figure records by attribute, label their axes and return a ControlPlot."""

import dataclasses

import control
import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from unsteady_ss import compare_models, navion  # noqa: E402
from unsteady_ss.paper import figures, plotting  # noqa: E402
from unsteady_ss.aircraft import AERODYNAMICS  # noqa: E402
from unsteady_ss.paper.plotting import line_by_gid  # noqa: E402


def _labelled(ax):
    return bool(ax.get_xlabel() and ax.get_ylabel() and ax.get_title())


def _gids(cplt):
    return {line.get_gid() for group in cplt.lines.ravel() for line in group}


@pytest.fixture(scope="module")
def comparison():
    return compare_models(navion(), omega=np.geomspace(0.1, 30.0, 40),
                          timepts=np.linspace(0.0, 3.0, 61))


def test_fig5_plots():
    data = figures.fig5_data(n_points=21, orders=(1, 2, 3))
    fig, axes = plt.subplots(1, 2)
    drawn = plotting.plot_fig5(data, ax=axes)
    assert isinstance(drawn, control.ControlPlot) and drawn.figure is fig
    assert list(drawn.axes.ravel()) == list(axes) and drawn.lines.shape == (1, 2)
    assert all(_labelled(ax) for ax in axes)
    assert {f"{k}_{p}" for k, _ in data.methods.items() for p in "AB"} <= _gids(drawn)
    assert np.array_equal(line_by_gid(drawn, "eq17_B").get_ydata(), data.methods.eq17.B)
    assert line_by_gid(drawn, "eq17_B") in drawn.lines[0, 1]
    labels = [t.get_text() for t in axes[0].get_legend().get_texts()]
    assert f"state-space model ({data.statespace.order} states)" in labels
    plt.close(fig)
    fig, ax = plt.subplots()
    drawn = plotting.plot_fig5_error_vs_order(data, ax=ax)
    assert _labelled(ax) and "%" in ax.get_ylabel()
    assert list(line_by_gid(drawn, "error").get_xdata()) == [1, 2, 3]
    plt.close(fig)
    with pytest.raises(KeyError, match="no line with gid 'nothing'"):
        line_by_gid(drawn, "nothing")


def test_model_comparison_plots_accept_compare_models_data(comparison):
    assert comparison["unsteady"].nstates > comparison["quasisteady"].nstates == 4
    assert any(m.name == "short period" for m in comparison["unsteady"].modes)
    fig, axes = plt.subplots(2, 1)
    drawn = plotting.plot_bode_comparison(comparison, ax=axes)
    assert isinstance(drawn, control.ControlPlot) and drawn.axes.shape == (2, 1)
    assert "rad/s per rad" in axes[0].get_ylabel() and axes[1].get_ylabel() == "phase [deg]"
    assert axes[0].get_title() == "q per elevator: unsteady against quasi-steady"
    assert np.array_equal(line_by_gid(drawn, "unsteady_magnitude").get_ydata(),
                          comparison["unsteady"].magnitude)
    plt.close(fig)
    fig, ax = plt.subplots()
    drawn = plotting.plot_impulse_comparison(comparison, ax=ax)
    assert _labelled(ax) and _gids(drawn) == set(AERODYNAMICS)
    plt.close(fig)


def test_bode_comparison_in_decibels(comparison):
    drawn = plotting.plot_bode_comparison(comparison, dB=True)
    mag = line_by_gid(drawn, "quasisteady_magnitude").get_ydata()
    # Reference: the definition of the decibel, 20 log10 |G|.
    assert np.allclose(10 ** (mag / 20), comparison["quasisteady"].magnitude, rtol=1e-12)
    assert "dB" in drawn.axes[0, 0].get_ylabel() and drawn.axes[0, 0].get_yscale() == "linear"
    plt.close(drawn.figure)
    with pytest.raises(TypeError, match="dB must be True or False; got 'yes'"):
        plotting.plot_bode_comparison(comparison, dB="yes")
    with pytest.raises(ValueError, match="ax must hold 2 Axes; got 1"):
        plotting.plot_bode_comparison(comparison, ax=plt.subplots()[1])
    plt.close("all")


def test_comparison_plots_draw_every_model(comparison):
    # A third model (as AERODYNAMICS may gain) is drawn with no change to the plots.
    # (its states are the quasi-steady model's: the legend reads them from the model)
    third = dataclasses.replace(comparison["quasisteady"], aerodynamics="third")
    more = dataclasses.replace(comparison, models={**comparison.models, "third": third})
    drawn = plotting.plot_bode_comparison(more)
    assert {"third_magnitude", "third_phase", "unsteady_phase"} <= _gids(drawn)
    assert "third (4 states)" in [t.get_text() for t in drawn.axes[0, 0].get_legend().get_texts()]
    plt.close(drawn.figure)
    drawn = plotting.plot_impulse_comparison(more)
    assert _gids(drawn) == {*AERODYNAMICS, "third"}
    plt.close(drawn.figure)


def test_verification_plot():
    t = np.linspace(0.0, 1.0, 11)
    q = np.sin(t)
    check = figures.VerificationData(t, 0 * t, q, q, 1.01 * q, 1.1 * q, 3, 0.01, 0.001, 0.1)
    fig, ax = plt.subplots()
    drawn = plotting.plot_verification(check, ax=ax)
    assert _labelled(ax) and "[rad/s]" in ax.get_ylabel()
    assert "1.00 % of peak" in line_by_gid(drawn, "statespace").get_label()
    plt.close(fig)


@pytest.mark.parametrize("output, input, magnitude_unit, impulse_unit", [
    ("q", "elevator", "[rad/s per rad]", "[(rad/s) per (rad s)]"),
    # accelerations had an empty unit ("[ per rad]"), lift-coefficient inputs
    # were labelled "per rad" (unit table: unsteady_ss.longitudinal_model's
    # docstring: a_z in m/s^2, n_z in g, CL_w and CL_t dimensionless)
    ("a_z", "elevator", "[m/s^2 per rad]", "[(m/s^2) per (rad s)]"),
    ("n_z", "alpha_g_w", "[g per rad]", "[(g) per (rad s)]"),
    ("q", "CL_t", "[rad/s per -]", "[(rad/s) per (- s)]"),
    # the guide's gust comparison (compare_models(..., input="w_gust", gust=True)) was
    # refused: "data.input 'w_gust' has no known unit"
    ("n_z", "w_gust", "[g per m/s]", "[(g) per (m/s s)]"),
])
def test_comparison_plots_label_each_signal_with_its_own_unit(comparison, output, input,
                                                              magnitude_unit, impulse_unit):
    data = dataclasses.replace(comparison, output=output, input=input)
    drawn = plotting.plot_bode_comparison(data)
    assert drawn.axes[0, 0].get_ylabel() == f"|{output} / {input}| {magnitude_unit}"
    plt.close(drawn.figure)
    drawn = plotting.plot_impulse_comparison(data)
    assert drawn.axes[0, 0].get_ylabel().endswith(impulse_unit)
    plt.close(drawn.figure)


def test_comparison_plots_refuse_a_signal_of_unknown_unit(comparison):
    data = dataclasses.replace(comparison, output="h_dot")
    with pytest.raises(ValueError, match=r"data\.output \(a signal of known unit\) must be one "
                                         r"of .*; got 'h_dot'"):
        plotting.plot_bode_comparison(data)
    with pytest.raises(ValueError, match=r"data\.input \(a signal of known unit\) must be one "
                                         r"of .*; got 'thrust'"):
        plotting.plot_impulse_comparison(dataclasses.replace(comparison, input="thrust"))
    plt.close("all")
