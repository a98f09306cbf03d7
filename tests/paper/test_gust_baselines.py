"""The baseline question of the gust study, against an independent pitch-plunge model.

Reference: a frequency-domain pitch-plunge model of the paper's Navion
written here from Eq. 19, 20, 23 and 24 (constant speed: the paper's C_z and
C_m do not depend on u or theta, so the phugoid does not reach alpha, q or
n_z), with the gust entering the wing at once and the tail ``l_t/U`` later.
Its kernels are chosen per case:

* every kernel 1 and the downwash ``(d eps/d alpha) (alpha + w/U)`` at once:
  the paper's quasi-steady model;
* the alpha-dot derivative ``1 - j omega tau`` for alpha's downwash and
  the exact delay ``exp(-j omega tau)`` for the gust's: the textbook model;
* strip theory: Theodorsen's ``C(k)`` for the lift of alpha and Sears's
  function for the gust's (2-D, closed forms in Bessel and Hankel
  functions, scaled by each surface's finite lift slope; reduced frequency
  of each surface's own chord), the downwash proportional to the wing's
  lagged lift and travelling to the tail in ``tau`` (lifting line: the
  downwash far behind follows the circulation that the wake carries).

The RMS values integrate ``|H|^2`` times the Dryden spectrum by the
trapezoid rule on a log grid, a second method beside the package's
quadrature; the ``1 - cos`` gust peaks come from the FFT of the gust times
the frequency response, beside the package's time-domain simulation.

The strip model itself is checked against a time-domain version of it:
Duhamel integrals of the exact Wagner and Kussner functions
(:func:`unsteady_ss.wagner`, :func:`unsteady_ss.kussner`, whose time origin
is the gust's arrival at each surface's leading edge, a quarter chord
ahead of the lifting line), stepped in time with the pitch-plunge
equations. It tests the frequency model's signs, the quarter-chord
reference of its Sears functions, the tail's reduced frequency and the
delayed downwash of the lagged lift.

The row of the gust downwash superposed from Eq. 13
(``Aerodynamics(gust_downwash="superposed")``) is checked against the same
pitch-plunge model with the paper's kernels exact instead of fitted: Eq. 12,
13 and 14 as Duhamel operators at ``j omega`` (Fourier integrals by
QUADPACK, :func:`unsteady_ss.aero.indicial_operators`), the gust's effective
angle ``E(p) = e^{-p}/(p K_1(p))`` in closed form (scipy's ``kve``, each
surface at its own reduced frequency), and the downwash of the gust the
product of Eq. 13's operator and the wing's ``E``.
"""

import control
import numpy as np
import pytest
import scipy.special as sp

import unsteady_ss as us
from unsteady_ss.aero import downwash_tail_blocks, gust_blocks, indicial_operators
from unsteady_ss.lti import connect_blocks
from unsteady_ss.paper.gust_loads import BASELINE_MODELS, gust_baselines

AIRCRAFT = us.navion()


def _theodorsen(k):
    h1, h0 = sp.hankel2(1, k), sp.hankel2(0, k)
    return h1 / (h1 + 1j * h0)


def _sears_quarter_chord(k):
    """Sears's function with the gust's arrival at the quarter chord as the time origin."""
    mid_chord = (sp.j0(k) - 1j * sp.j1(k)) * _theodorsen(k) + 1j * sp.j1(k)
    return mid_chord * np.exp(-1j * k / 2)  # the mid-chord is c/4 behind


def _effective_angle(k):
    """The gust's effective angle E(i k), (G10): ``1/(p kve(1, p))``, ``p = i k`` per half-chord."""
    p = 1j * k
    return 1.0 / (p * sp.kve(1, p))


def _kernels(kind, jw, kw, kt, delay):
    one = np.ones_like(jw)
    if kind == "exact_superposed":  # Eq. 12-14 exact; the gust's downwash Eq. 13 times E
        wing, downwash, tail = indicial_operators(kw, AF.wing_tail_geometry())
        wing_angle = _effective_angle(kw)
        return (wing, wing * wing_angle, tail, tail * _effective_angle(kt), downwash,
                downwash * wing_angle)
    if kind == "quasisteady":
        return one, one, one, one, one, one
    if kind == "quasisteady_alpha_dot":
        return one, one, one, one, 1 - jw * TAU, delay
    wing, wing_gust = _theodorsen(kw), _sears_quarter_chord(kw)
    tail, tail_gust = _theodorsen(kt), _sears_quarter_chord(kt)
    if kind == "strip_lift_lags":  # the downwash quasi-steady, delayed
        return wing, wing_gust, tail, tail_gust, delay, delay
    return wing, wing_gust, tail, tail_gust, wing * delay, wing_gust * delay  # "strip"


