"""Arguments of the figure functions and plots that were taken and answered wrongly."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from unsteady_ss.paper import figures, plotting  # noqa: E402


@pytest.mark.parametrize("orders, error, message", [
    ((2, 2, 1), ValueError, "orders must be increasing"),  # was: the order 2 twice, unsorted
    ((1, 3, 2), ValueError, "orders must be increasing"),
    ((0, 1), ValueError, "orders must be >= 1"),
    ((1, True), TypeError, "orders must be an integer"),
    (3, TypeError, "orders must be a sequence of integers"),
    ("12", TypeError, "orders must be a sequence of integers"),
])
def test_fig5_data_refuses_repeated_unsorted_or_non_integer_orders(orders, error, message):
    with pytest.raises(error, match=message):
        figures.fig5_data(n_points=11, orders=orders)


def test_fig5_data_reads_orders_from_a_generator_once():
    # reference: the same study with the orders as a tuple (the generator must
    # not be spent by the check and leave an empty study)
    by_tuple = figures.fig5_data(n_points=11, orders=(1, 2)).error_vs_order
    by_generator = figures.fig5_data(n_points=11, orders=(k for k in (1, 2))).error_vs_order
    assert by_generator.ei_order == by_tuple.ei_order == (1, 2)
    assert np.array_equal(by_generator.max_error, by_tuple.max_error)
    assert figures.fig5_data(n_points=11, orders=()).error_vs_order.ei_order == ()


@pytest.fixture(scope="module")
def fig3():
    return figures.fig3_data(n_points=11)


@pytest.fixture(scope="module")
def fig5():
    return figures.fig5_data(n_points=11, orders=(1, 2))


@pytest.mark.parametrize("plot", ["plot_fig5", "plot_fig5_error_vs_order", "plot_bode_comparison",
                                  "plot_impulse_comparison", "plot_verification",
                                  "plot_jones_fehlner_indicial"])
def test_plots_refuse_the_record_of_another_figure(fig3, plot):
    # was: AttributeError "'Fig3Data' object has no attribute 'omega'" (or 's', 'time')
    with pytest.raises(TypeError, match="data must be a .* got Fig3Data"):
        getattr(plotting, plot)(fig3)
    plt.close("all")


def test_plot_fig3_refuses_a_fig5_record_and_axes_that_are_not_axes(fig3, fig5):
    with pytest.raises(TypeError, match="data must be a Fig3Data .*got Fig5Data"):
        plotting.plot_fig3(fig5)
    with pytest.raises(TypeError, match="ax must be matplotlib Axes; got str"):
        plotting.plot_fig3(fig3, ax="x")  # was: "'str' object has no attribute 'plot'"
    fig, axes = plt.subplots(1, 2)
    with pytest.raises(TypeError, match="ax must be matplotlib Axes; got Figure"):
        plotting.plot_fig5(fig5, ax=[axes[0], fig])
    plt.close("all")


@pytest.mark.parametrize("tolerance", [float("nan"), 0.0, -0.01, float("inf")])
def test_fig5_error_plot_refuses_a_tolerance_it_cannot_draw(fig5, tolerance):
    # was: a "nan % target" legend entry and no line (nan), or a line at 0 on a log axis
    with pytest.raises(ValueError, match="tolerance must be"):
        plotting.plot_fig5_error_vs_order(fig5, tolerance=tolerance)
    plt.close("all")


@pytest.fixture(scope="module")
def indicial():
    return figures.jones_fehlner_indicial_data(n_points=61)


@pytest.mark.parametrize("limits", [(2.5, -1.5), (1.0, 1.0), (0.0, np.nan), (1.0,), "ab"])
def test_downwash_limits_must_be_low_then_high(indicial, limits):
    # was: reversed limits inverted the axis and masked away nearly every point
    with pytest.raises((ValueError, TypeError), match="downwash_ylim must"):
        plotting.plot_jones_fehlner_indicial(indicial, downwash_ylim=limits)
    plt.close("all")


def test_downwash_limits_mask_only_what_lies_beyond_them(indicial):
    drawn = plotting.plot_jones_fehlner_indicial(indicial, downwash_ylim=(-1.0, 2.0))
    y = plotting.line_by_gid(drawn, "downwash_exact").get_ydata()
    exact = indicial.downwash.exact
    # valid limits keep working: values more than 1 beyond them are left out (nan)
    keep = (exact >= -2.0) & (exact <= 3.0)
    assert np.array_equal(y[keep], exact[keep]) and np.all(np.isnan(y[~keep]))
    assert drawn.axes[0, 2].get_ylim() == (-1.0, 2.0)
    plt.close("all")
