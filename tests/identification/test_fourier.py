"""Finite Fourier integrals of records (``fourier_transform``, ``FrequencyData``).

References: the exact Fourier integrals over ``[0, T]`` in closed form
(integration by parts, written out below) of ``t exp(-a t)``, of a sine
burst ``sin(b t)`` (which ends at a nonzero value, where a plain DFT is
off by ``O(dt)``) and of a raised-cosine pulse; the end weights of the
transform against their closed forms (Numerical Recipes Eq. 13.9.14)
evaluated in 50-digit mpmath; the chirp-z sums against the sums written
out as a matrix product.
"""

import mpmath
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.identification import _fourier

T_END = 10.0
OMEGA = np.linspace(0.0, 12.1, 61)  # uniform: one chirp-z transform (2 rad/s not on it)
OMEGA_LOG = np.geomspace(0.05, 12.0, 40)  # not uniform: one point each


def texp_exact(w, a=1.0, T=T_END):
    # int_0^T t e^{-s t} dt = (1 - e^{-sT}(1 + sT)) / s^2, s = a + j w
    s = a + 1j * w
    return (1.0 - np.exp(-s * T) * (1.0 + s * T)) / s ** 2


def sine_exact(w, b=2.0, T=T_END):
    # int_0^T sin(bt) e^{-jwt} dt = (b - e^{-jwT} (b cos bT + jw sin bT)) / (b^2 + (jw)^2)
    jw = 1j * w
    return (b - np.exp(-jw * T) * (b * np.cos(b * T) + jw * np.sin(b * T))) / (b ** 2 + jw ** 2)


def pulse_exact(w, tau=2.0):
    # x = (1 - cos(2 pi t / tau)) / 2 on [0, tau], 0 after: the integral over [0, tau]
    # of e^{-jwt} / 2 less that of cos(c t) e^{-jwt} / 2, c = 2 pi / tau (both in closed form)
    jw = 1j * w
    c = 2 * np.pi / tau
    e = np.exp(-jw * tau)
    with np.errstate(invalid="ignore", divide="ignore"):
        first = np.where(w == 0, tau, (1 - e) / np.where(w == 0, 1.0, jw))
    second = jw * (1 - e) / (c ** 2 + jw ** 2)  # cos(c tau) = 1, sin(c tau) = 0
    return 0.5 * (first - second)


def record(n, x_of_t, T=T_END):
    # the signal as an output (the cubic through the samples); the input at 0
    t = np.linspace(0.0, T, n)
    return us.FlightData(t, {"u": np.zeros(n)}, {"y": x_of_t(t)}), t


def plain_dft(t, x, w):
    return (t[1] - t[0]) * np.exp(-1j * np.outer(w, t)) @ x


@pytest.mark.parametrize("omega", [OMEGA, OMEGA_LOG], ids=["uniform", "log"])
@pytest.mark.parametrize("signal, exact, tolerance, gain", [
    (lambda t: t * np.exp(-t), texp_exact, 5e-7, 100.0),
    (lambda t: np.sin(2.0 * t), sine_exact, 2e-5, 1000.0),
    # a pulse within the record: zero at both ends, where the plain DFT (the trapezoid
    # rule then) is accurate, here about 3 times more so than the cubic; the error of
    # both is that of the jumps of x'' at t = 0 and 2 s
    (lambda t: np.where(t < 2.0, 0.5 * (1 - np.cos(np.pi * t)), 0.0), pulse_exact, 2e-5, 0.1),
], ids=["t_exp", "sine_burst", "raised_cosine_pulse"])
def test_the_transform_is_the_exact_fourier_integral_and_beats_the_plain_dft(
        signal, exact, tolerance, gain, omega):
    data, t = record(201, signal)  # dt = 0.05 s
    fd = us.fourier_transform(data, omega)
    error = np.max(np.abs(fd.outputs["y"] - exact(omega)))
    dft_error = np.max(np.abs(plain_dft(t, data.outputs["y"], omega) - exact(omega)))
    assert error < tolerance
    assert error < dft_error / gain  # `gain`: how much better than the plain DFT at least
    np.testing.assert_array_equal(fd.inputs["u"], 0.0)
    cubic = us.fourier_transform(us.FlightData(t, {"u": data.outputs["y"]}, {"y": t}), omega,
                                 input_hold="cubic")
    np.testing.assert_array_equal(cubic.inputs["u"], fd.outputs["y"])


