"""The gust downwash superposed from Eq. 13, ``Aerodynamics(gust_downwash="superposed")``.

References, each independent of the model's realisation (its exponential
and rational fits, its states):

* frequency domain, the airframe held: the product of the gust's exact
  effective angle ``E(p) = e^{-p}/(p K_1(p))`` ((G10) of
  :mod:`unsteady_ss.aero._gust`, written here from scipy's ``kve``) and
  Eq. 13's exact Duhamel operator (:func:`unsteady_ss.aero.indicial_operators`:
  QUADPACK Fourier integrals of Eq. 13, its pole in closed form), with the
  error bound that the two fits' own errors allow;
* time domain, the airframe held: the Duhamel superposition (Eq. 9) of
  Eq. 13, written here from its formula, over the exact effective angle
  of a sharp-edged gust (:func:`unsteady_ss.gust_effective_angle`), its pole
  as a principal value (QUADPACK's Cauchy weight).
"""

from __future__ import annotations

import control
import numpy as np
import pytest
from scipy import integrate, interpolate, special

import unsteady_ss as us
from unsteady_ss._defaults import EI_BAND
from unsteady_ss.aero import downwash_tail_blocks, indicial_operators
from unsteady_ss.aircraft._gust_model import add_gust
from unsteady_ss.lti import NamedBlock, connect_blocks

AC = us.navion()
AF, LD = AC.airframe, AC.longitudinal
U, CHORD = AC.condition.airspeed, AF.wing_chord
GEOMETRY = AF.wing_tail_geometry()
SUPERPOSED = us.Aerodynamics(gust_downwash="superposed")


def _held(aero):
    """The unsteady aerodynamic blocks with the gust, ``alpha`` an external input (airframe held)."""
    fits = us.fit_aerodynamics(AC)
    wing = fits.wing.scaled(LD.wing_lift_slope).to_statespace(
        input_name="alpha", output_name="CL_w", name="wing", time_base=AC.time_base)
    blocks = [wing] + downwash_tail_blocks(fits.constants, fits.ei.model, LD.tail_lift_slope,
                                           LD.downwash_gradient, time_base=AC.time_base)
    blocks = add_gust([NamedBlock.of(block) for block in blocks], AC, aero)
    return connect_blocks([block.to_statespace() for block in blocks], ["alpha", "w_gust"],
                          ["eps", "alpha_g_w", "CL_w", "CL_t"], "held")


def _exact_angle(k):
    """E(i k) of (G10), wing half-chords: ``1/(p kve(1, p))`` (``kve = e^p K_1``)."""
    p = 1j * np.asarray(k, float)
    return 1.0 / (p * special.kve(1, p))


def test_superposed_downwash_is_eq13_times_the_gust_angle():
    """eps per w_gust = (d eps/d alpha) D(i k) E(i k) / U, within the fits' own errors.

    Bound: with the model's downwash operator ``D_f`` (its eps per alpha,
    airframe held) and effective angle ``E_f`` (its ``alpha_g_w`` per
    ``w_gust/U``), ``|D_f E_f - D E| / |D E| <= e_D (1 + e_E) + e_E``, ``e_D``
    and ``e_E`` their largest relative errors on the band, when the model's
    gust downwash is Eq. 13 superposed over the gust's angle. The ring's downwash
    (the default) breaks that bound many times over.
    """
    k = np.linspace(0.005, EI_BAND[1], 60)
    omega = k * 2 * U / CHORD
    _, downwash, _ = indicial_operators(k, GEOMETRY)
    angle = _exact_angle(k)
    errors = {}
    for name, aero in (("superposed", SUPERPOSED), ("ring", us.Aerodynamics.UNSTEADY)):
        response = _held(aero).frequency_response(omega).complex  # [output, input, omega]
        per_alpha = response[0, 0] / LD.downwash_gradient
        model_angle = U * response[1, 1]
        e_d = np.max(np.abs(per_alpha - downwash) / np.abs(downwash))
        e_e = np.max(np.abs(model_angle - angle) / np.abs(angle))
        product = LD.downwash_gradient * downwash * angle / U
        errors[name] = (np.max(np.abs(response[0, 1] - product) / np.abs(product)),
                        e_d * (1 + e_e) + e_e)
    error, bound = errors["superposed"]
    assert error <= bound, errors  # measured: 0.039 against 0.050
    assert bound < 0.06
    assert errors["ring"][0] > 5 * bound  # 0.42: the ring's downwash is another function


def _eq13(tb):
    """Eq. 13 written from its formula (EQUATIONS.md), x0/(c/2) = 1, split as regular + pole."""
    a, lt = GEOMETRY.aspect_ratio, GEOMETRY.tail_arm / 2  # l_t / c
    r, k = np.hypot(a, 1.0), np.hypot(a / lt, 2.0)

    def lift(t):  # (1 + R) / (R + sqrt(1 + A^2/(1 + t)^2))
        return (1 + r) / (r + np.sqrt(1 + a ** 2 / (1 + t) ** 2))

    pole = 2 * lt - 2  # X = 2 + tb - l_t/(c/2) = tb - pole
    residue = 2 * a * lift(pole) / (2 + k)  # sqrt(A^2 + X^2)/(X/2) ~ 2A/X

    def regular(t):
        x = t - pole
        ring = k + 2 * x / (np.hypot(a, x) + a)  # {K + sqrt(A^2+X^2)/(X/2)} - 2A/X
        return (lift(t) * ring + 2 * a * (lift(t) - lift(pole)) / x) / (2 + k)

    return regular, pole, residue, lift


