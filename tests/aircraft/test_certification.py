"""The gust rules of CS-25 / 14 CFR 25.341(a) and CS-23 / 14 CFR 23.333(c), 23.341, and the sweep.

References, each said in its test:

* the regulations' formulas at tabulated points, computed here by hand in
  the rules' own units (feet, ft/s): 14 CFR 25.341(a)(4)-(6) (U_ref 56 /
  44 / 20.86 ft/s EAS at 0 / 15 000 / 60 000 ft, F_gz = 1 - Z_mo/250 000 ft,
  F_gm = sqrt(R2 tan(pi R1/4)), U_ds = U_ref F_g (H/350)^(1/6)) and
  14 CFR 23.333(c)(1) (U_de 50 / 25 ft/s at V_C / V_D to 20 000 ft, linear
  to 25 / 12.5 ft/s at 50 000 ft);
* the standard atmosphere's tabulated density at 5000 ft (USSA 1976:
  1.0555 kg/m^3) for EAS -> TAS;
* the closed-form response of a first-order lag to the 1 - cos gust;
* a second-order system's response by numerical convolution (scipy quad of
  its impulse response against the gust) and its critical H by a scalar
  search over that;
* Pratt's K_g against the calculation it was fitted to: a 2-D wing free to
  plunge in the 25-chord gust, Kussner and Wagner by Duhamel sums.
"""

import math

import control
import matplotlib
import numpy as np
import pytest
from scipy import integrate, optimize

import unsteady_ss as us

matplotlib.use("Agg")

FT = 0.3048
AC = us.navion()
QS = us.LongitudinalModel(AC, "quasisteady")


def test_reference_gust_velocity_at_the_rules_points_and_between():
    # 25.341(a)(5)(i): 56, 44, 20.86 ft/s EAS at 0, 15 000, 60 000 ft, linear between
    table = {0: 56.0, 15000: 44.0, 60000: 20.86, 7500: 50.0, 37500: (44.0 + 20.86) / 2}
    for h_ft, u_ft in table.items():
        assert us.reference_gust_velocity(h_ft * FT) == pytest.approx(u_ft * FT, rel=1e-12)
        # 25.341(a)(5)(ii): half at V_D
        assert us.reference_gust_velocity(h_ft * FT, "V_D") == pytest.approx(u_ft * FT / 2,
                                                                             rel=1e-12)
    with pytest.raises(ValueError, match="altitude must be in"):
        us.reference_gust_velocity(60001 * FT)
    with pytest.raises(ValueError, match="speed"):
        us.reference_gust_velocity(0.0, "V_B")


def test_flight_profile_factor_by_hand_in_feet():
    # 25.341(a)(6) in feet: Z_mo = 41 000 ft, R1 = 0.8, R2 = 0.7
    f_gz = 1 - 41000 / 250000
    f_gm = math.sqrt(0.7 * math.tan(math.pi * 0.8 / 4))
    sea = 0.5 * (f_gz + f_gm)
    zmo = 41000 * FT
    assert us.flight_profile_factor(zmo, 0.8, 0.7) == pytest.approx(sea, rel=1e-13)
    # CS 25.341(a)(6) writes F_gz = 1 - Z_mo / 76 200 m: the same
    assert 1 - zmo / 76200.0 == pytest.approx(f_gz, rel=1e-13)
    # linear from the sea-level value to 1 at Z_mo
    assert us.flight_profile_factor(zmo, 0.8, 0.7, altitude=zmo / 4) == pytest.approx(
        sea + 0.25 * (1 - sea), rel=1e-13)
    assert us.flight_profile_factor(zmo, 0.8, 0.7, altitude=zmo) == pytest.approx(1.0)
    # R1 = R2 = 1 (no fuel carried): F_gm = sqrt(tan(pi/4)) = 1
    assert us.flight_profile_factor(zmo, 1.0, 1.0) == pytest.approx(0.5 * (f_gz + 1.0))
    for kwargs, name in (({"zmo": 76200.0}, "zmo"), ({"r1": 0.0}, "r1"), ({"r2": 1.2}, "r2"),
                         ({"altitude": zmo + 1.0}, "altitude")):
        args = {"zmo": zmo, "r1": 0.8, "r2": 0.7, **kwargs}
        with pytest.raises(ValueError, match=name):
            us.flight_profile_factor(args.pop("zmo"), args.pop("r1"), args.pop("r2"), **args)


