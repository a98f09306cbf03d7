"""frequency_output_error, frequency_equation_error and output_error with a builder that
states its matrix derivatives.

References: the same builder without the method (a plain function: the
estimator's own forward differences of builds), a second method whose
estimates the stated derivatives must reproduce (to 1e-9: an affine model's
differences are exact to rounding); the builder's calls, counted by the
builder itself.
"""

import control
import numpy as np
import pytest

import unsteady_ss as us

DT = 0.02
T = np.arange(0.0, 30.0, DT)
OMEGA = np.arange(6, 150) * 2 * np.pi / (T.size * DT)
TRUTH = {"Za": -1.2, "Zd": -0.1, "Ma": -8.0, "Mq": -1.5, "Md": -6.0}
ENTRIES = {"Za": ("A", 0, 0), "Ma": ("A", 1, 0), "Mq": ("A", 1, 1), "Zd": ("B", 0, 0),
           "Md": ("B", 1, 0)}  # where each parameter sits: dM/dtheta is 1 there


def short_period(p):
    a = [[p["Za"], 1.0], [p["Ma"], p["Mq"]]]
    return control.ss(a, [[p["Zd"]], [p["Md"]]], np.eye(2), np.zeros((2, 1)),
                      inputs=["elevator"], outputs=["alpha", "q"], states=["alpha", "q"])


class Stated:
    """The short period, stating its derivatives (written out: one unit entry each)."""

    def __init__(self, squash=False):
        self.calls, self.stated, self.squash = 0, 0, squash

    def __call__(self, p):
        self.calls += 1
        return short_period(self._moved(p))

    def _moved(self, p):  # squash: Mq * Ma / Ma0, not affine (the fallback path)
        return {**p, "Mq": p["Mq"] * p["Ma"] / TRUTH["Ma"]} if self.squash else p

    def matrix_derivatives(self, p):
        self.stated += 1
        sys = short_period(self._moved(p))
        out = [np.zeros((len(p),) + m.shape) for m in (sys.A, sys.B, sys.C, sys.D)]
        for k, name in enumerate(p):
            m, i, j = ENTRIES[name]
            out["ABCD".index(m)][k, i, j] = 1.0
        if self.squash:  # d(Mq Ma / Ma0): Ma's column gets Mq / Ma0, Mq's Ma / Ma0
            names = list(p)
            out[0][names.index("Ma"), 1, 1] = p["Mq"] / TRUTH["Ma"]
            out[0][names.index("Mq"), 1, 1] = p["Ma"] / TRUTH["Ma"]
        return sys, tuple(out)


def _flights(noise=2e-3, seed=5):
    rng = np.random.default_rng(seed)
    out = []
    for band in ((0.3, 8.0), (0.6, 12.0)):
        u = np.zeros(T.size)
        on = T <= 24.0
        u[on] = us.frequency_sweep(T[on], band, 0.05, method="logarithmic")
        y = control.forced_response(short_period(TRUTH), T, u).outputs
        out.append(us.FlightData(T, {"elevator": u}, {
            k: y[i] + noise * rng.standard_normal(T.size) for i, k in enumerate(["alpha", "q"])}))
    return out


FLIGHTS = _flights()
RECORDS = [us.fourier_transform(f, OMEGA) for f in FLIGHTS]
START = {k: 0.7 * v for k, v in TRUTH.items()}


def test_stated_derivatives_give_the_differences_estimate_with_two_builds():
    stated = Stated()
    res = us.frequency_output_error(stated, START, RECORDS)
    plain = us.frequency_output_error(short_period, START, RECORDS)
    assert res.success and plain.success
    for k in TRUTH:
        assert res.params[k] == pytest.approx(plain.params[k], rel=1e-9)
        assert res.std[k] == pytest.approx(plain.std[k], rel=1e-6)
    # one call stating the derivatives at the start, one build confirming the estimate
    assert (stated.stated, stated.calls) == (1, 1) and res.extra.builds == 2
    assert plain.extra.builds == len(TRUTH) + 2


def test_a_model_not_affine_asks_its_derivatives_at_every_step_and_counts_them():
    stated = Stated(squash=True)
    res = us.frequency_output_error(stated, START, RECORDS)

    def plain(p):
        return short_period({**p, "Mq": p["Mq"] * p["Ma"] / TRUTH["Ma"]})

    ref = us.frequency_output_error(plain, START, RECORDS)
    assert res.success and ref.success
    for k in TRUTH:  # forward differences against exact derivatives: the same optimum
        assert res.params[k] == pytest.approx(ref.params[k], rel=1e-6)
    assert stated.stated > 1 and res.extra.builds == stated.stated + stated.calls


