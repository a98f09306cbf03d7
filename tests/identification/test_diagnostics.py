"""Fit diagnostics: the statistics of each output, the rules that fail a channel, the tables.

References, by test: the three traps are data whose truth is known by
construction (a load factor in g given as a_z without the sign flip and the
factor g, a total load factor with its 1 g trim, a drift added to alpha);
the statistics are checked against formulas written out here (Ljung-Box's
Q as in Ljung & Box 1978 Eq. 2.1 by explicit lagged sums, Theil's U and
the correlation by hand, the shares of a least-squares line by
numpy.polyfit) and against closed forms (the standard error sigma/sqrt(N)
of the mean of white noise, N (1 - phi) / (1 + phi) effective samples of
an AR(1) sequence, and a Monte-Carlo scatter of its means).
"""

import math

import control
import matplotlib
import numpy as np
import pytest
from scipy import stats

import unsteady_ss as us
from unsteady_ss.identification._diagnostics import (
    DOMINANT_SHARE,
    MAX_LAG,
    channel_faults,
    fit_diagnostics,
)
from unsteady_ss.identification._statistics import CHANNEL_FAULT
from unsteady_ss.paper import experiment

matplotlib.use("Agg")

G = 9.80665  # standard gravity [m/s^2]
NAMES = ["CLa_t", "Cmde", "Cmq", "Czde"]


class WithUnits:
    """A builder with the optional attribute ``output_units`` given here (None: without it)."""

    def __init__(self, builder, units):
        self.builder, self.bounds = builder, builder.bounds
        if units is not None:
            self.output_units = units

    def __call__(self, params):
        return self.builder(params)


@pytest.fixture(scope="module")
def trap():
    """The unsteady Navion's 3-2-1-1 record, the quasi-steady parameters at 0.8 of truth."""
    ac = us.navion()
    fits = us.fit_aerodynamics(ac)
    clean = experiment.simulate_flight_data(
        ac, aerodynamics="unsteady", input_kind="3211", duration=30.0, seed=1978, fits=fits,
        outputs=("u", "alpha", "q", "theta", "n_z"))
    model = us.LongitudinalModel(ac, "unsteady", fits)
    true = model.values(NAMES)
    builder = model.builder(NAMES)

    def fit(outputs, builder=builder, **kw):
        data = us.FlightData(clean.time, dict(clean.inputs), outputs)
        return us.output_error(builder, {k: 0.8 * v for k, v in true.items()}, data,
                               bounds=builder.bounds, **kw)

    base = {k: clean.outputs[k] for k in ("alpha", "q")}
    return fit, base, clean, true, builder


def test_a_sign_flipped_accelerometer_fails_naming_the_channel_and_the_sign(trap):
    fit, base, clean, _, _ = trap
    res = fit({**base, "a_z": clean.outputs["n_z"] * G})  # n_z in g: a_z is -g n_z
    assert not res.success
    assert res.message.startswith(CHANNEL_FAULT + ": a_z: its estimated noise")
    assert "weighted out" in res.message and "a sign convention flipped?" in res.message
    d = res.diagnostics
    assert d.correlation["a_z"] < -0.9 and d.noise_to_signal["a_z"] > 1.5
    assert d.likelihood_share["a_z"] < 0.02  # weighted out: it carries next to nothing
    assert f"correlation {d.correlation['a_z']:.2f}" in res.message
    assert channel_faults(d, skip=["a_z"]) == []  # the other channels are fitted


def test_a_total_load_factor_fails_naming_the_offset_and_passes_with_its_bias(trap):
    fit, base, clean, _, builder = trap
    total = {**base, "n_z": clean.outputs["n_z"] + 1.0}
    res = fit(total, builder=WithUnits(builder, None))  # a builder that names no units
    assert not res.success
    assert "n_z: a constant 1.00 offset" in res.message
    assert "Nuisance(output_bias=['n_z'])" in res.message
    assert "(values in the output's units)" in res.message
    assert res.diagnostics.constant_share["n_z"] > 0.99
    assert res.diagnostics.mean["n_z"] == pytest.approx(1.0, abs=5 * res.diagnostics.mean_std["n_z"])
    with_units = fit(total, builder=WithUnits(builder, {"n_z": "g", "alpha": "rad"}))
    assert "n_z: a constant 1.00 g offset" in with_units.message
    assert "output's units" not in with_units.message
    # the aircraft layer's builder names its outputs' units itself
    assert builder.output_units["n_z"] == "g"
    assert "n_z: a constant 1.00 g offset" in fit(total).message
    biased = fit(total, estimate=us.Nuisance(output_bias=["n_z"]))
    assert biased.success, biased.message
    assert biased.diagnostics.biased == ("n_z",)
    assert abs(biased.diagnostics.mean["n_z"]) < 1e-9  # the bias takes the mean