def test_design_gust_velocity_by_hand():
    # 25.341(a)(4): U_ds = U_ref F_g (H/350)^(1/6), in ft/s, here at 15 000 ft
    for h_ft in (30.0, 100.0, 350.0):
        by_hand = 44.0 * 0.9 * (h_ft / 350.0) ** (1 / 6)
        assert us.design_gust_velocity(15000 * FT, h_ft * FT, flight_profile_factor=0.9) == \
            pytest.approx(by_hand * FT, rel=1e-12)
    # H = 350 ft: U_ds = U_ref F_g exactly; H = 30 ft: 0.66 of it
    assert us.design_gust_velocity(0.0, 350 * FT) == pytest.approx(56.0 * FT, rel=1e-14)
    assert us.design_gust_velocity(0.0, 30 * FT) / (56.0 * FT) == pytest.approx(
        (30 / 350) ** (1 / 6), rel=1e-13)
    with pytest.raises(ValueError, match="gust_gradient"):
        us.design_gust_velocity(0.0, 29 * FT)
    with pytest.raises(ValueError, match="flight_profile_factor"):
        us.design_gust_velocity(0.0, 100 * FT, flight_profile_factor=1.1)


def test_true_airspeed_against_the_tabulated_density():
    # USSA 1976 at 5000 ft (1524 m): rho = 1.0555 kg/m^3 (5 digits)
    assert us.true_airspeed(15.24, 1524.0) == pytest.approx(15.24 * math.sqrt(1.225 / 1.0555),
                                                            rel=1e-4)
    assert us.true_airspeed(-3.0, 0.0) == -3.0


def _first_order(a):
    """y' = -a y + a w: a lag of unit gain, input w_gust."""
    return control.ss([[-a]], [[a]], [[1.0]], [[0.0]], inputs=["w_gust"], outputs=["y"])


def _first_order_peak(a, amplitude, duration):
    """Largest y of the lag for the 1 - cos gust, by its closed form.

    During the gust, with Omega = 2 pi / T:
    y = U/2 [1 - e^-at - a (a cos Wt + W sin Wt - a e^-at) / (a^2 + W^2)];
    after it y only decays, so the peak lies in [0, T] (densely sampled).
    """
    t = np.linspace(0.0, duration, 200001)
    w = 2 * np.pi / duration
    y = 0.5 * amplitude * (1 - np.exp(-a * t) - a * (a * np.cos(w * t) + w * np.sin(w * t)
                                                    - a * np.exp(-a * t)) / (a**2 + w**2))
    return y.max()


def test_sweep_of_a_lag_against_its_closed_form():
    a, airspeed, altitude = 4.0, 100.0, 3000.0
    sweep = us.tuned_gust_sweep(_first_order(a), altitude, airspeed,
                                flight_profile_factor=0.85)
    to_true = math.sqrt(1.225 / us.isa_density(altitude))
    u_ref = (56.0 + (44.0 - 56.0) * (altitude / FT) / 15000.0) * FT  # linear to 15 000 ft
    for h, peak in zip(sweep.gust_gradients, sweep.maxima["y"]):
        u_ds = u_ref * 0.85 * (h / (350 * FT)) ** (1 / 6)
        # the first-order hold of 100 samples over the shortest gust: 1e-4 (DISCRETE_GUST_SAMPLES)
        assert peak == pytest.approx(_first_order_peak(a, u_ds * to_true, 2 * h / airspeed),
                                     rel=1.5e-4)
    # the lag's peak grows with H (closer to the quasi-static U_ds): critical at 350 ft
    assert sweep.critical_gradients["y"] == pytest.approx(350 * FT, abs=2e-3)
    assert sweep.peaks["y"] == pytest.approx(sweep.maxima["y"][-1], rel=1e-6)
    assert sweep.minima["y"].max() <= 1e-12 and not sweep.truncated["y"]
    np.testing.assert_allclose(sweep.gust_gradients, np.arange(30, 351, 10) * FT, rtol=1e-14)


def _second_order_peak(omega, zeta, amplitude, duration):
    """max_t |y| of y'' + 2 zeta omega y' + omega^2 y = omega^2 w by quad convolution."""
    wd = omega * math.sqrt(1 - zeta**2)

    def impulse(t):
        return omega**2 / wd * math.exp(-zeta * omega * t) * math.sin(wd * t)

    def gust(t):
        return 0.5 * amplitude * (1 - math.cos(2 * math.pi * t / duration))

    def y(t):
        return integrate.quad(lambda s: impulse(t - s) * gust(s), 0.0, min(t, duration),
                              epsabs=1e-11, epsrel=1e-9, limit=200)[0]

    grid = np.linspace(0.0, duration + 3 * 2 * math.pi / omega, 161)
    values = np.abs([y(t) for t in grid])
    i = int(np.argmax(values))
    best = optimize.minimize_scalar(lambda t: -abs(y(t)), bounds=(grid[max(i - 1, 0)],
                                    grid[min(i + 1, grid.size - 1)]), method="bounded",
                                    options={"xatol": 1e-9})
    return max(-best.fun, values[i])