def test_the_error_falls_as_dt_to_the_fourth_for_a_smooth_signal():
    # the sine burst ends at sin(20) != 0: the DFT's error is O(dt), the transform's O(dt^4)
    errors, dft_errors = [], []
    for n in (101, 201, 401):
        data, t = record(n, lambda t: np.sin(2.0 * t))
        errors.append(np.max(np.abs(us.fourier_transform(data, OMEGA).outputs["y"]
                                    - sine_exact(OMEGA))))
        dft_errors.append(np.max(np.abs(plain_dft(t, data.outputs["y"], OMEGA)
                                        - sine_exact(OMEGA))))
    assert all(12.0 < a / b < 20.0 for a, b in zip(errors, errors[1:]))  # 2^4 = 16
    assert all(1.8 < a / b < 2.2 for a, b in zip(dft_errors, dft_errors[1:]))  # 2^1
    assert errors[-1] < 1e-6 < 1e-3 < dft_errors[-1]


def test_the_phase_reference_is_the_first_sample():
    # the same signal recorded from t0 = 100 s: the same transform (time from the first sample)
    t = np.linspace(100.0, 100.0 + T_END, 201)
    data = us.FlightData(t, {"u": np.zeros(t.size)}, {"y": np.sin(2.0 * (t - 100.0))})
    fd = us.fourier_transform(data, OMEGA)
    assert np.max(np.abs(fd.outputs["y"] - sine_exact(OMEGA))) < 2e-5


@pytest.mark.parametrize("omega", [OMEGA, OMEGA_LOG, np.array([0.0, 0.5, 62.0])],
                         ids=["uniform", "log", "ends"])
def test_an_input_is_integrated_exactly_as_the_linear_interpolant_of_its_samples(omega):
    # the reference: the integral of each linear piece a + b s over [t_k, t_k + dt] in closed
    # form, summed: int (a + b s) e^{-jws} ds = [e^{-jws} (-(a + b s) / (jw) + b / w^2)]
    rng = np.random.default_rng(4)
    t = np.arange(0.0, 5.0 + 1e-9, 0.05)
    u = rng.standard_normal(t.size)
    data = us.FlightData(t, {"u": u}, {"y": np.zeros(t.size)})
    fd = us.fourier_transform(data, omega)
    for w, got in zip(omega, fd.inputs["u"]):
        slope = np.diff(u) / 0.05
        a, t0, t1 = u[:-1] - slope * t[:-1], t[:-1], t[1:]
        if w == 0:
            exact = np.sum(a * 0.05 + slope * (t1 ** 2 - t0 ** 2) / 2)
        else:
            def primitive(s):
                return np.exp(-1j * w * s) * (-(a + slope * s) / (1j * w) + slope / w ** 2)
            exact = np.sum(primitive(t1) - primitive(t0))
        assert abs(got - exact) < 1e-10 * np.sum(np.abs(u)) * 0.05  # the primitive: 1 / w^2


@pytest.mark.parametrize("theta", [0.0, 1e-4, -3e-3, 0.02, -0.0999, 0.1001, 0.5, -1.7, 3.1])
def test_the_end_weights_match_their_closed_forms_in_50_digits(theta):
    mpmath.mp.dps = 50
    t = mpmath.mpf(-theta)  # the weights at -theta: exp(-j omega t)
    if t == 0:
        exact = [1, -mpmath.mpf(2) / 3, mpmath.mpf(7) / 24, -mpmath.mpf(1) / 6,
                 mpmath.mpf(1) / 24]  # the theta -> 0 limits of Eq. 13.9.14
    else:
        c, s, c2, s2, t2, t4 = (mpmath.cos(t), mpmath.sin(t), mpmath.cos(2 * t),
                                mpmath.sin(2 * t), t * t, t ** 4)
        exact = [(6 + t2) / (3 * t4) * (3 - 4 * c + c2),
                 mpmath.mpc(-42 + 5 * t2 + (6 + t2) * (8 * c - c2),
                            -12 * t + 6 * t ** 3 + (6 + t2) * s2) / (6 * t4),
                 mpmath.mpc(14 * (3 - t2) - 7 * (6 + t2) * c, 30 * t - 5 * (6 + t2) * s) / (6 * t4),
                 mpmath.mpc(-4 * (3 - t2) + 2 * (6 + t2) * c, -12 * t + 2 * (6 + t2) * s) / (3 * t4),
                 mpmath.mpc(2 * (3 - t2) - (6 + t2) * c, 6 * t - (6 + t2) * s) / (6 * t4)]
    weight, alphas = _fourier._weights(np.array([-theta]))
    got = [weight[0], *(a[0] for a in alphas)]
    for g, e in zip(got, exact):
        assert abs(complex(g) - complex(e)) < 1e-11


