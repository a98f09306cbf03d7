"""Tests of the indicial functions Eq. 2-7 / 12-14.

Independent references: Garrick's Eq. 1 as the A -> inf limit of Eq. 2; a
numerical Biot-Savart integration of the rectangular vortex ring for Eq. 3;
numerical limits for the pole of Eq. 13; the paper's printed f = 1.2402 as a
comparison.
"""

import numpy as np
import pytest
from scipy import integrate

from unsteady_ss import (
    tail_downwash_indicial,
    tail_downwash_kernel,
    tail_downwash_singularity,
    tail_lift_indicial,
    wagner,
    wing_lift_indicial,
)

S = np.linspace(0.0, 60.0, 601)


def test_wing_lift_initial_and_final_values():
    # Eq. 12 at s = 0: (1 + R) / (R + sqrt(1 + A^2)) = (1 + R) / (2R), by hand.
    for a in (1.0, 3.0, 6.0, 20.0):
        r = np.sqrt(a * a + 1)
        assert wing_lift_indicial(0.0, a) == pytest.approx((1 + r) / (2 * r), rel=1e-14)
        assert wing_lift_indicial(1e9, a) == pytest.approx(1.0, abs=1e-12)


def test_wing_lift_tends_to_garrick_for_infinite_aspect_ratio():
    # A -> inf in Eq. 2 gives (x0 + s/2)/(x0 + s/2 + 1); with x0 = 1 that is
    # Garrick's Eq. 1, (s + 2)/(s + 4): an independent closed form.
    got = wing_lift_indicial(S, 1e7)
    assert np.max(np.abs(got - wagner(S, method="garrick"))) < 1e-6


def test_wing_lift_increases_monotonically_and_lower_aspect_ratio_starts_higher():
    for a in (3.0, 6.0):
        assert np.all(np.diff(wing_lift_indicial(S, a)) > 0)
    assert wing_lift_indicial(0.0, 3.0) > wing_lift_indicial(0.0, 6.0)


def test_wing_lift_x0_shifts_time():
    # x0 enters only as x0 + s/2: x0 = 2 equals x0 = 1 two half-chords later.
    assert np.allclose(wing_lift_indicial(S, 6.0, x0=2.0), wing_lift_indicial(S + 2.0, 6.0),
                       rtol=0, atol=1e-15)


def test_wing_lift_shape_is_preserved():
    assert wing_lift_indicial(np.ones((2, 3)), 6.0).shape == (2, 3)
    assert wing_lift_indicial([], 6.0).shape == (0,)
    assert np.ndim(wing_lift_indicial(1.0, 6.0)) == 0


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"aspect_ratio": -1.0}, r"aspect_ratio must be > 0; got -1.0"),
        ({"aspect_ratio": 0}, r"aspect_ratio must be > 0; got 0.0"),
        ({"aspect_ratio": np.nan}, r"aspect_ratio must be finite"),
        ({"aspect_ratio": 6.0, "x0": 0.0}, r"x0 must be > 0"),
    ],
)
def test_wing_lift_rejects_bad_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        wing_lift_indicial(S, **kwargs)


@pytest.mark.parametrize(
    ("s", "error", "match"),
    [([0.0, -1.0], ValueError, r"s must be >= 0; got -1.0"),
     ([0.0, np.nan], ValueError, r"s must be finite"),
     ([0.0, np.inf], ValueError, r"s must be finite"),
     ("abc", TypeError, r"s must be real numbers"),
     ([1 + 1j], TypeError, r"s must be real numbers")],
)
def test_indicial_functions_reject_bad_times(s, error, match):
    with pytest.raises(error, match=match):
        wing_lift_indicial(s, 6.0)
    with pytest.raises(error, match=match):
        tail_downwash_indicial(s, 6.0, 7.29)
    with pytest.raises(error, match=match):
        tail_lift_indicial(s, 3.0, 2.0)


def _ring_downwash(b, lt, d, n=4001):
    """Downwash (positive down) per unit Gamma at (x = lt, y = 0, z = 0) from a
    rectangular vortex ring: bound vortex on x = 0 (y from -b/2 to b/2),
    trailing legs along y = +-b/2 from x = 0 to x = d, shed vortex on x = d.
    Numerical Biot-Savart quadrature, dV = Gamma/(4 pi) dl x r / |r|^3.
    """
    p = np.array([lt, 0.0, 0.0])

    def segment(a, c):
        def integrand(t):
            x = a + t * (c - a)
            r = p - x
            dl = c - a
            return np.cross(dl, r) / np.linalg.norm(r) ** 3 / (4 * np.pi)

        comps = [integrate.quad(lambda t, i=i: integrand(t)[i], 0, 1, limit=200,
                                epsabs=1e-13, epsrel=1e-12)[0] for i in range(3)]
        return np.array(comps)

    # Circulation sense: lifting, so the bound vortex induces downwash behind it.
    corners = [np.array([0.0, -b / 2, 0]), np.array([0.0, b / 2, 0]),
               np.array([d, b / 2, 0]), np.array([d, -b / 2, 0])]
    v = sum(segment(corners[i], corners[(i + 1) % 4]) for i in range(4))
    return -v[2]  # downwash = -w_z