def test_critical_gradient_of_a_second_order_system_against_quad_convolution():
    omega, zeta, airspeed = 2 * math.pi, 0.15, 100.0
    sweep = us.tuned_gust_sweep(_oscillator(omega, zeta), 0.0, airspeed)  # sea level: U_ref = 56 ft/s, TAS = EAS

    def reference(h):
        u_ds = 56.0 * FT * (h / (350 * FT)) ** (1 / 6)
        return _second_order_peak(omega, zeta, u_ds, 2 * h / airspeed)

    best = optimize.minimize_scalar(lambda h: -reference(h), bounds=(30 * FT, 350 * FT),
                                    method="bounded", options={"xatol": 1e-4})
    h_ref = float(best.x)
    assert 50 * FT < h_ref < 300 * FT  # a tuned gust inside the range (215 ft), not at its ends
    assert sweep.critical_gradients["y"] == pytest.approx(h_ref, rel=1e-3)
    assert sweep.peaks["y"] == pytest.approx(-best.fun, rel=2e-4)
    # the grid's peaks, both signs, against the convolution at two gradients
    for i in (0, 20):
        assert sweep.envelope["y"][i] == pytest.approx(reference(sweep.gust_gradients[i]),
                                                       rel=2e-4)
    # the envelope is a frozen field of the record: the larger of the up and down gusts' peaks
    # (C5), read-only, and read back from its JSON (where it is checked against the peaks)
    np.testing.assert_array_equal(sweep.envelope["y"],
                                  np.maximum(sweep.maxima["y"], -sweep.minima["y"]))
    with pytest.raises(ValueError, match="read-only"):
        sweep.envelope["y"][0] = 0.0
    with pytest.raises(TypeError, match="read-only"):
        sweep.envelope["z"] = sweep.envelope["y"]
    assert type(sweep).from_dict(sweep.to_dict()) == sweep
    # the stored time response is the one at the critical H, from rest
    t, y = sweep.time, sweep.responses["y"]
    assert y[0] == 0.0 and np.max(np.abs(y)) == sweep.peaks["y"]
    duration = 2 * sweep.critical_gradients["y"] / airspeed
    assert np.count_nonzero(sweep.gusts["y"]) == pytest.approx(duration / (t[1] - t[0]), abs=2)


def test_sweep_of_a_model_takes_its_altitude_and_refuses_another():
    sweep = us.tuned_gust_sweep(QS, outputs=["n_z", "q"], gust_gradients=[30 * FT, 100 * FT])
    assert sweep.altitude == AC.condition.altitude and sweep.airspeed == AC.condition.airspeed
    # the model's own response to the gust at the critical H (second path)
    h = sweep.critical_gradients["n_z"]
    u_ds = us.design_gust_velocity(sweep.altitude, h)
    direct = us.discrete_gust_response(QS, sweep.time, us.true_airspeed(u_ds, sweep.altitude),
                                       2 * h, outputs=["n_z"])
    np.testing.assert_allclose(sweep.responses["n_z"], direct.outputs["n_z"], rtol=1e-12)
    frame = sweep.to_pandas()
    assert list(frame.index) == ["n_z", "q"]
    assert frame.loc["n_z", "critical_gradient_ft"] == pytest.approx(h / FT)
    assert frame.loc["n_z", "design_velocity"] == pytest.approx(u_ds)
    table = sweep.to_pandas("sweep")
    assert table.index.name == "gust_gradient" and len(table) == 2
    with pytest.raises(ValueError, match="altitude must be the model's own"):
        us.tuned_gust_sweep(QS, 3000.0)
    with pytest.raises(ValueError, match="altitude must be given"):
        us.tuned_gust_sweep(QS.statespace(gust=True))
    with pytest.raises(ValueError, match="gust_gradients must lie"):
        us.tuned_gust_sweep(QS, gust_gradients=[5.0, 50.0])
    with pytest.raises(ValueError, match="table"):
        sweep.to_pandas("peaks")


