"""Low-order equivalent systems (fit_loes) and the short-period Levels (short_period_levels)."""

import control
import matplotlib
import numpy as np
import pytest

import unsteady_ss as us

matplotlib.use("Agg")


def _standard_forms(w, k_q, zeta, omega, inv_t, tau_q, k_n, tau_n):
    """MIL-STD-1797A's short-period forms written out here: q/de and n_z/de at j w."""
    s = 1j * w
    den = s * s + 2.0 * zeta * omega * s + omega * omega
    return (k_q * (s + inv_t) * np.exp(-tau_q * s) / den, k_n * np.exp(-tau_n * s) / den)


TRUTH = dict(k_q=-4.0, zeta=0.45, omega=3.2, inv_t=1.3, tau_q=0.07, k_n=-30.0, tau_n=0.11)


def test_an_exact_low_order_system_with_delay_is_recovered():
    # reference: the closed forms above, sampled on a grid of its own (not the default)
    w = np.geomspace(0.1, 10.0, 33)
    q, nz = _standard_forms(w, **TRUTH)
    frd = control.FrequencyResponseData(np.array([[q], [nz]]), w, inputs=["elevator"],
                                        outputs=["q", "n_z"])
    loes = us.fit_loes(frd, airspeed=60.0)
    got = [loes.gain, loes.damping, loes.frequency, loes.inverse_t_theta2, loes.delay,
           loes.load_factor_gain, loes.load_factor_delay]
    np.testing.assert_allclose(got, list(TRUTH.values()), rtol=1e-7)
    assert loes.success and max(loes.mismatch.values()) < 1e-12
    # the criteria of the truth, by hand: n/alpha = U / (g T_theta2), CAP = omega^2 / (n/alpha)
    n_alpha = 60.0 * 1.3 / 9.80665
    assert loes.n_alpha == pytest.approx(n_alpha, rel=1e-7)
    assert loes.cap == pytest.approx(3.2 ** 2 / n_alpha, rel=1e-6)  # 1.287: Level 1 in A
    assert loes.levels["A"].to_dict() == {"cap": 1, "damping": 1, "delay": 1, "frequency": 1,
                                          "overall": 1}
    assert loes.levels["C"].to_dict() == {"cap": 1, "damping": 1, "delay": 1, "overall": 1}
    # the record's own response is the closed form with the exact delay
    back = loes.frequency_response(w).frdata[:, 0, :]
    np.testing.assert_allclose(back, [q, nz], rtol=1e-6)


def test_a_slow_short_period_is_level_2_in_category_a_by_its_frequency():
    # reference: the closed forms with omega_sp 0.8 rad/s, under Category A's Level 1 floor of
    # 1 rad/s (MIL-STD-1797A 4.2.1.2); 1/T_theta2 0.5 at 60 m/s: n/alpha 3.06 g/rad, CAP 0.209
    w = np.geomspace(0.1, 10.0, 33)
    slow = TRUTH | {"omega": 0.8, "inv_t": 0.5}
    q, nz = _standard_forms(w, **slow)
    frd = control.FrequencyResponseData(np.array([[q], [nz]]), w, inputs=["elevator"],
                                        outputs=["q", "n_z"])
    loes = us.fit_loes(frd, airspeed=60.0)
    assert loes.frequency == pytest.approx(0.8, rel=1e-7)
    assert loes.cap == pytest.approx(0.8 ** 2 * 9.80665 / (60.0 * 0.5), rel=1e-6)
    assert loes.levels["A"] == us.CategoryLevels(cap=2, damping=1, delay=1, frequency=2)
    assert loes.levels["A"].overall == 2
    assert loes.levels["B"].overall == 1 and loes.levels["C"].overall == 1