@pytest.mark.parametrize("d", [2.0, 5.0, 7.0, 7.6, 12.0, 40.0])
def test_eq3_is_biot_savart_of_the_vortex_ring(d):
    # Eq. 3: w = Gamma/(2 pi b) [sqrt(b^2 + 4 lt^2)/lt + sqrt(b^2 + 4X^2)/X],
    # X = d - lt, against the numerical Biot-Savart integral.
    b, lt = 6.0, 7.29 / 2  # span 6 chords (A = 6, c = 1); l_t in chords
    x = d - lt
    eq3 = (np.sqrt(b**2 + 4 * lt**2) / lt + np.sqrt(b**2 + 4 * x**2) / x) / (2 * np.pi * b)
    assert _ring_downwash(b, lt, d) == pytest.approx(eq3, rel=1e-8)


def test_downwash_is_eq4_rescaled_by_eq5():
    # Eq. 13 = Eq. 4 / (Eq. 5 / (d eps/d alpha)_inf): built here literally from
    # the ring's Biot-Savart value, the Eq. 2 lift with the ring stretching at U,
    # and Eq. 5, in half-chord units (c = 2).
    a_w, tail_arm = 6.0, 7.29
    c = 2.0
    b, lt = a_w * c, tail_arm  # half-chord units
    s = np.array([0.0, 2.0, 4.0, 6.5, 9.0, 20.0])
    got = tail_downwash_indicial(s, a_w, tail_arm)
    for si, gi in zip(s, got, strict=True):
        d = c / 2 + c / 2 + si  # c/2 + x0 + U t with x0 = c/2, U t = s c/2
        ring = _ring_downwash(b, lt, d) * 2 * np.pi * b  # bracket of Eq. 3
        r = np.sqrt(a_w**2 + 1)
        lift = (1 + r) / (r + np.sqrt(1 + a_w**2 / (1 + si) ** 2))  # Eq. 2 at speed U
        steady = 2 + np.sqrt((b / lt) ** 2 + 4)  # bracket of Eq. 5
        assert gi == pytest.approx(lift * ring / steady, rel=1e-8)


def test_downwash_final_value_and_sign_change():
    assert tail_downwash_indicial(1e8, 6.0, 7.29) == pytest.approx(1.0, abs=1e-7)
    before = tail_downwash_indicial(5.29 - 1e-6, 6.0, 7.29)
    after = tail_downwash_indicial(5.29 + 1e-6, 6.0, 7.29)
    assert before < -1e5 and after > 1e5


def test_downwash_is_nan_exactly_at_the_singularity():
    loc = tail_downwash_singularity(6.0, 7.29).location
    assert np.isnan(tail_downwash_indicial(loc, 6.0, 7.29))
    assert np.isnan(tail_downwash_kernel(6.0, 7.29)(loc))


def test_downwash_singularity_location_and_strength_match_numerical_limit():
    for a_w, arm, x0 in ((6.0, 7.29, 1.0), (8.0, 10.0, 1.0), (4.0, 6.0, 1.5)):
        pole = tail_downwash_singularity(a_w, arm, x0)
        loc, strength = pole.location, pole.strength
        assert loc == pytest.approx(arm - 1.0 - x0, abs=1e-14)
        eps = np.array([1e-4, -1e-4, 1e-5, -1e-5])
        # (s - s*) phi(s) -> r: Richardson-free, the error is O(eps).
        limits = eps * tail_downwash_indicial(loc + eps, a_w, arm, x0)
        assert np.allclose(limits, strength, rtol=1e-4)


def test_downwash_strength_reproduces_papers_f():
    # Eq. 16's pole term is 2f/(s - s*): f = r/2. The paper prints f = 1.2402.
    r = tail_downwash_singularity(6.0, 7.29).strength
    assert r / 2 == pytest.approx(1.2402, abs=5e-5)


def test_downwash_kernel_equals_eq13_and_its_regular_part_is_smooth():
    k = tail_downwash_kernel(6.0, 7.29)
    s = np.concatenate([S, 5.29 + np.array([-1e-3, 1e-3, 0.3])])
    s = s[s != 5.29]
    assert np.allclose(k(s), tail_downwash_indicial(s, 6.0, 7.29), rtol=1e-10, atol=1e-12)
    # Regular part: continuous through s*; its value there equals the mean of
    # the two sides' limits, estimated from the raw Eq. 13 minus the pole.
    eps = 1e-3
    raw = tail_downwash_indicial(np.array([5.29 - eps, 5.29 + eps]), 6.0, 7.29)
    naive = raw - k.strength / np.array([-eps, eps])
    assert k.regular(5.29) == pytest.approx(naive.mean(), abs=1e-6)
    fine = np.linspace(5.0, 5.6, 601)
    assert np.max(np.abs(np.diff(k.regular(fine)))) < 1e-3