def _oscillator(omega, zeta):
    """y'' + 2 zeta omega y' + omega^2 y = omega^2 w, input w_gust."""
    return control.ss([[0.0, 1.0], [-omega**2, -2 * zeta * omega]], [[0.0], [omega**2]],
                      [[1.0, 0.0]], [[0.0]], inputs=["w_gust"], outputs=["y"])


def test_a_response_still_growing_at_the_end_is_flagged():
    # a mode of period 63 s (a phugoid) keeps rising for about 16 s after a 0.6 s gust;
    # the default window is 1.2 s: its peak is not reached. One of period 0.3 s is.
    slow = us.tuned_gust_sweep(_oscillator(0.1, 0.1), 0.0, 100.0, gust_gradients=[100 * FT])
    fast = us.tuned_gust_sweep(_oscillator(20.0, 0.5), 0.0, 100.0, gust_gradients=[100 * FT])
    assert slow.truncated["y"] and not fast.truncated["y"]
    assert np.argmax(slow.responses["y"]) == slow.time.size - 1


def test_plot_of_the_sweep_draws_the_records_numbers():
    sweep = us.tuned_gust_sweep(QS, outputs=["n_z", "q"], gust_gradients=[30 * FT, 60 * FT,
                                                                          100 * FT])
    cplt = us.plot_tuned_gust_sweep(sweep)
    curve, mark = cplt.lines[0, 0]
    np.testing.assert_array_equal(curve.get_xdata(), sweep.gust_gradients)
    np.testing.assert_array_equal(curve.get_ydata(), sweep.envelope["n_z"])
    assert mark.get_xdata()[0] == sweep.critical_gradients["n_z"]
    assert cplt.axes[1, 0].get_ylabel() == "peak |q| [rad/s]"
    assert cplt.axes[1, 0].get_xlabel() == "gust gradient H [m]"
    assert "25.341" in cplt.axes[0, 0].get_title()
    matplotlib.pyplot.close(cplt.figure)
    with pytest.raises(ValueError, match="ax must hold 1 Axes"):
        us.plot_tuned_gust_sweep(sweep, ax=cplt.axes.ravel(), outputs=["q"])
    with pytest.raises(ValueError, match="outputs"):
        us.plot_tuned_gust_sweep(sweep, outputs=["alpha"])


# --- CS-23 / 14 CFR 23.333(c), 23.341 ---


def test_derived_gust_velocity_at_the_rules_points():
    # 23.333(c)(1)(i)-(ii) in ft/s: 50 (V_C) and 25 (V_D) to 20 000 ft, linear to 25 / 12.5
    for h_ft, (u_c, u_d) in {0: (50, 25), 20000: (50, 25), 35000: (37.5, 18.75),
                             50000: (25, 12.5)}.items():
        assert us.derived_gust_velocity(h_ft * FT) == pytest.approx(u_c * FT, rel=1e-12)
        assert us.derived_gust_velocity(h_ft * FT, "V_D") == pytest.approx(u_d * FT, rel=1e-12)
    with pytest.raises(ValueError, match="altitude"):
        us.derived_gust_velocity(50001 * FT)


def test_part23_defaults_follow_the_conditions_altitude_and_speed():
    high = AC.at_altitude(35000 * FT, AC.condition.airspeed)
    gust = us.part23_discrete_gust(high)
    assert gust.equivalent_amplitude == pytest.approx(37.5 * FT, rel=1e-12)
    assert gust.amplitude == pytest.approx(37.5 * FT * math.sqrt(1.225 / high.condition.density))
    # Pratt's Delta n is linear in U_de: half at V_D
    assert us.pratt_load_factor(AC, speed="V_D").load_factor == pytest.approx(
        us.pratt_load_factor(AC).load_factor / 2, rel=1e-13)
    # a condition without altitude: below 20 000 ft by its density takes 50 ft/s, else refused
    dense = AC.at(AC.condition.replace(density=1.0))
    assert us.part23_discrete_gust(dense).equivalent_amplitude == 50 * FT
    with pytest.raises(ValueError, match="gust_velocity must be given"):
        us.part23_discrete_gust(AC.at(AC.condition.replace(density=0.3)))


def test_pratts_alleviation_factor_is_the_closed_form():
    # K_g = 0.88 mu / (5.3 + mu), mu = 2 (W/S) / (rho c a g), by hand in SI
    f, c = AC.airframe, AC.condition
    slope = us.airplane_lift_slope(AC)
    mu = 2 * (f.mass * c.gravity / f.wing_area) / (c.density * f.wing_area / f.wing_span
                                                    * slope * c.gravity)
    pratt = us.pratt_load_factor(AC)
    assert pratt.mass_ratio == pytest.approx(mu, rel=1e-13)
    assert pratt.alleviation_factor == pytest.approx(0.88 * mu / (5.3 + mu), rel=1e-13)