def test_the_aircraft_builder_states_its_derivatives_and_keeps_the_estimate():
    model = us.LongitudinalModel(us.navion(), "unsteady")
    names = ["Cmq", "Czde", "wing_lift_slope", "h"]
    builder = model.builder(names)
    truth = builder.values()
    t = np.arange(0.0, 20.0, 0.025)
    u = np.where(t <= 16.0, us.frequency_sweep(t, (0.5, 12.0), np.deg2rad(1.0),
                                               method="logarithmic"), 0.0)
    y = control.forced_response(model.statespace(["alpha", "q"]), t, u).outputs
    noise = np.random.default_rng(2).standard_normal(y.shape) * np.deg2rad(0.05)
    omega = np.arange(6, 70) * 2 * np.pi / (t.size * 0.025)
    data = us.fourier_transform(us.FlightData(t, {"elevator": u}, {
        "alpha": y[0] + noise[0], "q": y[1] + noise[1]}), omega)
    start = {k: 0.8 * v for k, v in truth.items()}
    res = us.frequency_output_error(builder, start, data)
    plain = us.frequency_output_error(lambda p: builder(p), start, data)
    assert res.success and plain.success
    for k in names:
        assert res.params[k] == pytest.approx(plain.params[k], rel=1e-9)
    assert res.extra.builds == 2 and plain.extra.builds == len(names) + 2


@pytest.mark.parametrize("squash", [False, True])
def test_equation_error_takes_the_stated_derivatives_one_call_per_model(squash):
    # reference: frequency_equation_error of the plain function (central differences of 2 p
    # builds at every step, p + 1 builds to find the equations the parameters enter): the
    # residual is linear in [A B], so the stated d[A B] [X; U] are its exact sensitivities
    # and the estimates agree to the differences' rounding; with the method, one call per
    # model (the start, each step's trial) and no build of its own
    stated = Stated(squash)

    def plain(p):
        return short_period(stated._moved(p))

    res = us.frequency_equation_error(stated, START, RECORDS)
    ref = us.frequency_equation_error(plain, START, RECORDS)
    assert res.success and ref.success and res.iterations == ref.iterations
    assert tuple(res.noise_cov) == tuple(ref.noise_cov) == ("alpha", "q")
    for k in TRUTH:
        assert res.params[k] == pytest.approx(ref.params[k], rel=1e-9)
        assert res.std[k] == pytest.approx(ref.std[k], rel=1e-8)
    assert stated.calls == 0 and res.extra.builds == stated.stated == res.iterations + 1
    # the plain one: the first model, the equations' p + 1, the start's point, each step's
    # differences and trial, the final estimate's differences
    p = len(TRUTH)
    assert ref.extra.builds == 1 + (p + 1) + 1 + res.iterations * (2 * p + 1) + 2 * p


def test_derivatives_of_the_wrong_shape_are_refused_naming_the_method():
    class Wrong(Stated):
        def matrix_derivatives(self, p):
            sys, (da, db, dc, dd) = super().matrix_derivatives(p)
            return sys, (da[:1], db, dc, dd)

    with pytest.raises(ValueError, match="matrix_derivatives"):
        us.frequency_output_error(Wrong(), START, RECORDS)
    with pytest.raises(ValueError, match="matrix_derivatives"):
        us.frequency_equation_error(Wrong(), START, RECORDS)


def test_output_error_takes_the_stated_derivatives_and_keeps_its_estimate():
    # reference: output_error of the plain function (forward differences of p builds at the
    # start); with the method: one call stating the first model and its derivatives, the
    # first step's build that confirms the affine form and the final estimate's build
    stated = Stated()
    res = us.output_error(stated, START, FLIGHTS)
    plain = us.output_error(short_period, START, FLIGHTS)
    assert res.success and plain.success
    for k in TRUTH:
        assert res.params[k] == pytest.approx(plain.params[k], rel=1e-9)
        assert res.std[k] == pytest.approx(plain.std[k], rel=1e-6)
    assert stated.stated == 1 and res.extra.builds == stated.calls + 1 == 3
    assert plain.extra.builds == len(TRUTH) + 3


def test_output_error_asks_a_model_not_affine_for_model_and_derivatives_in_one_call():
    # reference: output_error of the same model as a plain function (forward differences of
    # builds); the builder's own counts: one call stating the model and its derivatives per
    # evaluation (the first model's included), one build that finds the form not affine at
    # the first step and one that checks the constant derivatives at the final estimate
    stated = Stated(squash=True)
    res = us.output_error(stated, START, FLIGHTS)

    def plain(p):
        return short_period({**p, "Mq": p["Mq"] * p["Ma"] / TRUTH["Ma"]})

    ref = us.output_error(plain, START, FLIGHTS)
    assert res.success and ref.success
    for k in TRUTH:  # exact derivatives against forward differences: the same optimum
        assert res.params[k] == pytest.approx(ref.params[k], rel=1e-6)
    evaluations = res.simulations // len(FLIGHTS)
    assert evaluations == len(res.cost_history) and stated.stated == evaluations
    assert stated.calls == 2 and res.extra.builds == stated.stated + stated.calls
