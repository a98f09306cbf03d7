"""Arguments of the figure functions and plots that were taken and answered wrongly."""

import numpy as np
import pytest

from unsteady_ss.paper import figures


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