def test_the_pitch_rate_alone_is_recovered_from_a_model():
    # a transfer function (its delay as a 9th-order Pade would not be exact): the delay-free
    # form from control.tf, and a delay of 0 found
    truth = control.tf([-4.0, -4.0 * 1.3], [1.0, 2 * 0.45 * 3.2, 3.2 ** 2],
                       inputs="elevator", outputs="q")
    loes = us.fit_loes(truth, airspeed=60.0)
    assert loes.outputs == ("q",) and np.isnan(loes.load_factor_gain)
    np.testing.assert_allclose([loes.gain, loes.damping, loes.frequency, loes.inverse_t_theta2],
                               [-4.0, 0.45, 3.2, 1.3], rtol=1e-7)
    assert loes.delay < 1e-8


# Table points typed by hand from MIL-STD-1797A, 4.2.1.2 and its Appendix A (the short-term
# pitch response): (category, value, level). CAP: the CAP-zeta_sp charts of every category, as
# Regan's OpenFlightAnalysis tabulates them (Utilities/HandlingQualities/ShortTermPitch/
# CapCrit.m); Category C's Level 2 floor is 1797A's 0.05 (MIL-F-8785C Fig. 3, as Cook 2013
# tabulates it: 0.096, now Level 2); Level 3 continues Level 2's floor (Category A's
# omega_sp-n/alpha chart, ShortPeriodCrit.m). Damping: 4.2.1.2 = MIL-F-8785C Table IV, as
# SIDPAC's milstd.m (Category A) and the MATLAB Aerospace Blockset's MIL-F-8785C 3.2.2.1.2
# (every category) code it. Delay: 4.2.1.2, SIDPAC's milstd.m (0.10, 0.20, 0.25 s).
# Frequency: Category A's omega_sp floors 1.0 and 0.6 rad/s (milstd.m, ShortPeriodCrit.m).
CAP_POINTS = [("A", 0.28, 1), ("A", 0.2799, 2), ("A", 3.6, 1), ("A", 3.601, 2), ("A", 10.0, 2),
              ("A", 10.01, 3), ("A", 0.16, 2), ("A", 0.1599, 4), ("B", 0.085, 1),
              ("B", 0.0849, 2), ("B", 3.6, 1), ("B", 3.601, 2), ("B", 10.0, 2), ("B", 10.01, 3),
              ("B", 0.038, 2), ("B", 0.0379, 4), ("C", 0.16, 1), ("C", 0.1599, 2),
              ("C", 3.6, 1), ("C", 3.601, 2), ("C", 0.096, 2), ("C", 0.0959, 2), ("C", 0.05, 2),
              ("C", 0.0499, 4), ("C", 10.0, 2), ("C", 20.0, 3)]
DAMPING_POINTS = [("A", 0.35, 1), ("A", 0.3499, 2), ("A", 1.30, 1), ("A", 1.3001, 2),
                  ("A", 2.0, 2), ("A", 2.001, 3), ("A", 0.25, 2), ("A", 0.2499, 3),
                  ("A", 0.15, 3), ("A", 0.1499, 4), ("B", 0.30, 1), ("B", 0.2999, 2),
                  ("B", 2.0, 1), ("B", 2.001, 3), ("B", 0.20, 2), ("B", 0.1999, 3),
                  ("B", 0.15, 3), ("B", 0.1499, 4), ("C", 0.35, 1), ("C", 0.3499, 2),
                  ("C", 1.30, 1), ("C", 1.31, 2), ("C", 2.0, 2), ("C", 2.001, 3),
                  ("C", 0.25, 2), ("C", 0.24, 3), ("C", 0.15, 3), ("C", 0.1499, 4)]
DELAY_POINTS = [(0.0, 1), (0.10, 1), (0.1001, 2), (0.20, 2), (0.2001, 3), (0.25, 3),
                (0.2501, 4)]
FREQUENCY_POINTS = [(1.0, 1), (0.9999, 2), (25.0, 1), (0.6, 2), (0.5999, 3), (0.01, 3)]


