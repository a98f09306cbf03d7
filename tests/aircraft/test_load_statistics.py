"""The exceedance curve and the equal-probability ellipse against independent computations.

References: Eq. E1 evaluated by hand in the test (14 CFR 25 Appendix G's
form, Hoblit 1988 ch. 4); the ellipse against the quadratic form of a
bivariate Gaussian, ``d^T S^-1 d = U_sigma^2`` with ``S`` the covariance
of the loads per unit gust intensity, and against a Monte-Carlo of
correlated Gaussian loads (the share of samples inside the ellipse is
``1 - exp(-1/2)`` for the one-sigma ellipse).
"""

import functools
import math

import control
import numpy as np
import pytest

import unsteady_ss as us


@functools.lru_cache(maxsize=None)
def loads():
    model = us.LongitudinalModel(us.navion(), "quasisteady")
    return us.continuous_turbulence_loads(model, outputs=["n_z", "q", "alpha"],
                                          steady={"n_z": 1.0})


def test_exceedance_curve_by_hand():
    rec = loads()
    a_bar, n0 = rec.a_bar["q"], rec.n0["q"]
    levels = np.array([-0.3, 0.0, 0.05, 0.2])
    curve = us.exceedance_curve(rec, "q", levels, p1=0.8, b1=2.5, p2=2e-3, b2=7.0, steady=0.01)
    for y, n in zip(levels, curve.per_second, strict=True):
        d = abs(y - 0.01) / a_bar
        assert n == pytest.approx(n0 * (0.8 * math.exp(-d / 2.5) + 2e-3 * math.exp(-d / 7.0)),
                                  rel=1e-14)
    assert curve.output == "q" and np.all(curve.levels == levels)


def test_exceedance_curve_is_centred_on_the_steady_load_the_loads_were_computed_with():
    # Regression: the default y_1g was 0 whatever the loads' steady={"n_z": 1.0} (the
    # limit loads and the ellipse centred at 1 g, the exceedances of 2 g at 0 g: 40
    # times too few for the unsteady Navion's n_z). Reference: Eq. E1 by hand at y_1g = 1.
    model = us.LongitudinalModel(us.navion(), "unsteady")
    rec = us.continuous_turbulence_loads(model, outputs=["n_z"], steady={"n_z": 1.0})
    assert dict(rec.steady) == {"n_z": 1.0}
    with pytest.warns(UserWarning, match=r"'n_z': 97% of its N0's second moment comes from above"):
        curve = us.exceedance_curve(rec, "n_z", [2.0, 0.5], p1=1.0, b1=2.0, p2=0.01, b2=5.0)
    for y, n in zip([2.0, 0.5], curve.per_second, strict=True):
        d = abs(y - 1.0) / rec.a_bar["n_z"]
        assert n == pytest.approx(rec.n0["n_z"] * (math.exp(-d / 2.0) + 0.01 * math.exp(-d / 5.0)),
                                  rel=1e-14)
    # a steady given here wins; loads computed without one record 0
    with pytest.warns(UserWarning, match="above the model's band"):
        at_zero = us.exceedance_curve(rec, "n_z", [2.0], p1=1.0, b1=2.0, p2=0.01, b2=5.0,
                                      steady=0.0)
    assert at_zero.per_second[0] < curve.per_second[0] / 30
    assert dict(us.continuous_turbulence_loads(model, outputs=["n_z"]).steady) == {"n_z": 0.0}