AF, FC, LD = AIRCRAFT.airframe, AIRCRAFT.condition, AIRCRAFT.longitudinal
U = FC.airspeed
TAU = AF.tail_arm / U


def independent_response(omega, kind):
    """alpha, q, n_z per unit w_gust [per m/s] of the pitch-plunge model (kernels by `kind`)."""
    jw = 1j * np.asarray(omega, float)
    tail_chord = np.sqrt(AF.tail_area / AF.tail_aspect_ratio)
    kw, kt = jw.imag * AF.wing_chord / (2 * U), jw.imag * tail_chord / (2 * U)
    delay = np.exp(-jw * TAU)
    wing, wing_gust, tail, tail_gust, eps_alpha, eps_gust = _kernels(kind, jw, kw, kt, delay)
    gust_angle, de = 1.0 / U, LD.downwash_gradient
    # C_Lw = a_w (K_w alpha + G_w w/U); alpha_t = alpha - eps + w(t - tau)/U (Eq. 23-24)
    clw_a, clw_g = LD.wing_lift_slope * wing, LD.wing_lift_slope * wing_gust * gust_angle
    clt_a = LD.tail_lift_slope * tail * (1 - de * eps_alpha)
    clt_g = LD.tail_lift_slope * (tail_gust * delay - tail * de * eps_gust) * gust_angle
    kz = FC.density * U * AF.wing_area / (2 * AF.mass)
    km = FC.density * U ** 2 * AF.wing_area * AF.wing_chord / (2 * AF.pitch_inertia)
    area, volume = AF.tail_area / AF.wing_area, AF.tail_arm * AF.tail_area / (AF.wing_chord
                                                                            * AF.wing_area)
    # j w alpha = q - kz (C_Lw + S_t/S C_Lt)  (Eq. 19, 23);  j w q = km (-V_H C_Lt + C_mq q c/2U)
    a11, a12 = jw + kz * (clw_a + area * clt_a), -1.0
    a21, a22 = km * volume * clt_a, jw - km * LD.cm_q * AF.wing_chord / (2 * U)
    b1, b2 = -kz * (clw_g + area * clt_g), -km * volume * clt_g
    det = a11 * a22 - a12 * a21
    alpha, q = (b1 * a22 - a12 * b2) / det, (a11 * b2 - a21 * b1) / det
    return {"alpha": alpha, "q": q, "n_z": U * (q - jw * alpha) / FC.gravity}  # n_z = U gamma'/g


def independent_rms(kind, length_scale, points=200001):
    """RMS per unit sigma_w in Dryden turbulence (MIL-F-8785C form), trapezoid on a log grid."""
    omega = np.logspace(-5, np.log10(4e3), points)
    x = length_scale * omega / U
    psd = length_scale / (np.pi * U) * (1 + 3 * x ** 2) / (1 + x ** 2) ** 2
    response = independent_response(omega, kind)
    return {name: float(np.sqrt(np.trapezoid(np.abs(response[name]) ** 2 * psd * omega,
                                             np.log(omega)))) for name in ("q", "n_z")}


@pytest.fixture(scope="module")
def baselines():
    return gust_baselines(AIRCRAFT)


@pytest.mark.parametrize("kind", ["quasisteady", "quasisteady_alpha_dot"])
def test_independent_model_is_the_packages_quasisteady_model(kind):
    """The two baselines' frequency responses, to the Pade delay's 1e-3 (reduced frequency <= 0.5)."""
    omega = np.logspace(-2, np.log10(0.5 * 2 * U / AF.wing_chord), 40)
    sys = us.longitudinal_model(AIRCRAFT, BASELINE_MODELS[kind], gust=True,
                                outputs=["alpha", "q", "n_z"])
    package = sys.frequency_response(omega).complex[:, sys.input_labels.index("w_gust")]
    mine = independent_response(omega, kind)
    for row, name in enumerate(("alpha", "q", "n_z")):
        error = np.abs(package[row] - mine[name]) / np.abs(mine[name])
        assert error.max() < 1e-3, (kind, name, error.max())