@pytest.mark.parametrize("omega", [np.linspace(-3.0, 5.0, 17), np.array([0.1, 0.7, 3.0, 3.5])])
def test_the_chirp_z_sums_are_the_sums_written_out(omega):
    rng = np.random.default_rng(1)
    x = rng.standard_normal((3, 50))
    dt = 0.1
    written = x @ np.exp(-1j * np.outer(np.arange(50) * dt, omega))
    np.testing.assert_allclose(_fourier.sampled_sums(x, dt, omega), written, rtol=0, atol=1e-12)


def test_long_records_do_not_keep_their_chirp_z_plans():
    # a plan holds an FFT of about twice the record: beyond CHIRP_Z_KEPT_POINTS
    # it is set up each time (the cache does not grow); the sums stay those
    # written out (reference: the direct sum, in blocks to bound memory; both
    # round phases of up to 1,300 rad, hence 1e-11 of the sum of |x|)
    n = _fourier.CHIRP_Z_KEPT_POINTS + 1000
    omega = np.linspace(0.3, 2.0, 5)  # uniform, off the DFT bins: the chirp-z path
    x = np.random.default_rng(2).standard_normal((1, n))
    dt = 0.01
    _fourier._kept_chirp_z.cache_clear()
    got = _fourier.sampled_sums(x, dt, omega)
    assert _fourier._kept_chirp_z.cache_info().currsize == 0
    written = sum(x[:, k:k + 8192] @ np.exp(-1j * np.outer(np.arange(k, min(k + 8192, n)) * dt,
                                                            omega)) for k in range(0, n, 8192))
    np.testing.assert_allclose(got, written, rtol=0, atol=1e-11 * np.abs(x).sum())
    _fourier.sampled_sums(x[:, :500], dt, omega)  # a short record's plan is kept
    assert _fourier._kept_chirp_z.cache_info().currsize == 1


def test_frequency_data_is_a_record_built_from_given_transforms():
    fd = us.FrequencyData([0.5, 1.0], {"elevator": [1 + 2j, 3.0]}, {"q": [1e-300j, -1.0]})
    assert fd.inputs["elevator"].dtype == complex and not fd.inputs["elevator"].flags.writeable
    assert us.FrequencyData.from_dict(fd.to_dict()) == fd
    frame = fd.to_pandas()
    assert frame[("output", "q")].tolist() == [1e-300j, -1.0 + 0j]


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(omega=[1.0, 0.5]), ValueError, "omega must be strictly increasing"),
    (dict(inputs={"u": [1.0]}), ValueError, r"inputs\['u'\] must have one value per frequency"),
    (dict(outputs={"y": [np.nan, 1.0]}), ValueError, r"outputs\['y'\] must be finite"),
    (dict(outputs={}), TypeError, "outputs must be a nonempty dict"),
    (dict(inputs=[1.0, 2.0]), TypeError, "inputs"),
    (dict(inputs={"u": ["a", 1.0]}), TypeError, r"inputs\['u'\]"),
])
def test_frequency_data_refuses_bad_fields_by_name(kwargs, error, match):
    fields = dict(omega=[0.5, 1.0], inputs={"u": [1.0, 2.0]}, outputs={"y": [1j, 2j]})
    with pytest.raises(error, match=match):
        us.FrequencyData(**{**fields, **kwargs})


