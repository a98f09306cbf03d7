"""The multistep inputs: one step loop (experiment.step_sequence) for both input functions.

The reference is closed form: on a grid of 40 samples per second a step on
``[a, b)`` seconds covers the samples ``40 a`` to ``40 b - 1`` (integers for
edges on multiples of 25 ms). The shapes are those of the experiment's
module docstring: a 0.1 s pulse, a doublet of 2 x 0.5 s and a 3-2-1-1 of
unit 0.3 s, each from 1 s.
"""

import numpy as np
import pytest

from unsteady_ss.paper import experiment as ex
from unsteady_ss.paper import identifiability as idf

RATE = 40  # samples per second
T = np.arange(0.0, 30.0 + 0.5 / RATE, 1 / RATE)  # the experiment's grid (simulate_flight_data)
A = np.radians(1.0)
# (units of the step, sign): the shapes of the module docstring
SHAPES = {"pulse": (0.1, [(1, 1)]), "doublet": (0.5, [(1, 1), (1, -1)]),
          "3211": (0.3, [(3, 1), (2, -1), (1, 1), (1, -1)])}


def _closed_form(unit, pattern, amplitude, start, rate=RATE, n=T.size):
    """The input from integer sample indices: no floating-point sum of step times."""
    out = np.zeros(n)
    k = round(start * rate)
    for width, sign in pattern:
        stop = k + round(width * unit * rate)
        out[k:stop] = sign * amplitude
        k = stop
    return out


@pytest.mark.parametrize("kind", ex.INPUT_KINDS)
@pytest.mark.parametrize("amplitude, start", [(A, 1.0), (-0.03, 0.375), (0.02, 2.05)])
def test_elevator_input_steps_at_their_closed_form_times(kind, amplitude, start):
    unit, pattern = SHAPES[kind]
    expected = _closed_form(unit, pattern, amplitude, start)
    assert np.array_equal(ex.elevator_input(kind, T, amplitude=amplitude, start=start), expected)
    fine = np.arange(0.0, 5.0, 1e-3)  # 1 kHz: the edges land on samples too
    assert np.array_equal(ex.elevator_input(kind, fine, amplitude=amplitude, start=start),
                          _closed_form(unit, pattern, amplitude, start, 1000, fine.size))


@pytest.mark.parametrize("kind", tuple(idf.MULTISTEP_PATTERNS))
def test_multistep_input_steps_at_their_closed_form_times_for_every_design_unit(kind):
    # the units searched by design_input are multiples of 50 ms: edges on samples
    for unit in idf.DESIGN_UNITS:
        for amplitude, start in [(A, 1.0), (0.011, 0.45)]:
            expected = _closed_form(unit, idf.MULTISTEP_PATTERNS[kind], amplitude, start)
            got = idf.multistep_input(kind, unit, T, amplitude=amplitude, start=start)
            assert np.array_equal(got, expected), (kind, unit, amplitude, start)


def test_both_input_functions_run_the_one_step_loop(monkeypatch):
    # a second copy of the loop in either function would bypass step_sequence
    calls = []
    real = ex.step_sequence

    def spy(steps, timepts, *, amplitude, start):
        calls.append([tuple(s) for s in steps])
        return real(steps, timepts, amplitude=amplitude, start=start)

    monkeypatch.setattr(ex, "step_sequence", spy)
    monkeypatch.setattr(idf, "step_sequence", spy)
    for kind in ex.INPUT_KINDS:
        ex.elevator_input(kind, T)
    idf.multistep_input("3211", 0.5, T)
    idf.multistep_input("doublet", 0.25, T)
    assert calls == [list(ex.INPUT_STEPS[k]) for k in ex.INPUT_KINDS] + [
        [(1.5, 1), (1.0, -1), (0.5, 1), (0.5, -1)], [(0.25, 1), (0.25, -1)]]


def test_step_sequence_holds_each_step_on_its_interval():
    t = np.array([0.0, 0.5, 0.999, 1.0, 1.5, 1.7, 2.2, 5.0])
    got = ex.step_sequence([(0.7, 1), (0.5, -0.5)], t, amplitude=2.0, start=1.0)
    assert np.array_equal(got, [0.0, 0.0, 0.0, 2.0, 2.0, -1.0, 0.0, 0.0])


@pytest.mark.parametrize("bad, match", [
    ([], "steps must be a nonempty"), ("3211", "steps must be a nonempty"),
    ([(0.1,)], "steps must hold"), ([0.1, 1], "steps must hold"),
    ([(0.0, 1)], "steps duration must be > 0"), ([(np.nan, 1)], "steps duration must be finite"),
    ([(0.1, np.inf)], "steps sign must be finite"),
])
def test_step_sequence_refuses_bad_steps(bad, match):
    with pytest.raises((TypeError, ValueError), match=match):
        ex.step_sequence(bad, T, amplitude=A, start=1.0)


@pytest.mark.parametrize("argument", ["amplitude", "start"])
@pytest.mark.parametrize("value", [np.nan, np.inf])
def test_multistep_input_refuses_a_non_finite_amplitude_or_start(argument, value):
    # it used to answer silently: start=nan or inf gave an all-zero input (no step is
    # ever reached), amplitude=inf an input of inf and nan
    with pytest.raises(ValueError, match=f"{argument} must be finite"):
        idf.multistep_input("3211", 0.3, T, **{argument: value})