def test_exceedance_curve_refuses_an_infinite_n0_and_bad_arguments():
    rec = loads()
    with pytest.raises(ValueError, match="n_z.*feedthrough"):
        us.exceedance_curve(rec, "n_z", [1.0], p1=1.0, b1=1.0, p2=0.0, b2=1.0)
    with pytest.raises(ValueError, match="output"):
        us.exceedance_curve(rec, "u", [1.0], p1=1.0, b1=1.0, p2=0.0, b2=1.0)
    with pytest.raises(ValueError, match="p1"):
        us.exceedance_curve(rec, "q", [1.0], p1=1.5, b1=1.0, p2=0.0, b2=1.0)
    with pytest.raises(ValueError, match="b2"):
        us.exceedance_curve(rec, "q", [1.0], p1=1.0, b1=1.0, p2=0.0, b2=0.0)
    with pytest.raises(TypeError, match="loads"):
        us.exceedance_curve({"q": 1.0}, "q", [1.0], p1=1.0, b1=1.0, p2=0.0, b2=1.0)


def test_ellipse_is_the_quadratic_form_of_the_loads_covariance():
    rec = loads()
    ellipse = us.load_ellipse(rec, "n_z", "q")
    i, j = rec.outputs.index("n_z"), rec.outputs.index("q")
    rho = np.asarray(rec.correlation)[i, j]
    a1, a2 = rec.a_bar["n_z"], rec.a_bar["q"]
    cov = np.array([[a1**2, rho * a1 * a2], [rho * a1 * a2, a2**2]])
    d = np.stack([ellipse.first - 1.0, ellipse.second - 0.0])
    form = np.einsum("ik,ij,jk->k", d, np.linalg.inv(cov), d)
    np.testing.assert_allclose(form, rec.u_sigma**2, rtol=1e-10)
    # its extremes in each load are the limit loads (Eq. C4), where the other load
    # takes its correlated value rho U_sigma A-bar
    low, high = rec.limit_loads["n_z"]
    k = int(np.argmax(ellipse.first))
    assert ellipse.first[k] == pytest.approx(high, rel=1e-12)
    assert ellipse.second[k] == pytest.approx(rho * rec.u_sigma * a2, rel=1e-12)
    assert ellipse.second.max() == pytest.approx(rec.limit_loads["q"][1], rel=1e-3)
    assert ellipse.correlation == pytest.approx(rho)


def test_ellipse_holds_the_one_sigma_share_of_gaussian_loads():
    rec = loads()
    ellipse = us.load_ellipse(rec, "q", "alpha", points=721)
    i, j = rec.outputs.index("q"), rec.outputs.index("alpha")
    rho = np.asarray(rec.correlation)[i, j]
    s1, s2 = rec.u_sigma * rec.a_bar["q"], rec.u_sigma * rec.a_bar["alpha"]
    rng = np.random.default_rng(4)
    z = rng.standard_normal((2, 2000))
    x = s1 * z[0]
    y = s2 * (rho * z[0] + math.sqrt(1 - rho**2) * z[1])
    # inside the polygon of the ellipse's points (a winding-number test written here)
    poly = np.stack([ellipse.first, ellipse.second], axis=1)
    angles = np.arctan2(poly[None, :, 1] - y[:, None], poly[None, :, 0] - x[:, None])
    winding = np.abs(np.round(np.sum(np.diff(np.unwrap(angles, axis=1), axis=1), axis=1)
                              / (2 * np.pi)))
    share = np.mean(winding > 0.5)
    # 2000 samples: binomial spread 0.011 about 1 - exp(-1/2) = 0.3935
    assert share == pytest.approx(1 - math.exp(-0.5), abs=0.04)


def test_ellipse_needs_u_sigma_and_two_outputs():
    model = us.LongitudinalModel(us.navion(), "quasisteady")
    sys = model.statespace(["n_z", "q"], gust=True)
    bare = us.continuous_turbulence_loads(sys, outputs=["n_z", "q"])  # no altitude
    with pytest.raises(ValueError, match="U_sigma"):
        us.load_ellipse(bare, "n_z", "q")
    with pytest.raises(ValueError, match="first, second"):
        us.load_ellipse(loads(), "q", "q")
    with pytest.raises(ValueError, match="points"):
        us.load_ellipse(loads(), "n_z", "q", points=3)


