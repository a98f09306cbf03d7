"""Multisines, sweeps and the relative peak factor (``multisine``, ``frequency_sweep``).

References: the relative peak factor in closed form for a sine (1) and a
square wave (1 / sqrt 2) (Morelli 2003: ``(max - min) / (2 sqrt(2)
rms)``); the inputs' orthogonality and their harmonics from numpy's own
FFT of the samples (an independent transform); the instantaneous
frequency of a sweep from its zero crossings (half a period between two)
against the linear and exponential laws in closed form. Schroeder's
phases give relative peak factors of about 1.2 to 1.5 in Morelli (2003)
and Klein & Morelli (2006, Ch. 9): a comparison, not what the code
returns; the optimised phases must do better than Schroeder's on the
same harmonics.
"""

import numpy as np
import pytest

import unsteady_ss as us

T = np.arange(0.0, 20.0, 0.02)  # 1000 samples: one period of 20 s
BAND = (0.5, 10.0)


def test_the_relative_peak_factor_of_a_sine_is_1_and_of_a_square_wave_1_over_sqrt2():
    t = np.arange(0.0, 1.0, 0.01)  # whole periods, the peaks on samples
    assert us.relative_peak_factor(3.0 * np.sin(2 * np.pi * t)) == pytest.approx(1.0, abs=1e-12)
    square = np.where(t < 0.5, 1.0, -1.0)  # max - min = 2, rms = 1
    assert us.relative_peak_factor(square) == pytest.approx(1 / np.sqrt(2), abs=1e-15)
    with pytest.raises(ValueError, match="signal must not be all zero"):
        us.relative_peak_factor(np.zeros(4))


@pytest.mark.parametrize("names", [["u"], ["elevator", "aileron"], ["a", "b", "c"]])
def test_the_inputs_are_orthogonal_on_their_own_harmonics_of_equal_power(names):
    ms = us.multisine(T, names, BAND, 0.1)
    spectra = {k: np.abs(np.fft.rfft(ms.inputs[k])) for k in names}  # bin k: k / 20 s
    bins = {k: np.round(ms.frequencies[k] * 20.0 / (2 * np.pi)).astype(int) for k in names}
    every = np.sort(np.concatenate(list(bins.values())))
    # the harmonics of the band (0.5 rad/s = bin 1.6, 10 rad/s = bin 31.8), dealt in turn
    np.testing.assert_array_equal(every, np.arange(2, 32))
    for i, k in enumerate(names):
        np.testing.assert_array_equal(bins[k], np.arange(2 + i, 32, len(names)))
        power = spectra[k][bins[k]]
        np.testing.assert_allclose(power, power[0], rtol=1e-9)  # equal power
        others = np.delete(spectra[k], bins[k])
        assert np.max(others) < 1e-9 * power[0]
        assert np.max(np.abs(ms.inputs[k])) == pytest.approx(0.1, rel=1e-14)
        for j in names[i + 1:]:  # inner products over the period
            assert abs(ms.inputs[k] @ ms.inputs[j]) < 1e-12 * (ms.inputs[k] @ ms.inputs[k])


@pytest.mark.parametrize("names", [["u"], ["elevator", "aileron"], ["a", "b", "c"]])
def test_optimised_phases_lower_schroeders_relative_peak_factor(names):
    schroeder = us.multisine(T, names, BAND, 1.0, phases="schroeder")
    optimised = us.multisine(T, names, BAND, 1.0)
    for k in names:
        np.testing.assert_array_equal(schroeder.frequencies[k], optimised.frequencies[k])
        rpf = us.relative_peak_factor(optimised.inputs[k])
        assert optimised.relative_peak_factor[k] == rpf
        assert 1.0 < schroeder.relative_peak_factor[k] < 1.5  # Morelli 2003: about 1.2-1.5
        assert 1.0 < rpf < min(schroeder.relative_peak_factor[k], 1.2)


def test_schroeder_phases_are_the_closed_form():
    ms = us.multisine(T, ["u"], BAND, 2.0, phases="schroeder", zero_start=False)
    m = ms.frequencies["u"].size
    np.testing.assert_allclose(ms.phases["u"], -np.pi * np.arange(1, m + 1) ** 2 / m)
    clean = np.cos(np.outer(T, ms.frequencies["u"]) + ms.phases["u"]).sum(axis=1)
    np.testing.assert_allclose(ms.inputs["u"], 2.0 * clean / np.max(np.abs(clean)), atol=1e-14)


@pytest.mark.parametrize("times, band", [(T, BAND), (T[:200], (2.0, np.pi / 0.02))],
                         ids=["low", "to Nyquist"])  # 4 s to Nyquist: 100 harmonics, quick