def test_huge_and_tiny_parameters_give_no_overflow():
    # hypot instead of sqrt(A^2 + ...): finite answers, no warnings (errors here)
    assert np.isfinite(wing_lift_indicial([0.0, 1.0], 1e160)).all()
    # Eq. 13 accepts aspect ratios up to 1000 (beyond, its pole-free part
    # overflows, so function and kernel could not agree: both refuse it)
    assert np.isfinite(tail_downwash_indicial([0.0, 1.0], 1e3, 7.29)).all()
    with pytest.raises(ValueError, match=r"aspect_ratio must be in \[0.001, 1000\]"):
        tail_downwash_indicial([0.0, 1.0], 1e200, 7.29)
    assert np.isfinite(wing_lift_indicial([0.0, 1.0], 6.0, x0=1e-300)).all()
    # s c_w/c_t beyond the largest float (an overflow warning before): the
    # shed vortex infinitely far, Eq. 14's factor at its limit 1 (closed form)
    assert tail_lift_indicial([1e300], 3.0, 1e300, wake_speed_ratio=10.0)[0] == 1.0


def test_none_and_masked_times_are_refused():
    with pytest.raises(TypeError, match="s must be real numbers; got NoneType"):
        wing_lift_indicial(None, 6.0)
    with pytest.raises(ValueError, match="masked"):
        wing_lift_indicial(np.ma.masked_array([0.0, 1.0], mask=[0, 1]), 6.0)


def test_downwash_rejects_tail_ahead_of_the_wing():
    with pytest.raises(ValueError, match=r"tail_arm must be > 0 \(the tail lies behind the wing\); got -3.0"):
        tail_downwash_indicial(S, 6.0, -3.0)
    # one wording of the pole's condition for every face that needs the pole
    with pytest.raises(ValueError, match=r"tail_arm must be > 1 \+ x0"):
        tail_downwash_kernel(6.0, 1.5)
    with pytest.raises(ValueError, match=r"tail_arm must be > 1 \+ x0"):
        tail_downwash_singularity(6.0, 0.9)


def test_tail_lift_readings_of_the_wake_speed():
    # Eq. 14 (k = 1): (1 + Rt)/(Rt + sqrt(1 + At^2/(1 + s cw/ct)^2)).
    at, cr = 3.0, 2.0
    rt = np.sqrt(at**2 + 1)
    literal = (1 + rt) / (rt + np.sqrt(1 + at**2 / (1 + S * cr) ** 2))
    assert np.allclose(tail_lift_indicial(S, at, cr), literal, rtol=1e-14)
    # k = 1/2 is the wing's Eq. 2 construction in tail half-chords.
    assert np.allclose(tail_lift_indicial(S, at, cr, wake_speed_ratio=0.5),
                       wing_lift_indicial(S * cr, at), rtol=1e-14)
    assert tail_lift_indicial(0.0, at, cr) == pytest.approx((1 + rt) / (2 * rt))


def test_tail_lift_rejects_bad_parameters():
    with pytest.raises(ValueError, match="chord_ratio must be > 0"):
        tail_lift_indicial(S, 3.0, 0.0)
    with pytest.raises(ValueError, match="wake_speed_ratio must be > 0"):
        tail_lift_indicial(S, 3.0, 2.0, wake_speed_ratio=-0.5)
    with pytest.raises(TypeError, match="tail_aspect_ratio must be a real number"):
        tail_lift_indicial(S, "3", 2.0)


def test_the_singularity_of_the_tail_kernel_is_the_one_of_eq_13():
    # the kernel's pole as a Singularity: where tail_downwash_singularity puts it, at
    # s* = l_t/(c/2) - 1 - x0 = 7.29 - 2 (the closed form of its docstring)
    pole = tail_downwash_kernel(6.0, 7.29).singularity
    expected = tail_downwash_singularity(6.0, 7.29)
    assert type(pole) is type(expected)
    assert (pole.location, pole.strength) == (expected.location, expected.strength)
    assert pole.location == pytest.approx(5.29, rel=1e-14) and pole.strength > 0.0
    # a record: its JSON reads back to the same pole, and it is no tuple to unpack
    assert type(pole).from_dict(pole.to_dict()) == pole
    assert pole.to_dict() == {"location": pole.location, "strength": pole.strength}
    with pytest.raises(TypeError):
        tuple(pole)