@pytest.mark.parametrize("kind", ["quasisteady", "quasisteady_alpha_dot"])
def test_baseline_rms_against_the_independent_model(baselines, kind):
    mine = independent_rms(kind, baselines.length_scale_dryden)
    for name in ("q", "n_z"):
        assert baselines.models[kind].rms_dryden[name] == pytest.approx(mine[name], rel=1e-3)


def independent_gust_peaks(kind, amplitude, gust_length, timepts):
    """Largest |q|, |n_z| in a ``1 - cos`` gust (whole length `gust_length`), by FFT of the gust."""
    timepts = np.asarray(timepts, float)
    step = timepts[1] - timepts[0]
    size = 2 ** int(np.ceil(np.log2(16 * timepts.size)))  # zero padding: the response has decayed
    t = np.arange(size) * step
    gust = np.where(U * t <= gust_length, 0.5 * amplitude * (1 - np.cos(2 * np.pi * U * t
                                                                         / gust_length)), 0.0)
    omega = 2 * np.pi * np.fft.rfftfreq(size, step)
    response = independent_response(np.maximum(omega, 1e-9), kind)
    spectrum = np.fft.rfft(gust)
    return {name: float(np.abs(np.fft.irfft(spectrum * response[name], size)[:timepts.size]).max())
            for name in ("q", "n_z")}


def test_baseline_ratios_against_the_independent_model(baselines):
    """The paper's baseline over the textbook one, RMS and CS-23 peak, both from the independent model."""
    part23 = us.part23_gust_loads(us.LongitudinalModel(AIRCRAFT, "quasisteady"))
    row = baselines.models["quasisteady"].ratios
    rms = {kind: independent_rms(kind, baselines.length_scale_dryden)
           for kind in ("quasisteady", "quasisteady_alpha_dot")}
    peaks = {kind: independent_gust_peaks(kind, part23.gust_amplitude, part23.gust_length,
                                          part23.time)
             for kind in ("quasisteady", "quasisteady_alpha_dot")}
    for name in ("q", "n_z"):
        expected = rms["quasisteady"][name] / rms["quasisteady_alpha_dot"][name]
        assert row["rms_dryden/quasisteady_alpha_dot"][name] == pytest.approx(expected, rel=2e-3)
        expected = peaks["quasisteady"][name] / peaks["quasisteady_alpha_dot"][name]
        assert row["peak_part23/quasisteady_alpha_dot"][name] == pytest.approx(expected, rel=3e-3)


def duhamel_strip(timepts, gust_length):
    """q, n_z of the strip model in a unit ``1 - cos`` gust, by Duhamel integrals in time.

    Explicit steps of ``dt``; the lift of each surface sums Wagner's function
    over the increments of its angle and Kussner's over those of the gust at
    its leading edge; the downwash is the wing's lagged lift ``l_t/U`` late.
    """
    dt, n = timepts[1] - timepts[0], timepts.size
    tail_chord = np.sqrt(AF.tail_area / AF.tail_aspect_ratio)
    lag = int(round(TAU / dt))

    def gust(t):  # the gust (1 m/s) at the wing's quarter chord at time t
        return np.where((t > 0) & (U * t < gust_length),
                        0.5 * (1 - np.cos(2 * np.pi * U * t / gust_length)), 0.0)

    def kernels(chord):
        s = timepts * 2 * U / chord
        return us.wagner(s), us.kussner(s)

    (wagner_w, kussner_w), (wagner_t, kussner_t) = kernels(AF.wing_chord), kernels(tail_chord)
    gust_w = np.diff(gust(timepts + AF.wing_chord / (4 * U)), prepend=0.0) / U  # at the wing's LE
    gust_t = np.diff(gust(timepts - lag * dt + tail_chord / (4 * U)), prepend=0.0) / U
    kz = FC.density * U * AF.wing_area / (2 * AF.mass)
    km = FC.density * U ** 2 * AF.wing_area * AF.wing_chord / (2 * AF.pitch_inertia)
    area, volume = AF.tail_area / AF.wing_area, AF.tail_arm * AF.tail_area / (AF.wing_chord
                                                                            * AF.wing_area)
    alpha, q, alpha_dot, q_dot = (np.zeros(n) for _ in range(4))
    d_alpha, d_alpha_t, eps = np.zeros(n), np.zeros(n), np.zeros(n)
    for i in range(n):
        if i:
            alpha[i], q[i] = alpha[i - 1] + dt * alpha_dot[i - 1], q[i - 1] + dt * q_dot[i - 1]
            d_alpha[i] = alpha[i] - alpha[i - 1]
        back = slice(i, None, -1)
        cl_w = LD.wing_lift_slope * (wagner_w[:i + 1] @ d_alpha[back] + kussner_w[:i + 1]
                                     @ gust_w[back])
        if i + lag < n:
            eps[i + lag] = LD.downwash_gradient * cl_w / LD.wing_lift_slope
        d_alpha_t[i] = d_alpha[i] - (eps[i] - (eps[i - 1] if i else 0.0))
        cl_t = LD.tail_lift_slope * (wagner_t[:i + 1] @ d_alpha_t[back] + kussner_t[:i + 1]
                                     @ gust_t[back])
        alpha_dot[i] = q[i] - kz * (cl_w + area * cl_t)
        q_dot[i] = km * (-volume * cl_t + LD.cm_q * q[i] * AF.wing_chord / (2 * U))
    return {"q": q, "n_z": U * (q - alpha_dot) / FC.gravity}