def test_a_drifting_angle_of_attack_fails_naming_the_trend(trap):
    fit, base, clean, _, _ = trap
    rate = math.radians(0.02)  # rad/s
    res = fit({**base, "alpha": base["alpha"] + rate * clean.time, "n_z": clean.outputs["n_z"]},
              builder=WithUnits(trap[4], None))  # no units: the rate "per s"
    assert not res.success
    assert "alpha: a trend of " in res.message and "detrend the channel" in res.message
    d = res.diagnostics
    assert d.trend["alpha"] == pytest.approx(rate, rel=0.05)
    assert f"{d.trend['alpha']:#.3g} per s" in res.message
    # a ramp from 0: 3/4 of its square in the mean, 1/4 in the slope
    assert d.constant_share["alpha"] + d.trend_share["alpha"] > 0.9
    assert d.trend_share["alpha"] == pytest.approx(0.25, abs=0.05)


def test_the_output_units_must_be_a_mapping_of_strings(trap):
    fit, base, clean, _, builder = trap
    outputs = {**base, "n_z": clean.outputs["n_z"]}
    with pytest.raises(TypeError, match="builder.output_units"):
        fit(outputs, builder=WithUnits(builder, ["g"]))
    with pytest.raises(TypeError, match="builder.output_units"):
        fit(outputs, builder=WithUnits(builder, {"n_z": 1.0}))


@pytest.mark.parametrize("case", ["quasisteady_on_unsteady", "alpha_dot_on_unsteady",
                                  "quasisteady_on_quasisteady"])
@pytest.mark.parametrize("kind", experiment.INPUT_KINDS)
def test_honest_fits_model_mismatch_included_fire_no_rule(case, kind):
    fits = _fits()
    for seed in (1978, 7, 11):
        for outputs in (experiment.MEASURED_OUTPUTS, experiment.PAPER_OUTPUTS):
            run = experiment.estimate_case(case, input_kind=kind, seed=seed, fits=fits,
                                           outputs=outputs)
            d = run.result.diagnostics
            assert channel_faults(d) == [], (seed, outputs)
            assert CHANNEL_FAULT not in run.result.message
            # far from the limits: the offset and trend of a fit stay below a tenth of them
            assert max(d.constant_share[k] + d.trend_share[k] for k in d.outputs) \
                < 0.1 * DOMINANT_SHARE


_FITS = {}


def _fits():
    if not _FITS:
        _FITS["fits"] = us.fit_aerodynamics(us.navion())
    return _FITS["fits"]


def _ljung_box_by_hand(v, lags):
    """Ljung & Box (1978): Q = N (N + 2) sum_k r_k^2 / (N - k), r_k by explicit lagged sums."""
    c = v - v.mean()
    n = c.size
    r = [np.sum(c[:n - k] * c[k:]) / np.sum(c * c) for k in range(1, lags + 1)]
    return n * (n + 2) * sum(rk ** 2 / (n - k) for k, rk in enumerate(r, start=1))


def _diagnose(times, measured, fitted, noise=None, information=None, biased=()):
    residuals = [z - y for z, y in zip(measured, fitted)]
    n_out = measured[0].shape[1]
    if noise is None:
        noise = sum(np.sum(v ** 2, axis=0) for v in residuals) / sum(len(v) for v in residuals)
    information = np.ones((n_out, 1)) if information is None else information
    return fit_diagnostics(times, measured, fitted, residuals, noise, information,
                           [f"y{i}" for i in range(n_out)], biased)


