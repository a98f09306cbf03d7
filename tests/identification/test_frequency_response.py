"""Measured frequency responses (``estimate_frequency_response``, ``plot_measured_response``).

References, each independent of the estimator:

* the exact frequency response of the discrete filter that makes the
  data (``scipy.signal.lfilter``; its response ``B(z) / A(z)`` at ``z =
  exp(j omega dt)`` evaluated by ``numpy.polyval``), and of a continuous
  transfer function driven by a first-order-hold input (python-control's
  ``sample_system(..., "foh")``, the exact relation between the samples);
* the textbook coherence of a linear system with output noise, ``gamma^2
  = S / (S + N)`` with ``S = |H|^2 G_uu`` and ``N = G_nn`` (Bendat and
  Piersol 2010, Ch. 6 and 9), and the textbook normalised random
  errors of the magnitude and of the coherence (their Ch. 9,
  ``sqrt(2) (1 - gamma^2) / (|gamma| sqrt(n_d))``), checked by
  the scatter over seeds;
* two correlated inputs of known, different filters: the conditioned
  responses are the filters, the single-input response is not.
"""

import copy
import pickle

import control
import matplotlib.pyplot as plt
import numpy as np
import pytest
import scipy.signal

import unsteady_ss as us

DT = 0.05
T = np.arange(0.0, 1000.0, DT)
LAG = ([0.2, 0.1], [1.0, -0.7])  # y_k = 0.7 y_{k-1} + 0.2 u_k + 0.1 u_{k-1}
OMEGA = np.geomspace(0.7, 30.0, 30)


def filter_response(b, a, omega, dt=DT):
    z = np.exp(-1j * omega * dt)  # polynomials in z^-1
    return np.polyval(b[::-1], z) / np.polyval(a[::-1], z)


def lag_data(seed, noise, n=T.size):
    rng = np.random.default_rng(seed)
    u = rng.standard_normal(n)
    y = scipy.signal.lfilter(*LAG, u) + noise * rng.standard_normal(n)
    return us.FlightData(T[:n], {"u": u}, {"y": y})


def test_noise_free_data_of_a_linear_system_have_coherence_one_and_its_response():
    frd = us.estimate_frequency_response(lag_data(0, 0.0, 8000), "u", "y", OMEGA)
    assert np.min(frd.coherence) > 0.9999 and np.min(frd.multiple_coherence) > 0.9999
    truth = filter_response(*LAG, OMEGA)
    assert np.max(np.abs(frd.frdata[0, 0] - truth) / np.abs(truth)) < 5e-3
    assert np.max(frd.random_error) < 0.01
    assert frd.input_labels == ["u"] and frd.output_labels == ["y"]
    np.testing.assert_allclose(frd.windows, [160.0, 80.0, 40.0], atol=0.05)  # of 400 s


def test_coherence_is_the_textbook_signal_to_noise_value_within_its_random_error():
    sigma_n = 0.3
    truth = filter_response(*LAG, OMEGA)
    expected = np.abs(truth) ** 2 / (np.abs(truth) ** 2 + sigma_n ** 2)  # G_uu = 1
    assert 0.25 < expected.min() < 0.35 and expected.max() > 0.9  # a range of SNR
    scores, magnitude_scores = [], []
    for seed in range(8):
        frd = us.estimate_frequency_response(lag_data(seed, sigma_n), "u", "y", OMEGA,
                                             windows=[20.0])
        gamma2 = frd.coherence[0, 0]
        eps = frd.random_error[0, 0]
        n_d = (1 - gamma2) / (2 * eps ** 2 * gamma2)  # the averages the estimate used
        scores.append((gamma2 - expected) / (np.sqrt(2) * (1 - expected)
                                            / np.sqrt(expected * n_d)))  # B&P's random error of the coherence
        magnitude_scores.append((np.abs(frd.frdata[0, 0]) - np.abs(truth)) / np.abs(truth) / eps)
    scores, magnitude_scores = np.array(scores), np.array(magnitude_scores)
    # 99 Hann segments of 401 samples overlapped by half, 200 apart (the first at 0, the
    # last ending at the record's last sample): 93.8 equivalent averages (Welch 1967)
    assert n_d == pytest.approx(93.8, abs=0.1)
    assert 0.5 < np.sqrt(np.mean(scores ** 2)) < 1.2 and abs(np.mean(scores)) < 0.3
    assert 0.8 < np.sqrt(np.mean(magnitude_scores ** 2)) < 1.2  # eps is the 1-sigma error
    assert abs(np.mean(magnitude_scores)) < 0.3