def _von_karman(omega, L, U):
    # one-sided vertical von Karman PSD per unit sigma^2 (MIL-F-8785C, written out here)
    x = 1.339 * L * omega / U
    return (L / (np.pi * U)) * (1 + 8 / 3 * x**2) / (1 + x**2) ** (11 / 6)


@pytest.mark.parametrize("aerodynamics", ["unsteady", "quasisteady"])
def test_the_band_share_of_n0_against_an_independent_quadrature(aerodynamics):
    # Reference: m_2 = int w^2 |H|^2 Phi dw below and above k = 0.5 (w = 0.5 * 2U/c), |H|
    # from python-control's evaluation of the gust model, Phi written out above, QUADPACK.
    from scipy import integrate

    ac = us.navion()
    model = us.LongitudinalModel(ac, aerodynamics)
    rec = us.continuous_turbulence_loads(model, outputs=["q", "alpha"])
    sys = model.statespace(gust=True)
    U, c, L = ac.condition.airspeed, ac.airframe.wing_chord, rec.length_scale
    edge = 0.5 * 2 * U / c
    col = sys.input_labels.index("w_gust")
    for out in ("q", "alpha"):
        row = sys.output_labels.index(out)

        def g(w, row=row):
            return w**2 * abs(np.asarray(sys(1j * w))[row, col]) ** 2 * _von_karman(w, L, U)

        below = integrate.quad(g, 0, edge, limit=400)[0]
        above = integrate.quad(g, edge, np.inf, limit=400)[0]
        # measured: within 2.1e-6 (the reference's quadrature of the unsteady alpha's tail)
        assert rec.n0_band_share[out] == pytest.approx(above / (below + above), abs=1e-5)
    # measured: the quasi-steady q 0.39, alpha 0.05 (no warning); the unsteady q 0.69
    if aerodynamics == "quasisteady":
        us.exceedance_curve(rec, "q", [0.1], p1=1.0, b1=2.0, p2=0.0, b2=5.0)
    else:
        with pytest.warns(UserWarning, match="'q': 69% of its N0's second moment"):
            us.exceedance_curve(rec, "q", [0.1], p1=1.0, b1=2.0, p2=0.0, b2=5.0)


def test_a_state_space_of_ones_own_has_no_band_and_no_warning():
    ac = us.navion()
    sys = us.LongitudinalModel(ac, "unsteady").statespace(gust=True)
    own = control.ss(sys.A, sys.B, sys.C, sys.D, inputs=sys.input_labels,
                     outputs=sys.output_labels)  # no recorded time base: no chord, no band
    rec = us.continuous_turbulence_loads(own, outputs=["n_z"], airspeed=ac.condition.airspeed)
    assert np.isnan(rec.n0_band_share["n_z"]) and rec.n0_success["n_z"]
    us.exceedance_curve(rec, "n_z", [1.0], p1=1.0, b1=2.0, p2=0.0, b2=5.0)


def test_the_band_share_of_a_lateral_model_against_an_independent_quadrature():
    # A reviewer's finding: NaN for a LateralModel (its chord and airspeed were not read)
    from scipy import integrate

    ac = us.navion("complete")
    model = us.LateralModel(ac)
    rec = us.continuous_turbulence_loads(model, outputs=["r"], input="v_gust")
    sys = model.statespace(gust=True)
    U, c, L = ac.condition.airspeed, ac.airframe.wing_chord, rec.length_scale
    row, col = sys.output_labels.index("r"), sys.input_labels.index("v_gust")

    def g(w):
        return w**2 * abs(np.asarray(sys(1j * w))[row, col]) ** 2 * _von_karman(w, L, U)

    edge = 0.5 * 2 * U / c
    below, above = (integrate.quad(g, lo, hi, limit=400)[0] for lo, hi in ((0, edge),
                                                                          (edge, np.inf)))
    assert rec.n0_band_share["r"] == pytest.approx(above / (below + above), abs=1e-5)