@pytest.mark.parametrize("category, cap, level", CAP_POINTS)
def test_cap_levels_at_the_table_points(category, cap, level):
    assert us.short_period_levels(cap, 0.7, 0.05)[category].cap == level


@pytest.mark.parametrize("category, damping, level", DAMPING_POINTS)
def test_damping_levels_at_the_table_points(category, damping, level):
    assert us.short_period_levels(1.0, damping, 0.05)[category].damping == level


@pytest.mark.parametrize("delay, level", DELAY_POINTS)
def test_delay_levels_at_the_table_points(delay, level):
    levels = us.short_period_levels(1.0, 0.7, delay)
    assert all(levels[c].delay == level for c in "ABC")


@pytest.mark.parametrize("frequency, level", FREQUENCY_POINTS)
def test_category_a_frequency_floors_at_the_table_points(frequency, level):
    levels = us.short_period_levels(1.0, 0.7, 0.05, frequency=frequency)
    assert levels["A"].frequency == level and levels["A"].overall == level
    # no floors are checked in B and C (not verified: C's depend on the class)
    assert levels["B"].frequency is None and levels["C"].frequency is None
    assert us.short_period_levels(1.0, 0.7, 0.05)["A"].frequency is None


def test_a_bad_frequency_is_refused_by_name():
    for bad in (0.0, -1.0, np.nan):
        with pytest.raises(ValueError, match="frequency"):
            us.short_period_levels(1.0, 0.7, 0.05, frequency=bad)


def test_the_overall_level_is_the_worst():
    levels = us.short_period_levels(0.2, 0.3, 0.12)["A"]  # CAP 2, damping 2, delay 2
    assert (levels.cap, levels.damping, levels.delay, levels.overall) == (2, 2, 2, 2)
    assert us.short_period_levels(1.0, 0.1, 0.0)["B"].overall == 4
    # the worst of the given ones, a frequency's Level counted when there is one
    assert us.CategoryLevels(cap=1, damping=3, delay=2).overall == 3
    assert us.CategoryLevels(cap=1, damping=1, delay=1, frequency=4).overall == 4


def test_the_quasi_steady_navion_is_its_own_short_period():
    # The paper's Navion has no speed derivatives: its q / elevator is exactly the reduced
    # model's second-order form, no delay. Reference: the eigenvalues of the reduction
    # (handling_qualities, another computation)
    model = us.LongitudinalModel(us.navion(), "quasisteady")
    loes = us.fit_loes(model, outputs=["q"])
    hq = us.handling_qualities(model)
    assert loes.frequency == pytest.approx(hq.frequency, rel=1e-9)
    assert loes.damping == pytest.approx(hq.damping, rel=1e-9)
    assert loes.delay < 1e-9 and loes.mismatch["q"] < 1e-15
    # 1/T_theta2 is the zero of the reduced model's q / elevator
    reduced = us.short_period_model(model.statespace(["q"]))
    assert loes.inverse_t_theta2 == pytest.approx(-control.zeros(reduced)[0].real, rel=1e-9)


def test_unsteady_against_quasi_steady_navion():
    # Numbers of this build (a comparison, not a reference): the lags of the unsteady model
    # raise the equivalent damping and lower the equivalent frequency, both Level 1
    fits = {a: us.fit_loes(us.LongitudinalModel(us.navion(), a))
            for a in ("quasisteady", "unsteady")}
    qs, un = fits["quasisteady"], fits["unsteady"]
    assert (qs.damping, un.damping) == pytest.approx((0.519, 0.567), abs=1e-3)
    assert (qs.frequency, un.frequency) == pytest.approx((6.716, 6.617), abs=1e-3)
    assert (qs.cap, un.cap) == pytest.approx((2.404, 2.308), abs=1e-3)
    assert un.delay < qs.delay < 0.01
    assert all(f.levels[c].overall == 1 for f in fits.values() for c in "ABC")
    assert max(max(f.mismatch.values()) for f in fits.values()) < 4.0