def _hann(n):
    return 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / (n - 1))


def _welch_averages(n, starts):
    """Welch (1967): K^2 / sum_ij rho(s_i - s_j)^2 over the segments' starts, written out."""
    w = _hann(n)
    rho = lambda d: w[d:] @ w[:n - d] / (w @ w) if d < n else 0.0
    return len(starts) ** 2 / sum(rho(abs(a - b)) ** 2 for a in starts for b in starts)


@pytest.mark.parametrize("samples", [4001, 4000, 3790])
def test_the_random_error_counts_the_averages_of_the_segments_as_placed(samples):
    # a 20 s window (401 samples, hops of at most 200) over records of 4001 samples (19
    # segments exactly 200 apart: Welch's K / (1 + 2 sum (1 - k/K) rho_k^2)), and of 4000 and
    # 3790 samples, whose segments are spread a sample more or less apart; n_d read back
    # from the public random error, eps^2 = (1 - gamma^2) / (2 n_d gamma^2)
    frd = us.estimate_frequency_response(lag_data(4, 0.3, samples), "u", "y", OMEGA[:5],
                                         windows=[20.0])
    g2, eps = frd.coherence[0, 0], frd.random_error[0, 0]
    n_d = (1 - g2) / (2 * eps ** 2 * g2)
    count = -(-(samples - 401) // 200) + 1
    starts = np.round(np.linspace(0, samples - 401, count)).astype(int)
    expected = _welch_averages(401, list(starts))
    if samples == 4001:
        w, k = _hann(401), np.arange(1, count)
        rho = np.array([w[j * 200:] @ w[:401 - j * 200] / (w @ w) if j * 200 < 401 else 0.0
                        for j in k])
        assert expected == pytest.approx(count / (1 + 2 * np.sum((1 - k / count) * rho ** 2)),
                                         rel=1e-12)
    np.testing.assert_allclose(n_d, expected, rtol=1e-9)


SHORT_PERIOD = control.tf([4.0, 4.0], [1.0, 2.4, 9.0])  # a short-period-like q / elevator


def test_a_transfer_function_driven_by_noise_is_measured_within_its_random_error():
    # the truth: the exact relation of the samples for a first-order-hold input
    t = T[:8000]
    rng = np.random.default_rng(3)
    u = rng.standard_normal(t.size)
    y = control.forced_response(SHORT_PERIOD, t, u).outputs + 0.3 * rng.standard_normal(t.size)
    omega = np.geomspace(0.6, 12.0, 25)
    frd = us.estimate_frequency_response(us.FlightData(t, {"elevator": u}, {"q": y}),
                                         "elevator", "q", omega)
    truth = control.sample_system(SHORT_PERIOD, DT, method="foh")(np.exp(1j * omega * DT))
    good = frd.coherence[0, 0] > 0.6
    assert good.sum() > 15
    relative = np.abs(frd.frdata[0, 0] - truth) / np.abs(truth)
    # the complex error has a magnitude and a phase part, each of 1-sigma eps
    assert np.all(relative[good] < 4 * np.sqrt(2) * frd.random_error[0, 0][good])
    assert 0.4 < np.sqrt(np.mean((relative[good] / frd.random_error[0, 0][good]) ** 2)) < 2.0


def test_a_sweep_measures_the_transfer_function_by_transforms_and_by_windows():
    # a logarithmic sweep for 110 s, then 20 s at rest (the response dies out in the record)
    t = np.arange(0.0, 130.0, DT)
    u = np.zeros(t.size)
    u[t <= 110.0] = us.frequency_sweep(t[t <= 110.0], (0.3, 15.0), 1.0, method="logarithmic")
    y = control.forced_response(SHORT_PERIOD, t, u).outputs
    omega = np.geomspace(0.6, 12.0, 25)
    truth = control.sample_system(SHORT_PERIOD, DT, method="foh")(np.exp(1j * omega * DT))
    data = us.FlightData(t, {"elevator": u}, {"q": y})
    fd = us.fourier_transform(data, omega)  # the whole record: Y / U is the response
    # of the continuous system to the input linear between samples (the cubic through the
    # output's samples is off by O(dt^2) where y'' has the kinks of the input's slope)
    continuous = SHORT_PERIOD(1j * omega)
    assert np.max(np.abs(fd.outputs["q"] / fd.inputs["elevator"] / continuous - 1)) < 4e-3
    assert np.max(np.abs(truth / continuous - 1)) > 0.02  # which the samples' relation is not
    # windows on a sweep: a segment holds a frequency's input near its edge and cuts off
    # part of the response; the bias (not in the random error, which is that of
    # stationary data) stays within 6 % (3.8 % measured; 15 % before the segments
    # covered the record's end)
    frd = us.estimate_frequency_response(data, "elevator", "q", omega)
    good = frd.coherence[0, 0] > 0.6
    assert good.all()
    relative = np.abs(frd.frdata[0, 0] - truth) / np.abs(truth)
    assert np.max(relative) < 0.06 and np.median(relative) < 0.02


def test_the_segments_cover_the_record_to_its_last_sample():
    # a sweep that reaches the top of its band in the record's last 20 s, in a record
    # whose length leaves a remainder after whole hops (6000 samples: with the 48 s window,
    # segments every 24 s from 0 would end at 96 s, and that window would see no input at
    # 8-10 rad/s; a reviewer measured |H| 12 to 1289 times too large there, coherence 0.99).
    # Reference: the exact relation between the samples (first-order hold).
    dt = 0.02
    t = np.arange(0.0, 120.0, dt)
    plant = SHORT_PERIOD * control.tf([15.0], [1.0, 15.0])
    u = us.frequency_sweep(t, (0.3, 15.0), 0.02, method="logarithmic")
    y = control.forced_response(plant, t, u).outputs
    omega = np.array([5.0, 8.0, 9.0, 10.0])
    truth = control.sample_system(plant, dt, method="foh")(np.exp(1j * omega * dt))
    data = us.FlightData(t, {"elevator": u}, {"q": y})
    for windows in (None, [48.0]):
        frd = us.estimate_frequency_response(data, "elevator", "q", omega, windows=windows)
        assert np.max(np.abs(frd.frdata[0, 0] / truth - 1)) < 0.05, windows
    # every window reads the last second (the taper weighs the very last samples ~0):
    # changing it changes the window's estimate
    late = y.copy()
    late[-50:] += 1.0
    changed = us.FlightData(t, {"elevator": u}, {"q": late})
    for w in (48.0, 24.0, 12.0):
        a = us.estimate_frequency_response(data, "elevator", "q", omega, windows=[w])
        b = us.estimate_frequency_response(changed, "elevator", "q", omega, windows=[w])
        assert np.all(np.abs(a.frdata - b.frdata) > 1e-6), w


def test_two_correlated_inputs_are_separated_by_conditioning():
    rng = np.random.default_rng(7)
    n = 12000
    x1 = rng.standard_normal(n)
    x2 = 0.8 * x1 + 0.6 * rng.standard_normal(n)  # correlation 0.8 with x1
    h1, h2 = LAG, ([0.5], [1.0, -0.3])
    y = (scipy.signal.lfilter(*h1, x1) + scipy.signal.lfilter(*h2, x2)
         + 0.2 * rng.standard_normal(n))
    data = us.FlightData(T[:n], {"elevator": x1, "flap": x2}, {"q": y})
    frd = us.estimate_frequency_response(data, ["elevator", "flap"], "q", OMEGA)
    for k, (b, a) in enumerate((h1, h2)):
        truth = filter_response(b, a, OMEGA)
        relative = np.abs(frd.frdata[0, k] - truth) / np.abs(truth)
        assert np.all(relative < 4 * np.sqrt(2) * frd.random_error[0, k])
    assert np.all(frd.multiple_coherence > frd.coherence.max(axis=1) - 1e-12)
    alone = us.estimate_frequency_response(data, "elevator", "q", OMEGA)
    truth = filter_response(*h1, OMEGA)
    error_alone = np.abs(alone.frdata[0, 0] - truth) / np.abs(truth)
    assert np.all(error_alone > 4 * alone.random_error[0, 0])  # x2 effect taken as x1 effect


def test_the_attributes_survive_copies_and_pickling():
    frd = us.estimate_frequency_response(lag_data(1, 0.1, 4000), "u", "y", OMEGA[:5])
    for other in (copy.copy(frd), copy.deepcopy(frd), pickle.loads(pickle.dumps(frd))):
        np.testing.assert_array_equal(other.coherence, frd.coherence)
        np.testing.assert_array_equal(other.random_error, frd.random_error)
    assert frd.coherence.shape == frd.random_error.shape == (1, 1, 5)
    assert frd.multiple_coherence.shape == (1, 5)


def test_a_window_of_too_few_averages_is_left_out_and_the_default_grid_follows():
    # 200 s: the 80 s window without overlap is two segments, fewer than 2 + 1 averages
    # for two inputs (Welch's count without overlap: the segments themselves)
    data = lag_data(0, 0.1, 4000)
    frd = us.estimate_frequency_response(data, ["u"], "y", overlap=0.0)
    np.testing.assert_allclose(frd.windows, [80.0, 40.0, 20.0], atol=0.05)
    two = us.estimate_frequency_response(
        us.FlightData(data.time, {"u": data.inputs["u"], "v": np.cos(data.time ** 1.3)},
                      data.outputs), ["u", "v"], "y", overlap=0.0)
    np.testing.assert_allclose(two.windows, [40.0, 20.0], atol=0.05)
    assert two.omega[0] == pytest.approx(4 * np.pi / (0.2 * data.time[-1]))  # 2 periods
    assert two.omega[-1] == pytest.approx(np.pi / DT / 2)


def test_several_manoeuvres_average_together():
    # two halves of a record give the same averages as one estimate of their segments
    one = us.estimate_frequency_response([lag_data(2, 0.3, 4000), lag_data(3, 0.3, 4000)],
                                         "u", "y", OMEGA, windows=[20.0])
    half = us.estimate_frequency_response(lag_data(2, 0.3, 4000), "u", "y", OMEGA,
                                          windows=[20.0])
    ratio = (half.random_error / one.random_error) ** 2 * (half.coherence / one.coherence)
    # eps^2 ~ (1 - gamma^2) / (gamma^2 n_d): twice the averages (coherence aside)
    assert np.median(ratio * (1 - one.coherence) / (1 - half.coherence)) == pytest.approx(
        2.0, rel=0.05)


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(input="v"), ValueError, "input"),
    (dict(output=["y", "y"]), ValueError, "output"),
    (dict(omega=[0.1, 1.0]), ValueError, "omega must be within"),
    (dict(omega=[1.0, 100.0]), ValueError, "omega must be within"),
    (dict(windows=[500.0]), ValueError, "windows must be in"),
    (dict(windows=[190.0], overlap=0.0), ValueError, "give too few segments"),
    (dict(overlap=0.95), ValueError, "overlap must be in"),
    (dict(data="x"), TypeError, "data must be"),
    (dict(windows=[]), ValueError, r"^windows must not be empty$"),
    (dict(data=[lag_data(0, 0.1, 4000), us.FlightData(2 * T[:2000], {"u": np.ones(2000)},
                                                      {"y": np.ones(2000)})]),
     ValueError, r"data\[1\] has the sample interval 0\.1 s, data\[0\] 0\.05 s: the "
                 r"manoeuvres must share one"),
])
def test_estimate_frequency_response_refuses_bad_arguments_by_name(kwargs, error, match):
    arguments = dict(data=lag_data(0, 0.1, 4000), input="u", output="y", omega=OMEGA[:5])
    with pytest.raises(error, match=match):
        us.estimate_frequency_response(**{**arguments, **kwargs})


