"""The exact operators of Eq. 12-14 on their whole domain, omega >= 0.

They are integrated by a composite Gauss rule up to ``RULE_MAX_OMEGA`` and by
QUADPACK's QAWF above. References: the limit omega -> 0 (the quasi-steady
value), Eq. 13's downwash by an independent principal-value transform
written out here (QUADPACK's Cauchy weight on ``[0, 2a]``, its Fourier weight
beyond: not the package's route, which splits the pole off), and the two
routes against each other where they meet.
"""

import numpy as np
import pytest
from scipy import integrate

import unsteady_ss as us
from unsteady_ss.aero import _plunge

CFG = us.jones_fehlner_example()
#: A tail 100 half-chords behind the wing: QAWF of the package's remainder did
#: not converge below omega = 7e-3 for it, and missed by 2e-4 at 0.91 with no
#: report (scipy 1.17), where the composite rule now runs.
FAR = us.WingTailGeometry(aspect_ratio=6.0, tail_aspect_ratio=3.0, chord_ratio=2.0,
                          tail_arm=100.0)


def pv_downwash(aspect_ratio, tail_arm, w):
    """D(i w) = 1 + i w PV int_0^inf (phi - 1) e^{-i w s} ds for Eq. 13 (x0 = 1), and
    QUADPACK's messages (none: every integral converged)."""
    r = np.sqrt(aspect_ratio**2 + 1)
    k = np.sqrt((aspect_ratio / (tail_arm / 2)) ** 2 + 4)
    a = tail_arm - 2  # the pole

    def wing(s):
        return (1 + r) / (r + np.sqrt(1 + aspect_ratio**2 / (1 + s) ** 2))

    def phi(s):
        x = 2 + s - tail_arm
        return wing(s) * (k + np.sqrt(aspect_ratio**2 + x**2) / (x / 2)) / (2 + k)

    def g(s):  # (phi - 1)(s - a), smooth
        x = 2 + s - tail_arm
        return wing(s) * (k * x + 2 * np.sqrt(aspect_ratio**2 + x**2)) / (2 + k) - x

    messages = []

    def quad(f, lo, hi, **kw):
        out = integrate.quad(f, lo, hi, epsabs=1e-13, full_output=1, **kw)
        messages.extend(out[3:])
        return out[0]

    near = (quad(lambda s: g(s) * np.cos(w * s), 0, 2 * a, weight="cauchy", wvar=a, limit=400)
            - 1j * quad(lambda s: g(s) * np.sin(w * s), 0, 2 * a, weight="cauchy", wvar=a,
                        limit=400))
    far = (quad(lambda u: phi(u + 2 * a) - 1, 0, np.inf, weight="cos", wvar=w, limlst=200)
           - 1j * quad(lambda u: phi(u + 2 * a) - 1, 0, np.inf, weight="sin", wvar=w,
                       limlst=200))
    return 1 + 1j * w * (near + np.exp(-2j * w * a) * far), messages


@pytest.mark.parametrize("geometry, slope", [(CFG.geometry, 10.0), (FAR, 200.0)])
def test_indicial_method_has_a_value_for_every_small_omega(geometry, slope):
    # Regression: every 0 < omega <= 1e-4 raised "the Fourier integral did not
    # converge" while omega = 0 worked; for the far tail every omega <= 7e-3.
    config = us.WingTailConfiguration(geometry, 3.0, 0.4, us.PAPER_CONSTANTS)
    omega = np.concatenate([[0.0], np.geomspace(1e-12, 1e-2, 11)])
    values = us.plunge_tail_lift(omega, config, method="indicial")
    # continuous with omega = 0, where it is the quasi-steady C_La,t (1 - d eps/d alpha);
    # the slope is the lag, some tail arms of half-chords
    assert values[0] == pytest.approx(config.quasisteady_tail_lift, rel=1e-14)
    assert np.all(np.abs(values[1:] - values[0]) <= slope * omega[1:])


@pytest.mark.parametrize("tail_arm, w, rel", [
    (100.0, 0.02, 1e-6),  # the rule's truncation for a far pole: measured 2.6e-7
    (100.0, 0.9143, 1e-6),  # QAWF's silent 2e-4 miss; the rule: 3.1e-8
    (7.29, 30.0, 1e-10),  # above RULE_MAX_OMEGA (QAWF): measured 1.7e-14
])
def test_downwash_operator_against_independent_principal_value_transform(tail_arm, w, rel):
    reference, messages = pv_downwash(6.0, tail_arm, w)
    assert messages == []  # the reference converged
    geometry = us.WingTailGeometry(aspect_ratio=6.0, tail_aspect_ratio=3.0, chord_ratio=2.0,
                                   tail_arm=tail_arm)
    got = us.indicial_operators([w], geometry)[1][0]
    assert complex(got) == pytest.approx(complex(reference), rel=rel)


@pytest.mark.parametrize("geometry", [CFG.geometry, FAR])
def test_rule_and_qawf_agree_where_they_meet(geometry, monkeypatch):
    # the three operators at omega = RULE_MAX_OMEGA by the rule, and by QAWF (the
    # threshold moved below it)
    omega = [_plunge.RULE_MAX_OMEGA, 0.5 * _plunge.RULE_MAX_OMEGA]
    by_rule = np.array(us.indicial_operators(omega, geometry))
    monkeypatch.setattr(_plunge, "RULE_MAX_OMEGA", 0.25 * _plunge.RULE_MAX_OMEGA)
    by_qawf = np.array(us.indicial_operators(omega, geometry))
    # measured: 3.3e-10 (the wing's, either geometry), 5.7e-9 (the far tail's downwash)
    assert np.max(np.abs(by_rule - by_qawf) / np.abs(by_qawf)) < 1e-7


def test_a_fourier_integral_quadpack_cannot_converge_is_refused_not_returned():
    # a chirp, sin(s^2), whose cycles QAWF cannot follow: QUADPACK reports bad
    # integrand behaviour, and the number it returns with that report is not given
    with pytest.raises(RuntimeError, match=r"^the Fourier integral did not converge at "
                                           r"omega = 20\.0: Bad integrand"):
        _plunge._fourier_operator(np.array([20.0]), lambda s: np.sin(s * s))