def test_a_fit_that_is_no_equivalent_system_is_not_a_success():
    # Regression (a student's review): the complete Navion's default fit had mismatches
    # of 1672 (q) and 1944 (n_z), and came back success=True, "ftol satisfied", Level 1
    # everywhere. Its phugoid (0.216 rad/s) lies within LOES_BAND, where the forms hold
    # no phugoid. Reference: the short period from the model's eigenvalues (modes()).
    model = us.LongitudinalModel(us.navion("complete"), "quasisteady")
    bad = us.fit_loes(model)
    assert min(bad.mismatch.values()) > us.aircraft.MAX_MISMATCH and not bad.success
    assert bad.message.startswith("no equivalent system: the mismatch of q 1672, n_z 1945")
    assert "omega= above the phugoid" in bad.message
    # above the phugoid the pitch rate is matched, and its frequency is the short period's
    good = us.fit_loes(model, outputs=["q"], omega=np.geomspace(1.0, 10.0, 41))
    assert good.success and good.mismatch["q"] < 1.0
    sp = model.modes()["short period"]
    assert good.frequency == pytest.approx(sp.natural_frequency, rel=0.01)
    assert good.damping == pytest.approx(sp.damping_ratio, rel=0.02)


def test_a_measured_response_needs_its_airspeed_and_enough_points():
    w = np.geomspace(0.1, 10.0, 33)
    frd = control.FrequencyResponseData(_standard_forms(w, **TRUTH)[0], w, inputs="elevator",
                                        outputs="q")
    with pytest.raises(ValueError, match="airspeed"):
        us.fit_loes(frd)
    with pytest.raises(ValueError, match="omega"):
        us.fit_loes(frd, airspeed=60.0, omega=w)
    with pytest.raises(ValueError, match="frequencies in the band"):
        us.fit_loes(control.FrequencyResponseData(frd.frdata[:, :, :5], w[:5], inputs="elevator",
                                                   outputs="q"), airspeed=60.0)
    with pytest.raises(TypeError, match="response"):
        us.fit_loes("q")
    with pytest.raises(ValueError, match="outputs"):
        us.fit_loes(frd, airspeed=60.0, outputs=["n_z"])


def test_more_than_two_outputs_are_refused_though_the_model_has_them():
    # the fit takes q and at most n_z; alpha is an output of the model
    sys = us.LongitudinalModel(us.navion(), "quasisteady").statespace(["q", "n_z", "alpha"])
    with pytest.raises(ValueError, match=r"outputs must be the pitch rate and at most the load "
                                         r"factor; got \['q', 'n_z', 'alpha'\]"):
        us.fit_loes(sys, outputs=["q", "n_z", "alpha"])


@pytest.mark.parametrize("outputs", [["n_z", "q"], ["alpha"], ["alpha", "n_z"], ["q", "alpha"]])
def test_outputs_in_the_wrong_place_are_refused(outputs):
    # Before: fitted silently by position, ["n_z", "q"] giving a 14.2 rad/s "short period"
    # (the model's is 6.3) and ["alpha"] alpha's response as the pitch rate's.
    sys = us.LongitudinalModel(us.navion(), "quasisteady").statespace(["q", "n_z", "alpha"])
    with pytest.raises(ValueError, match=r"outputs are the pitch rate, then the load factor: "
                                         r"'q' and 'n_z' of this response, in that order"):
        us.fit_loes(sys, outputs=outputs)


def test_outputs_of_other_names_are_taken_in_order():
    # A response that names its signals otherwise: the first is the pitch rate, the second
    # the load factor, the same fit as of the same response named q and n_z.
    model = us.LongitudinalModel(us.navion(), "quasisteady")
    sys = model.statespace(["q", "n_z"])
    renamed = control.ss(sys.A, sys.B, sys.C, sys.D, inputs=sys.input_labels,
                         outputs=["pitch_rate", "load_factor"], states=sys.state_labels)
    airspeed = model.aircraft.condition.airspeed
    own = us.fit_loes(sys)
    other = us.fit_loes(renamed, outputs=["pitch_rate", "load_factor"], airspeed=airspeed)
    assert other.frequency == pytest.approx(own.frequency, rel=1e-12)
    assert other.cap == pytest.approx(own.cap, rel=1e-12)