def test_strip_model_against_a_duhamel_simulation():
    """The frequency model (scipy's Bessel functions) against the package's Wagner and Kussner in time."""
    gust_length = 25 * AF.wing_chord
    timepts = np.arange(4001) * 5e-4
    mine = duhamel_strip(timepts, gust_length)
    size = 2 ** 15
    t = np.arange(size) * 5e-4
    gust = np.where(U * t < gust_length, 0.5 * (1 - np.cos(2 * np.pi * U * t / gust_length)), 0.0)
    omega = 2 * np.pi * np.fft.rfftfreq(size, 5e-4)
    response = independent_response(np.maximum(omega, 1e-9), "strip")
    for name in ("q", "n_z"):
        reference = np.fft.irfft(np.fft.rfft(gust) * response[name], size)[:timepts.size]
        error = np.abs(mine[name] - reference).max() / np.abs(reference).max()
        assert error < 1e-2, (name, error)  # 5e-3 (q) and 3e-3 (n_z) at this step


def test_strip_theory_alleviates_against_the_textbook_baseline(baselines):
    """The independent model's finding: 2-D lags alleviate n_z by about 11 % against the delayed baseline."""
    scale = baselines.length_scale_dryden
    base = independent_rms("quasisteady_alpha_dot", scale)["n_z"]
    strip = independent_rms("strip", scale)["n_z"] / base
    lift_lags = independent_rms("strip_lift_lags", scale)["n_z"] / base
    assert 0.85 < strip < 0.93
    assert strip < lift_lags < 0.95  # the downwash of the lagged lift alleviates further


def test_the_papers_downwash_takes_back_the_lift_lags_alleviation(baselines):
    """What docs/guide/gusts-and-turbulence.md says of the package's models.

    The finite wing's and tail's lift lags alone alleviate n_z against the
    textbook baseline, less than 2-D strip theory (a finite wing's lift
    builds up faster); the paper's unsteady downwash of the gust then takes
    that alleviation back.
    """
    ratios = {name: row.ratios["rms_dryden/quasisteady_alpha_dot"]["n_z"]
              for name, row in baselines.models.items()}
    strip_lift_lags = (independent_rms("strip_lift_lags", baselines.length_scale_dryden)["n_z"]
                       / independent_rms("quasisteady_alpha_dot",
                                         baselines.length_scale_dryden)["n_z"])
    assert strip_lift_lags < ratios["lift_lags_alpha_dot"] < 0.97
    assert ratios["unsteady"] > ratios["lift_lags_alpha_dot"] + 0.03
    assert abs(ratios["unsteady"] - 1) < 0.01