def test_the_statistics_against_their_formulas():
    rng = np.random.default_rng(5)
    t = np.arange(500) * 0.02
    y = np.column_stack([np.sin(t), np.cos(2 * t)])
    z = y + np.column_stack([0.1 * rng.standard_normal(t.size), 0.3 + 0.05 * t
                             + 0.1 * rng.standard_normal(t.size)])
    d = _diagnose([t], [z], [y])
    v = z - y
    for i, k in enumerate(d.outputs):
        assert d.mean[k] == pytest.approx(v[:, i].mean(), rel=1e-12)
        assert d.rms_error[k] == pytest.approx(np.sqrt(np.mean(v[:, i] ** 2)), rel=1e-12)
        assert d.theil[k] == pytest.approx(np.sqrt(np.mean(v[:, i] ** 2)) / (
            np.sqrt(np.mean(z[:, i] ** 2)) + np.sqrt(np.mean(y[:, i] ** 2))), rel=1e-12)
        assert d.correlation[k] == pytest.approx(np.corrcoef(z[:, i], y[:, i])[0, 1], rel=1e-12)
        assert d.noise_to_signal[k] == pytest.approx(d.rms_error[k] / np.std(z[:, i]), rel=1e-12)
        assert d.fit_to_noise[k] == pytest.approx(1.0, rel=1e-12)
        q = _ljung_box_by_hand(v[:, i], MAX_LAG)
        assert d.ljung_box[k] == pytest.approx(q, rel=1e-9)
        assert d.ljung_box_p[k] == pytest.approx(stats.chi2.sf(q, MAX_LAG), rel=1e-9)
        c = v[:, i] - v[:, i].mean()
        for lag in (1, 5, MAX_LAG):
            assert d.acf[0][k][lag] == pytest.approx(np.sum(c[:-lag] * c[lag:]) / np.sum(c * c),
                                                     abs=1e-12)
        # the least-squares line by numpy.polyfit: its slope, the shares of mean and slope
        slope, intercept = np.polyfit(t, v[:, i], 1)
        line = intercept + slope * t
        total = np.sum(v[:, i] ** 2)
        assert d.trend[k] == pytest.approx(slope, rel=1e-9)
        assert d.constant_share[k] == pytest.approx(t.size * v[:, i].mean() ** 2 / total,
                                                    rel=1e-9)
        assert d.trend_share[k] == pytest.approx(np.sum((line - line.mean()) ** 2) / total,
                                                 rel=1e-9)
    assert d.constant_share["y1"] + d.trend_share["y1"] > DOMINANT_SHARE  # the offset and drift
    assert d.trend_share["y0"] < 0.01 and d.ljung_box_p["y0"] > 0.01  # white residual


def test_two_manoeuvres_pool_their_sums():
    rng = np.random.default_rng(9)
    times = [np.arange(300) * 0.05, np.arange(200) * 0.05]
    fitted = [np.zeros((n.size, 1)) for n in times]
    measured = [np.column_stack([0.2 + rng.standard_normal(times[0].size)]),
                np.column_stack([-0.1 + 2 * rng.standard_normal(times[1].size)])]
    d = _diagnose(times, measured, fitted)
    v = [m[:, 0] for m in measured]
    assert d.mean["y0"] == pytest.approx(np.concatenate(v).mean(), rel=1e-12)
    assert d.manoeuvre_mean[1]["y0"] == pytest.approx(v[1].mean(), rel=1e-12)
    assert d.manoeuvre_samples == (300, 200) and d.samples == 500
    q = _ljung_box_by_hand(v[0], MAX_LAG) + _ljung_box_by_hand(v[1], MAX_LAG)
    assert d.ljung_box["y0"] == pytest.approx(q, rel=1e-9)
    assert d.ljung_box_p["y0"] == pytest.approx(stats.chi2.sf(q, 2 * MAX_LAG), rel=1e-9)
    share = (300 * v[0].mean() ** 2 + 200 * v[1].mean() ** 2) / np.sum(np.concatenate(v) ** 2)
    assert d.constant_share["y0"] == pytest.approx(share, rel=1e-9)
    # signal about each manoeuvre's mean
    spread = np.sum((v[0] - v[0].mean()) ** 2) + np.sum((v[1] - v[1].mean()) ** 2)
    assert d.signal_rms["y0"] == pytest.approx(np.sqrt(spread / 500), rel=1e-12)


def test_the_standard_error_of_the_mean_of_white_noise_is_sigma_over_root_n():
    rng = np.random.default_rng(1)
    n, sigma = 20000, 0.3
    t = np.arange(n) * 0.01
    z = sigma * rng.standard_normal((n, 1))
    d = _diagnose([t], [z], [np.zeros((n, 1))])
    assert d.mean_std["y0"] == pytest.approx(sigma / np.sqrt(n), rel=0.03)
    assert d.effective_samples["y0"] == pytest.approx(n, rel=0.03)