def test_part23_gust_loads_beside_the_models_own_response():
    loads = us.part23_gust_loads(QS)
    pratt = us.pratt_load_factor(AC)
    assert loads.pratt_load_factor == pratt.load_factor
    assert loads.alleviation_factor == pratt.alleviation_factor
    # second path: the 25 C gust of 50 ft/s EAS at 5000 ft through the model
    length = 25 * AC.airframe.wing_area / AC.airframe.wing_span
    amplitude = us.true_airspeed(50 * FT, 1524.0)
    t = np.arange(201) * (length / AC.condition.airspeed / 100)
    direct = us.discrete_gust_response(QS, t, amplitude, length, outputs=["n_z"])
    assert loads.gust_length == pytest.approx(length, rel=1e-14)
    assert loads.dynamic_load_factor == pytest.approx(direct.peaks["n_z"], rel=1e-12)
    assert loads.ratio == pytest.approx(direct.peaks["n_z"] / pratt.load_factor, rel=1e-12)
    assert loads.peak_time < length / AC.condition.airspeed  # the peak comes within the gust
    with pytest.raises(TypeError, match="model"):
        us.part23_gust_loads(AC)
    with pytest.raises(ValueError, match="timepts"):
        us.part23_gust_loads(QS, timepts=np.linspace(0.0, 2.0, 5))


def _plunge_alleviation(mu, ds=0.05, gust=50.0, end=120.0):
    """K_g of a 2-D wing free to plunge in the 25-chord 1 - cos gust, by Duhamel sums.

    Pratt & Walker's derivation (NACA Report 1206): in half-chords s, the
    gust angle a_g = (1 - cos(2 pi s / 50)) / 2 (per U/V), the lift over
    the sharp-edged gust's K(s) = sum psi(s - s') da_g(s') - sum phi(s - s')
    da_z(s') (Kussner psi, Wagner phi), the plunge da_z/ds = K / (2 mu_g);
    K_g = max K. Explicit, increments at mid-steps (converged to 5e-4 at
    this step).
    """
    s = np.arange(0.0, end + ds / 2, ds)
    n = s.size
    d_gust = np.diff(np.where(s <= gust, 0.5 * (1 - np.cos(2 * np.pi * s / gust)), 0.0))
    lags = np.arange(n) * ds + ds / 2
    psi, phi = us.kussner(lags), us.wagner(lags)
    d_plunge, k = np.zeros(n - 1), np.zeros(n)
    for i in range(1, n - 1):
        back = i - 1 - np.arange(i)
        k[i] = psi[back] @ d_gust[:i] - phi[back] @ d_plunge[:i]
        d_plunge[i] = k[i] / (2 * mu) * ds
    return k.max()


def test_pratts_alleviation_factor_against_a_plunging_2d_wing():
    # the formula is the fit of this calculation: within 1 % from mu_g = 5 to 200
    for mu in (5.0, 30.0, 200.0):
        assert 0.88 * mu / (5.3 + mu) == pytest.approx(_plunge_alleviation(mu), rel=1e-2)
    pratt = us.pratt_load_factor(AC)  # the Navion, mu_g = 17.2
    assert pratt.alleviation_factor == pytest.approx(_plunge_alleviation(pratt.mass_ratio),
                                                     rel=5e-3)


def test_a_sweep_on_times_of_its_own_is_simulated_on_them():
    # the caller's grid, finer than the default, is the one simulated: the lag's peak
    # matches the closed form to the first-order hold of its own step
    a, airspeed, altitude, h = 4.0, 100.0, 3000.0, 100 * FT
    timepts = np.linspace(0.0, 3.0, 6001)  # 0.5 ms, against the default's 6 ms
    sweep = us.tuned_gust_sweep(_first_order(a), altitude, airspeed, gust_gradients=[h],
                                timepts=timepts)
    assert np.array_equal(sweep.time, timepts)
    u_ds = sweep.design_velocities[0] * math.sqrt(1.225 / us.isa_density(altitude))
    assert sweep.maxima["y"][0] == pytest.approx(
        _first_order_peak(a, u_ds, 2 * h / airspeed), rel=2e-6)
    with pytest.raises(ValueError, match="timepts must start at 0"):
        us.tuned_gust_sweep(_first_order(a), altitude, airspeed, timepts=timepts + 0.1)