def test_the_plot_draws_both_responses_with_units():
    import matplotlib.pyplot as plt
    model = us.LongitudinalModel(us.navion(), "unsteady")
    loes = us.fit_loes(model)
    cplt = us.plot_loes(loes, model)
    gids = {line.get_gid() for line in cplt.lines[0, 0]}
    assert {"response:q", "loes:q", "response:n_z", "loes:n_z", "band"} <= gids
    assert cplt.axes[1, 0].get_xlabel() == "frequency [rad/s]"
    # the drawn equivalent system is the record's response
    drawn = next(line for line in cplt.lines[0, 0] if line.get_gid() == "loes:q")
    w = drawn.get_xdata()
    np.testing.assert_allclose(drawn.get_ydata(), 20 * np.log10(np.abs(
        loes.frequency_response(w).frdata[0, 0])))
    plt.close(cplt.figure)


def test_the_plot_of_a_measured_response_draws_it_at_its_own_frequencies():
    # a FrequencyResponseData is drawn as measured (its own omega, its rows by name, here in
    # the other order): the reference is the closed form the data were sampled from
    import matplotlib.pyplot as plt
    w = np.geomspace(0.1, 10.0, 33)
    q, nz = _standard_forms(w, **TRUTH)
    frd = control.FrequencyResponseData(np.array([[nz], [q]]), w, inputs=["elevator"],
                                        outputs=["n_z", "q"])
    loes = us.fit_loes(frd, airspeed=60.0)
    cplt = us.plot_loes(loes, frd)
    for name, exact in (("q", q), ("n_z", nz)):
        drawn = next(line for line in cplt.lines[0, 0] if line.get_gid() == f"response:{name}")
        np.testing.assert_array_equal(drawn.get_xdata(), w)
        np.testing.assert_allclose(drawn.get_ydata(), 20 * np.log10(np.abs(exact)),
                                   rtol=1e-12)
    plt.close(cplt.figure)


def test_the_levels_are_a_record_with_a_table():
    # the record, its JSON and its table hold the Levels that short_period_levels computed
    # (category A's floor of 1 rad/s: Level 2 at 0.8 rad/s, MIL-STD-1797A 4.2.1.2)
    levels = us.short_period_levels(0.3, 0.7, 0.05, frequency=0.8)
    assert [levels[c].overall for c in "ABC"] == [2, 1, 1]
    assert us.ShortPeriodLevels.from_dict(levels.to_dict()) == levels
    assert levels.to_dict()["B"] == {"cap": 1, "damping": 1, "delay": 1, "overall": 1}
    frame = levels.to_pandas()
    assert list(frame.index) == ["A", "B", "C"]
    assert list(frame.columns) == ["cap", "damping", "delay", "frequency", "overall"]
    assert frame.loc["A", "frequency"] == 2 and frame["frequency"].isna().tolist() == [
        False, True, True]
    with pytest.raises(KeyError, match="the categories are"):
        levels["D"]


def test_a_damaged_levels_document_is_refused():
    # overall is derived: a file whose overall is not the worst Level is refused on reading,
    # as is a Level out of 1..4
    data = us.short_period_levels(1.0, 0.3, 0.15).to_dict()
    data["A"]["overall"] = 1  # the worst of cap 1, damping 2, delay 2 is 2
    with pytest.raises(ValueError, match="overall"):
        us.ShortPeriodLevels.from_dict(data)
    with pytest.raises(ValueError, match="damping must be <= 4"):
        us.CategoryLevels(cap=1, damping=5, delay=1)