def test_the_effective_sample_size_of_an_ar1_residual():
    """AR(1), v_t = phi v_(t-1) + e_t: N_eff = N (1 - phi) / (1 + phi) (rho_k = phi^k)."""
    rng = np.random.default_rng(3)
    phi, n, runs = 0.6, 4000, 200
    t = np.arange(n) * 0.01
    means, errors, effective = [], [], []
    for _ in range(runs):
        e = rng.standard_normal(n + 200)
        v = np.zeros_like(e)
        for i in range(1, e.size):
            v[i] = phi * v[i - 1] + e[i]
        v = v[200:, None]  # past the start-up
        d = _diagnose([t], [v], [np.zeros((n, 1))])
        means.append(d.mean["y0"])
        errors.append(d.mean_std["y0"])
        effective.append(d.effective_samples["y0"])
    assert np.mean(effective) == pytest.approx(n * (1 - phi) / (1 + phi), rel=0.1)
    # the standard error against the scatter of the means over the runs (+-10 % at 200 runs)
    assert np.mean(errors) == pytest.approx(np.std(means), rel=0.15)
    assert np.mean(errors) == pytest.approx(np.sqrt((1 + phi) / (1 - phi) / n)
                                            / np.sqrt(1 - phi ** 2), rel=0.1)


def test_the_likelihood_shares_of_the_information_diagonal():
    t = np.arange(100) * 0.1
    z = np.column_stack([np.sin(t), np.cos(t), np.sin(2 * t)])
    y = 0.9 * z
    information = np.array([[4.0, 1.0], [4.0, 3.0], [0.0, 1e-9]])  # (n_out, n_par)
    d = _diagnose([t], [z], [y], information=information)
    by_hand = [(4 / 8 + 1 / (4 + 1e-9)) / 2, (4 / 8 + 3 / (4 + 1e-9)) / 2, (0 + 1e-9 / 4) / 2]
    assert [d.likelihood_share[k] for k in d.outputs] == pytest.approx(by_hand, rel=1e-12)
    assert sum(d.likelihood_share.values()) == pytest.approx(1.0, rel=1e-12)