def test_the_gust_form_of_the_ring_concentrates_the_shed_vorticity():
    """What the guide says of the gust downwash: Eq. 13 superposed over the gust's angle is smoother.

    Reference: the package's alpha downwash (Eq. 16-17, the fit of Eq. 13)
    driven by the wing's gust effective angle, the Duhamel superposition of
    Eq. 9 with each increment of circulation shed when it grows, against the
    gust blocks' own downwash (the ring with the whole gust circulation in
    its first shed vortex). Airframe held, a step in w_gust.
    """
    fits = us.fit_aerodynamics(AIRCRAFT)
    gust = gust_blocks(us.fit_gust_penetration(AF.wing_tail_geometry()), LD.downwash_gradient,
                       time_base=AIRCRAFT.time_base)
    ring = connect_blocks(gust, ["w_gust"], ["eps_gust", "alpha_g_w", "alpha_g_t"], "ring")[0, :]
    alpha_blocks = [b for b in downwash_tail_blocks(
        fits.constants, fits.ei.model, LD.tail_lift_slope, LD.downwash_gradient,
        unsteady_downwash=True, downwash_pole=True, unsteady_tail=True,
        time_base=AIRCRAFT.time_base) if set(b.output_labels) & {"eps", "ei", "eps_regular"}]
    driven = [control.ss(b.A, b.B, b.C, b.D, states=list(b.state_labels), name=b.name,
                         inputs=["alpha_g_w" if n == "alpha" else n for n in b.input_labels],
                         outputs=list(b.output_labels)) for b in alpha_blocks]
    angle = [b for b in gust if b.output_labels[0] in ("alpha_gust", "alpha_g_w")]
    superposed = connect_blocks(angle + driven, ["w_gust"], ["eps"], "superposed")
    timepts = np.linspace(0.0, 4 * TAU, 4001)
    early = timepts < TAU
    swing = {}
    for name, sys in (("ring", ring), ("superposed", superposed)):
        eps = control.forced_response(sys, timepts, U * np.ones_like(timepts)).outputs
        eps = eps / LD.downwash_gradient  # per steady downwash
        assert eps[-1] == pytest.approx(1.0, abs=0.05)
        swing[name] = (eps[early].min(), eps[early].max())
    assert swing["ring"][0] < -1.5 and swing["ring"][1] > 1.9  # "about twice the steady downwash"
    assert swing["ring"][0] < swing["superposed"][0] - 0.2
    assert swing["ring"][1] > swing["superposed"][1] + 0.2


def test_superposed_row_against_the_exact_kernels(baselines):
    """The superposed gust downwash's RMS ratios against the textbook baseline, with exact kernels.

    Measured: the row (fitted lag states) 0.976 (n_z) and 1.077 (q); the exact
    kernels 0.983 and 1.101 (4001 points suffice: 8001 change them by 1e-6).
    Tolerance: the lag states' fits of Eq. 12-16 and of ``E``, whose frequency
    responses differ from the exact ones by up to 3 % (n_z) and 7 % (q) in
    the fits' band (checked here; the default ring model differs by 25 % and
    52 %, so the exact model is the superposed one).
    """
    scale = baselines.length_scale_dryden
    base = independent_rms("quasisteady_alpha_dot", scale)
    exact = independent_rms("exact_superposed", scale, points=4001)
    row = baselines.models["unsteady_superposed"].ratios["rms_dryden/quasisteady_alpha_dot"]
    assert row["n_z"] == pytest.approx(exact["n_z"] / base["n_z"], abs=0.01)
    assert row["q"] == pytest.approx(exact["q"] / base["q"], abs=0.03)
    omega = np.logspace(-2, np.log10(0.5 * 2 * U / AF.wing_chord), 40)
    mine = independent_response(omega, "exact_superposed")
    for aero, bounds in ((BASELINE_MODELS["unsteady_superposed"], (0.07, 0.03)),
                         (BASELINE_MODELS["unsteady"], (0.4, 0.2))):
        sys = us.longitudinal_model(AIRCRAFT, aero, gust=True, outputs=["q", "n_z"])
        package = sys.frequency_response(omega).complex[:, sys.input_labels.index("w_gust")]
        errors = [np.max(np.abs(package[i] - mine[n]) / np.abs(mine[n]))
                  for i, n in enumerate(("q", "n_z"))]
        if aero.gust_downwash == "superposed":
            assert errors[0] < bounds[0] and errors[1] < bounds[1], errors
        else:
            assert errors[0] > bounds[0] and errors[1] > bounds[1], errors


def test_the_superposed_downwash_takes_back_less_of_the_lift_lags_alleviation(baselines):
    """What the guide says: n_z between the lift lags alone and the ring on every measure; less q."""
    models = baselines.models
    for measure in ("rms_dryden", "rms_von_karman", "peak_part23"):
        key = f"{measure}/quasisteady_alpha_dot"
        lags, superposed, ring = (models[name].ratios[key]["n_z"] for name in
                                  ("lift_lags_alpha_dot", "unsteady_superposed", "unsteady"))
        assert lags < superposed < ring, (measure, lags, superposed, ring)
    assert models["unsteady_superposed"].ratios["rms_dryden/quasisteady_alpha_dot"]["q"] < (
        models["unsteady"].ratios["rms_dryden/quasisteady_alpha_dot"]["q"] - 0.03)