def test_inputs_that_are_not_excited_or_move_together_are_named():
    # a zero input, and two inputs of which one is the other doubled: their spectral matrix
    # is singular (it was numpy's bare "LinAlgError: Singular matrix")
    data = lag_data(0, 0.1, 4000)
    u = data.inputs["u"]
    for inputs in ({"u": np.zeros_like(u)}, {"u": u, "v": 2.0 * u}):
        record = us.FlightData(data.time, inputs, data.outputs)
        with pytest.raises(ValueError, match=r"input \[.*\]: the inputs' spectral matrix is "
                                             r"singular"):
            us.estimate_frequency_response(record, list(inputs), "y", OMEGA[:5])


def test_a_record_too_short_for_the_default_grid_says_so():
    # 1 s at 20 Hz: the longest window (0.38 s) resolves from 33 rad/s, above half the
    # Nyquist frequency (31.4 rad/s); the message named omega, which was not given
    t = np.arange(0.0, 1.0, DT)
    record = us.FlightData(t, {"u": t ** 2}, {"y": t})
    with pytest.raises(ValueError, match="the record is too short for it; give omega"):
        us.estimate_frequency_response(record, "u", "y")


def test_the_plot_draws_the_measured_response_its_coherence_and_the_models():
    frd = us.estimate_frequency_response(lag_data(0, 0.3, 8000), "u", "y", OMEGA)
    model = control.tf(*LAG, DT, inputs="u", outputs="y")
    sampled = control.frd(filter_response(*LAG, OMEGA[::3]), OMEGA[::3])
    cplt = us.plot_measured_response(frd, {"filter": model, "its FRD": sampled})
    magnitude, phase, coherence = (cplt.lines[k, 0] for k in range(3))
    measured = [line for line in magnitude if line.get_gid() == "measured"][0]
    np.testing.assert_allclose(measured.get_ydata(), 20 * np.log10(np.abs(frd.frdata[0, 0])))
    drawn_model = [line for line in magnitude if line.get_gid() == "model:filter"][0]
    np.testing.assert_allclose(drawn_model.get_ydata(),
                               20 * np.log10(np.abs(filter_response(*LAG, OMEGA))), rtol=1e-10)
    frd_line = [line for line in phase if line.get_gid() == "model:its FRD"][0]
    np.testing.assert_allclose(frd_line.get_xdata(), OMEGA[::3])
    np.testing.assert_allclose(coherence[0].get_ydata(), frd.coherence[0, 0])
    assert [a.get_ylabel() for a in cplt.axes[:, 0]] == ["magnitude [dB]", "phase [deg]",
                                                         "coherence [-]"]
    assert cplt.axes[2, 0].get_xlabel() == "frequency [rad/s]"
    assert [t.get_text() for t in cplt.legend[0, 0].get_texts()] == [
        "random error (1 sigma)", "measured", "filter", "its FRD"]
    plt.close(cplt.figure)
    with pytest.raises(ValueError, match="measured must carry coherence"):
        us.plot_measured_response(control.frd([1.0, 1.0], [1.0, 2.0]))
    with pytest.raises(ValueError, match=r"models\['mimo'\] has neither"):
        us.plot_measured_response(frd, {"mimo": control.ss(-np.eye(2), np.eye(2), np.eye(2), 0)})
    plt.close("all")