def test_a_constant_residual_has_no_autocorrelation_and_noise_free_outputs_are_skipped():
    t = np.arange(50) * 0.1
    z = np.column_stack([np.round(4 * np.sin(t)) / 4])  # quarters: z - 1/8 is exact
    d = _diagnose([t], [z], [z - 0.125], noise=np.array([0.125 ** 2]))
    assert d.acf[0]["y0"].tolist() == [1.0] + [0.0] * (50 // 4)  # a quarter of the samples
    assert d.constant_share["y0"] == pytest.approx(1.0)
    assert channel_faults(d) and channel_faults(d, skip=["y0"]) == []
    assert d.max_lag == MAX_LAG and d.acf[0]["y0"].size == min(MAX_LAG, 50 // 4) + 1


@pytest.fixture(scope="module")
def honest():
    ac = us.navion()
    data = experiment.simulate_flight_data(ac, aerodynamics="quasisteady")
    builder = us.LongitudinalModel(ac, "quasisteady").builder()
    return us.output_error(builder, {"CLa_t": 3.0, "Cmq": -15.0, "Czde": -0.4, "Cmde": -1.1},
                           data)


def test_to_pandas_holds_the_fields_by_output(honest):
    d = honest.diagnostics
    frame = d.to_pandas()
    assert frame.index.tolist() == list(d.outputs) and frame.index.name == "output"
    for column in frame.columns.drop("biased"):
        assert frame[column].tolist() == [getattr(d, column)[k] for k in d.outputs]
    assert not frame["biased"].any()


def test_fit_statistics_of_a_fit(honest):
    table = honest.fit_statistics()
    names = list(honest.names)
    assert table.index.tolist() == names
    for k in names:
        est, std = honest.params[k], honest.std[k]
        assert table.loc[k, ("estimate", "")] == est and table.loc[k, ("std", "")] == std
        assert table.loc[k, ("std_percent", "")] == pytest.approx(100 * std / abs(est))
        assert table.loc[k, ("t_ratio", "")] == pytest.approx(est / std)
    corr = table["correlation"]
    assert corr.columns.tolist() == names and np.array_equal(corr.to_numpy(), honest.corr)


def test_the_residual_acf_plot(honest):
    d = honest.diagnostics
    cplt = us.plot_residual_acf(honest, outputs=["q", "u"])
    assert cplt.axes.shape == (2, 1)
    band = 1.96 / np.sqrt(d.manoeuvre_samples[0])
    for i, k in enumerate(["q", "u"]):
        ax = cplt.axes[i, 0]
        stems, markers, high, low = cplt.lines[i, 0]
        assert stems.get_gid() == f"acf:{k}"
        tops = [segment[1, 1] for segment in stems.get_segments()]
        assert tops == pytest.approx(d.acf[0][k].tolist(), abs=1e-15)
        assert np.allclose(markers.get_ydata(), d.acf[0][k])
        assert high.get_ydata()[0] == pytest.approx(band, rel=1e-3)
        assert low.get_ydata()[0] == pytest.approx(-band, rel=1e-3)
        assert ax.get_title() == f"{k}: Ljung-Box p = {d.manoeuvre_ljung_box_p[0][k]:.3g}"
        assert ax.get_ylabel() == "autocorrelation [-]"
    assert cplt.axes[-1, 0].get_xlabel() == "lag [samples]"
    assert us.plot_residual_acf(d).axes.shape == (len(d.outputs), 1)  # the diagnostics alone
    matplotlib.pyplot.close("all")


def test_the_residual_acf_plot_refuses_bad_arguments(honest):
    made = us.OutputErrorResult(**{**{f: getattr(honest, f) for f in (
        "params", "std", "std_corrected", "corr", "cov", "names", "noise_cov", "residuals",
        "fitted", "initial_states", "biases", "cost_history", "iterations", "simulations",
        "success", "message")}})
    with pytest.raises(ValueError, match="no diagnostics"):
        us.plot_residual_acf(made)
    with pytest.raises(TypeError, match="result"):
        us.plot_residual_acf("fit")
    with pytest.raises(ValueError, match="outputs"):
        us.plot_residual_acf(honest, outputs=["n_z"])
    with pytest.raises(ValueError, match="manoeuvre"):
        us.plot_residual_acf(honest, manoeuvre=1)
    _, axes = matplotlib.pyplot.subplots(2)
    with pytest.raises(ValueError, match="ax must hold 4 Axes"):
        us.plot_residual_acf(honest, ax=axes)
    matplotlib.pyplot.close("all")


def test_a_result_with_diagnostics_saves_and_loads_equal(honest, tmp_path):
    honest.save(tmp_path / "fit.json")
    loaded = us.OutputErrorResult.load(tmp_path / "fit.json")
    assert loaded == honest and loaded.diagnostics == honest.diagnostics
    assert isinstance(loaded.diagnostics, us.FitDiagnostics)
    assert np.array_equal(loaded.diagnostics.acf[0]["q"], honest.diagnostics.acf[0]["q"])


def test_an_undetermined_parameter_is_warned_of():
    """y = k x + 1e-7 w u: w is seen through 1e-7 of the input only, and a bound holds it.

    The data are of w = -1e5 (an input feed of -0.01), so that the bound
    w >= 1e-3 holds the estimate at 1e-3 while its Cramer-Rao deviation is
    some 1e4: over 1e3 times the estimate.
    """
    def builder(p):
        return control.ss([[-1.0]], [[1.0]], [[p["k"]]], [[1e-7 * p["w"]]],
                          inputs=["u"], outputs=["y"], states=["x"])

    t = np.arange(400) * 0.05
    u = np.sign(np.sin(t))
    rng = np.random.default_rng(2)
    y = control.forced_response(builder({"k": 2.0, "w": -1e5}), t, u).outputs
    data = us.FlightData(t, {"u": u}, {"y": y + 0.01 * rng.standard_normal(t.size)})
    res = us.output_error(builder, {"k": 1.5, "w": 1.0}, data, bounds={"w": (1e-3, None)})
    assert res.params["w"] == 1e-3 and res.std["w"] > 1e3 * abs(res.params["w"])
    assert res.success and "estimates the data do not determine" in res.message
    undetermined = [w for w in res.extra.warnings if "do not determine" in w]
    assert len(undetermined) == 1 and "w = 0.001 +- " in undetermined[0]
    assert "k = " not in undetermined[0]
    # the feed held at its bound leaves -0.01 u in the residuals: a square wave, coloured
    assert any(w.startswith("the residuals are coloured on every output") for w in
               res.extra.warnings)


def test_the_messages_of_the_rules_on_constructed_residuals():
    """Residuals made to be an offset, a ramp from zero, a ramp beside an offset, a flip."""
    rng = np.random.default_rng(4)
    t = np.arange(1000) * 0.01
    y = np.sin(3 * t)[:, None]
    noise = 0.01 * rng.standard_normal((t.size, 1))

    def faults(z, units=None):
        return channel_faults(_diagnose([t], [z], [y]), units)

    assert faults(y + noise) == []
    assert faults(y + 0.5 + noise, {"y0": "m"}) == [
        "y0: a constant 0.500 m offset (100% of its residual sum of squares): estimate a bias "
        "(Nuisance(output_bias=['y0']); in an identify file, [nuisance] output_bias = "
        "[\"y0\"]) or subtract the trim; or slow turbulence the model lacks leaves one "
        "(filter_error with a Dryden ShapingFilter on the gust input models it)"]
    # the second for a CLI user (a new user's review), the third for a record in turbulence
    # (a lateral review's fits in side gusts)
    ramp = faults(y + 0.1 * t[:, None] + noise, {"y0": "rad"})[0]  # 3/4 of it in the mean
    assert ramp.startswith("y0: a trend of 0.0999 rad/s in the residual") and "offset" not in ramp
    assert "slow turbulence" in ramp
    # a ramp on an offset: named by the larger (the slope's share 1/4 of a ramp from zero)
    assert faults(y + 1.0 + 0.1 * t[:, None] + noise)[0].startswith("y0: a constant 1.50 offset")
    both = faults(y - 0.2 + 0.1 * t[:, None] + noise)[0]  # from -0.2 to 0.8: a ramp
    assert both.startswith("y0: a trend of 0.0999 per s")
    assert both.endswith("(values in the output's units)")
    flipped = faults(-y + noise)[0]
    assert "weighted out" in flipped and "(correlation -1.00): a sign convention flipped?" in flipped
    assert "sign convention" not in faults(0.1 * y + noise)[0]  # a scale: worse than the mean
    biased = _diagnose([t], [y + 0.5 + noise], [y + 0.5], biased=["y0"])
    assert channel_faults(biased) == []


def _ljung_box_p(v, lags=20):
    # Ljung & Box (1978), written out: Q = N (N + 2) sum_k rho_k^2 / (N - k), chi-square(lags)
    from scipy import stats

    c = v - v.mean()
    n = c.size
    rho = np.array([np.sum(c[:-k] * c[k:]) for k in range(1, lags + 1)]) / np.sum(c * c)
    q = n * (n + 2) * np.sum(rho**2 / (n - np.arange(1, lags + 1)))
    return stats.chi2.sf(q, lags)


def test_a_forgotten_input_delay_is_warned_of_through_the_coloured_residuals():
    # A new user's record: a 30 ms elevator delay not given. The fit "converged" with the
    # derivatives 20 standard deviations off and said nothing of the residuals, coloured
    # on every output; the warning names the likely causes. Reference: the Ljung-Box p of
    # each output's residuals, computed here.
    def builder(p):
        return control.ss([[p["za"], 1.0], [p["ma"], p["mq"]]], [[0.0], [p["mde"]]],
                          np.eye(2), np.zeros((2, 1)), inputs=["elevator"],
                          outputs=["alpha", "q"], states=["alpha", "q"])

    truth = {"za": -1.2, "ma": -6.0, "mq": -2.5, "mde": -8.0}
    t = np.arange(0.0, 15.0, 0.01)
    de = us.multistep(t, "3211", 0.4, 0.035, start=1.0)
    shifted = np.concatenate([np.zeros(3), de[:-3]])  # 30 ms, three samples
    y = control.forced_response(builder(truth), t, shifted).outputs
    rng = np.random.default_rng(8)
    outs = {"alpha": y[0] + 2e-4 * rng.standard_normal(t.size),
            "q": y[1] + 5e-4 * rng.standard_normal(t.size)}
    start = {k: 0.8 * v for k, v in truth.items()}
    forgot = us.output_error(builder, start, us.FlightData(t, {"elevator": de}, outs))
    assert forgot.success
    for k in ("alpha", "q"):
        assert _ljung_box_p(np.asarray(forgot.residuals[0][k])) < 1e-3
    assert any(w.startswith("the residuals are coloured on every output") and
               "input delay not given" in w for w in forgot.extra.warnings)
    assert "the residuals are coloured on every output" in forgot.message
    given = us.output_error(builder, start, us.FlightData(t, {"elevator": de}, outs,
                                                           input_delays={"elevator": 0.03}))
    assert given.success and not any("coloured" in w for w in given.extra.warnings)
    for k, v in truth.items():
        assert abs(given.params[k] - v) < 4 * given.std[k]