@pytest.mark.parametrize("phases", ["optimized", "schroeder"])
@pytest.mark.parametrize("names", [["u"], ["elevator", "aileron"], ["a", "b", "c"]])
def test_a_multisine_starts_at_its_sample_nearest_zero_a_circular_shift(names, phases, times,
                                                                        band):
    # Morelli (2003): each input shifted within its period to start near zero. Reference:
    # numpy's roll of the design's samples to their smallest |u| (a whole-sample shift, so
    # the sampled peak factor is the design's even with harmonics up to Nyquist, where a
    # sub-sample shift had doubled it in a review)
    shifted = us.multisine(times, names, band, 0.1, phases=phases)
    designed = us.multisine(times, names, band, 0.1, phases=phases, zero_start=False)
    for k in names:
        u = designed.inputs[k]
        j = int(np.argmin(np.abs(u)))
        np.testing.assert_allclose(shifted.inputs[k], np.roll(u, -j), atol=1e-12)
        assert abs(shifted.inputs[k][0]) == pytest.approx(np.min(np.abs(u)), abs=1e-12)
        np.testing.assert_array_equal(shifted.frequencies[k], designed.frequencies[k])
        assert shifted.relative_peak_factor[k] == pytest.approx(
            designed.relative_peak_factor[k], rel=1e-9)
        clean = np.cos(np.outer(times, shifted.frequencies[k]) + shifted.phases[k]).sum(axis=1)
        np.testing.assert_allclose(shifted.inputs[k], 0.1 * clean / np.max(np.abs(clean)),
                                   atol=1e-12)  # the phases returned make the samples
    with pytest.raises(TypeError, match="zero_start"):
        us.multisine(times, names, band, 0.1, zero_start="yes")


def test_a_multisine_is_a_record_and_amplitudes_may_differ_by_input():
    ms = us.multisine(T, ["a", "b"], BAND, {"a": 0.1, "b": 0.3}, phases="schroeder")
    assert np.max(np.abs(ms.inputs["b"])) == pytest.approx(0.3, rel=1e-14)
    assert us.Multisine.from_dict(ms.to_dict()) == ms


@pytest.mark.parametrize("kwargs, match", [
    (dict(band=(2.0, 2.2)), r"band .* holds 1 harmonic\(s\) .* need at least one per input \(2\)"),
    (dict(band=(1.0, 200.0)), r"band\[1\] must be in"),
    (dict(band=(3.0, 1.0)), r"band\[1\] must be in"),
    (dict(band=(0.0, 1.0)), r"band\[0\] must be > 0"),
    (dict(phases="random"), "phases must be one of"),
    (dict(amplitude={"a": 1.0}), r"amplitude must give every input's peak; missing \['b'\]"),
    (dict(amplitude=-1.0), "amplitude must be > 0"),
    (dict(inputs=["a", "a"]), "inputs"),
])
def test_multisine_refuses_what_it_cannot_design_by_name(kwargs, match):
    arguments = dict(timepts=T, inputs=["a", "b"], band=BAND, amplitude=1.0)
    with pytest.raises(ValueError, match=match):
        us.multisine(**{**arguments, **kwargs})


def test_a_sweep_beyond_the_nyquist_frequency_is_refused_naming_its_band():
    t = np.arange(0.0, 10.0, 0.02)  # Nyquist: pi / 0.02 = 157 rad/s
    with pytest.raises(ValueError, match=r"band\[1\] must be in \(0, 157.08\] \(up to the Nyquist"):
        us.frequency_sweep(t, (1.0, 500.0), 1.0)
    with pytest.raises(ValueError, match=r"band\[0\] must be in"):  # a falling sweep
        us.frequency_sweep(t, (500.0, 1.0), 1.0)
    us.frequency_sweep(t, (1.0, np.pi / 0.02), 1.0)  # up to it is taken


def _crossing_frequencies(t, u):
    """Local frequency [rad/s] at the midpoints of successive zero crossings: pi / spacing."""
    i = np.nonzero(np.sign(u[:-1]) * np.sign(u[1:]) < 0)[0]
    crossings = t[i] - u[i] * (t[i + 1] - t[i]) / (u[i + 1] - u[i])
    return 0.5 * (crossings[1:] + crossings[:-1]), np.pi / np.diff(crossings)


@pytest.mark.parametrize("method, law", [
    ("linear", lambda s, w0, w1, T: w0 + (w1 - w0) * s / T),
    ("logarithmic", lambda s, w0, w1, T: w0 * (w1 / w0) ** (s / T)),
])
def test_a_sweep_runs_its_instantaneous_frequency_law(method, law):
    t = np.arange(5.0, 35.0 + 1e-9, 0.001)  # starts at 5 s: the law runs from the first sample
    u = us.frequency_sweep(t, (1.0, 12.0), 0.05, method=method)
    assert abs(u[0]) < 1e-17 and u[1] > 0 and np.max(np.abs(u)) <= 0.05
    mid, omega = _crossing_frequencies(t, u)
    np.testing.assert_allclose(omega, law(mid - 5.0, 1.0, 12.0, 30.0), rtol=2e-3)


def test_frequency_sweep_refuses_bad_arguments_by_name():
    with pytest.raises(ValueError, match="band must hold two different frequencies"):
        us.frequency_sweep(T, (1.0, 1.0), 1.0)
    with pytest.raises(ValueError, match=r"band must have the shape \(2,\) of two frequencies"):
        us.frequency_sweep(T, (1.0, 2.0, 3.0), 1.0)
    with pytest.raises(ValueError, match="method must be one of"):
        us.frequency_sweep(T, (1.0, 2.0), 1.0, method="cubic")
    with pytest.raises(ValueError, match="timepts must be strictly increasing"):
        us.frequency_sweep(T[::-1], (1.0, 2.0), 1.0)