def _duhamel_eq13(s_values):
    """Eq. 9's superposition of Eq. 13 over the exact effective angle of a unit gust step.

    ``eps(s) = int_0^s d_eps(s - sigma) alpha_g'(sigma) d sigma`` with
    ``sigma = v^2`` (``alpha_g`` rises like sqrt(sigma), so ``d alpha_g(v^2)/dv``
    is smooth), the pole of Eq. 13 at ``s - v^2 = pole`` a principal value.
    """
    regular, pole, residue, _ = _eq13(None)
    v = np.linspace(0.0, np.sqrt(max(s_values)) + 0.5, 4001)
    rise = interpolate.CubicSpline(v, us.gust_effective_angle(v ** 2)).derivative()
    out = []
    for s in s_values:
        top = np.sqrt(s)
        value, _ = integrate.quad(lambda x: regular(s - x * x) * rise(x), 0.0, top, limit=400,
                                  epsabs=1e-10)
        if s > pole:  # 1/(s - v^2 - pole) = -1 / ((v - v*)(v + v*))
            star = np.sqrt(s - pole)
            part, _ = integrate.quad(lambda x: -residue * rise(x) / (x + star), 0.0, top,
                                     weight="cauchy", wvar=star, limit=400)
        else:
            part, _ = integrate.quad(lambda x: residue * rise(x) / (s - x * x - pole), 0.0, top,
                                     limit=400)
        out.append(value + part)
    return np.array(out)


def test_superposed_downwash_against_a_duhamel_superposition_of_eq13():
    """The step response in w_gust (airframe held), once the shed vortex has passed the tail.

    Before that (``s < pole``) Eq. 13 and its superposition are singular at
    the pole, which the model's band-limited fits (``k <= 0.5``) smooth; the
    frequency test above covers that band. Tolerance: the model's alpha
    downwash (Eq. 16-17 fitted to Eq. 13) has its own error at the same
    points (measured here, its step response against the formula: 0.032),
    which the superposition over a gust angle of total rise 1 carries over,
    plus the effective angle's fit (0.023 at most).
    """
    regular, pole, residue, _ = _eq13(None)
    s = np.linspace(pole + 5.0, 40.0, 12)
    reference = _duhamel_eq13(s)
    timepts = np.linspace(0.0, 42.0, 8401) * CHORD / (2 * U)  # seconds
    tb = timepts * 2 * U / CHORD
    sys = _held(SUPERPOSED)
    step = control.forced_response(sys[0, 1], timepts, U * np.ones_like(timepts)).outputs
    model = np.interp(s, tb, step / LD.downwash_gradient)
    alpha_step = control.forced_response(sys[0, 0], timepts, np.ones_like(timepts)).outputs
    alpha_model = np.interp(s, tb, alpha_step / LD.downwash_gradient)
    alpha_error = np.max(np.abs(alpha_model - (regular(s) + residue / (s - pole))))
    error = np.max(np.abs(model - reference))
    assert error < alpha_error + 0.023, (error, alpha_error)  # measured 0.031, 0.032
    assert alpha_error < 0.05
    assert reference[0] > 1.1 and reference[-1] == pytest.approx(1.0, abs=0.01)


def test_option_is_checked_and_named():
    assert us.Aerodynamics().gust_downwash == "ring"
    assert us.Aerodynamics.UNSTEADY == us.Aerodynamics(gust_downwash="ring")
    assert SUPERPOSED != us.Aerodynamics.UNSTEADY
    assert SUPERPOSED.name == "unsteady (wing, tail, downwash; gust downwash superposed)"
    with pytest.raises(ValueError, match="gust_downwash must be one of 'ring', 'superposed'"):
        us.Aerodynamics(gust_downwash="rings")
    with pytest.raises(ValueError, match="needs the unsteady downwash"):
        us.Aerodynamics(downwash=False, gust_downwash="superposed")
    with pytest.raises(ValueError, match="gust downwash option"):
        us.LateralModel(us.navion("complete"), SUPERPOSED)


def test_superposed_model_without_the_gust_is_the_unsteady_model():
    """The option changes the gust's downwash only; with the gust it drops the ring's states."""
    plain = us.longitudinal_model(AC, "unsteady")
    other = us.longitudinal_model(AC, SUPERPOSED)
    for m in ("A", "B", "C", "D"):
        assert np.array_equal(getattr(plain, m), getattr(other, m))
    ring = us.longitudinal_model(AC, "unsteady", gust=True)
    superposed = us.longitudinal_model(AC, SUPERPOSED, gust=True)
    dropped = set(ring.state_labels) - set(superposed.state_labels)
    assert set(superposed.state_labels) < set(ring.state_labels)
    assert dropped and all(n.startswith(("eps_gust", "ei_gust")) for n in dropped)
    j = superposed.input_labels.index("w_gust")
    for output in ("eps", "CL_w", "CL_t", "n_z", "q"):  # no feedthrough: alpha_g_w starts at 0
        assert abs(superposed.D[superposed.output_labels.index(output), j]) < 1e-12, output
    aircraft = us.navion("complete")  # no integrators: a steady state
    complete = us.longitudinal_model(aircraft, SUPERPOSED, gust=True)
    dc = np.real(complete(0j)[:, j])  # a steady updraft: alpha -> -w/U (Eq. 13 tends to 1)
    assert dc[complete.output_labels.index("alpha")] * aircraft.condition.airspeed == (
        pytest.approx(-1.0, abs=1e-9))
    assert abs(dc[complete.output_labels.index("n_z")]) < 1e-9