def test_fourier_transform_refuses_what_it_cannot_integrate():
    data, _ = record(201, np.sin)  # dt = 0.05 s: Nyquist 62.8 rad/s
    with pytest.raises(ValueError, match="omega must be within the Nyquist band"):
        us.fourier_transform(data, [1.0, 70.0])
    with pytest.raises(TypeError, match="data must be"):
        us.fourier_transform(data.inputs, [1.0])
    with pytest.raises(ValueError, match="input_hold must be one of"):
        us.fourier_transform(data, [1.0], input_hold="zero")
    short, _ = record(6, np.sin)
    with pytest.raises(ValueError, match="data must hold at least 8 samples"):
        us.fourier_transform(short, [1.0])


@pytest.mark.parametrize("bins", [np.arange(3, 20), np.arange(-6, 9), np.arange(40, 56)],
                         ids=["positive", "both signs", "beyond half the length"])
def test_a_grid_on_dft_bins_gives_the_sums_written_out(bins):
    # a grid on the bins of a DFT of 60 samples (the record of 50 zero-padded) is one FFT;
    # the reference: the sums written out at the grid's own frequencies
    rng = np.random.default_rng(5)
    x = rng.standard_normal((3, 50))
    dt = 0.1
    omega = 2 * np.pi * bins / (60 * dt)
    assert _fourier._dft_bins(50, dt, omega, omega[1] - omega[0])[0] == 60
    written = x @ np.exp(-1j * np.outer(np.arange(50) * dt, omega))
    np.testing.assert_allclose(_fourier.sampled_sums(x, dt, omega), written, rtol=0, atol=1e-12)
    off = omega * (1 + 1e-9)  # off the bins by more than the phase tolerance: a chirp-z transform
    assert _fourier._dft_bins(50, dt, off, off[1] - off[0]) is None
    np.testing.assert_allclose(_fourier.sampled_sums(x, dt, off),
                               x @ np.exp(-1j * np.outer(np.arange(50) * dt, off)), atol=1e-12)


@pytest.mark.parametrize("delay", [0.05, 0.0125, 0.37])  # 1 sample; dt / 4; 7.4 samples
def test_a_delayed_input_is_integrated_as_the_delayed_linear_interpolant(delay):
    # Regression: input_delays were ignored (the transforms of a delayed record were those
    # of the undelayed one), and frequency_output_error fitted the delay into the
    # derivatives without a word. Reference: u(t - tau), the linear interpolant of the
    # samples delayed (its first sample held before the record), integrated piece by
    # piece in closed form over [0, T]: a constant on [0, tau], then each delayed piece.
    rng = np.random.default_rng(5)
    t = np.arange(0.0, 5.0 + 1e-9, 0.05)
    u = rng.standard_normal(t.size)
    data = us.FlightData(t, {"u": u}, {"y": np.zeros(t.size)}, input_delays={"u": delay})
    omega = np.array([0.7, 3.3, 20.0])
    fd = us.fourier_transform(data, omega)
    slope = np.diff(u) / 0.05
    lo, hi = t[:-1] + delay, np.minimum(t[1:] + delay, t[-1])
    keep = lo < t[-1]
    lo, hi, b = lo[keep], hi[keep], slope[keep]
    a = u[:-1][keep] - b * lo  # u(s - tau) = a + b s on [lo, hi]
    for w, got in zip(omega, fd.inputs["u"]):
        def primitive(s, a, b):
            return np.exp(-1j * w * s) * (-(a + b * s) / (1j * w) + b / w ** 2)
        exact = (np.sum(primitive(hi, a, b) - primitive(lo, a, b))
                 + u[0] * (1 - np.exp(-1j * w * delay)) / (1j * w))
        assert abs(got - exact) < 1e-10 * np.sum(np.abs(u)) * 0.05
    # the outputs are not delayed
    assert np.array_equal(fd.outputs["y"], us.fourier_transform(
        us.FlightData(t, {"u": u}, {"y": np.zeros(t.size)}), omega).outputs["y"])


def test_a_cubic_input_hold_with_input_delays_is_refused():
    t = np.arange(0.0, 5.0 + 1e-9, 0.05)
    data = us.FlightData(t, {"u": np.sin(t)}, {"y": np.zeros(t.size)}, input_delays={"u": 0.1})
    with pytest.raises(ValueError, match="input_hold='cubic' cannot delay the inputs exactly"):
        us.fourier_transform(data, [1.0], input_hold="cubic")
