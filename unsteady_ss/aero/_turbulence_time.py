"""Turbulence time histories: seeded Dryden and von Kármán gust velocities in the frozen field.

The gust field ``w_g(x)`` (and ``v_g(x)``) is frozen and flown through at the
airspeed ``U``: a sample at time ``t`` is the field at ``x = U t``. The
samples are drawn with exactly the covariance of the continuous process at
the sample points, so that their variance is ``sigma^2`` at any sample time
and their spectrum is the continuous one (Eq. T2, T3) folded about the
Nyquist frequency, as sampling folds it.

Equations used below (numbered for the comments on the implementing lines):

(H1) Autocorrelations ``R(xi) = E[w(x) w(x + xi)]`` of the spectra of
     :mod:`unsteady_ss.aero._turbulence` (their cosine transforms,
     ``Phi(omega) = (2/pi) int_0^inf R(U t) cos(omega t) dt``), with
     ``xi >= 0``:

     Dryden (MIL-F-8785C): ``R(xi) = sigma^2 (1 - xi / (2 L)) exp(-xi / L)``;

     von Kármán (MIL-F-8785C; Hoblit 1988, Eq. 2.28), with
     ``z = xi / (a L)`` and the ``a`` of Eq. T3:

     .. math:: R(\\xi) = \\sigma^2 \\frac{2^{2/3}}{\\Gamma(1/3)}
               \\Big[z^{1/3} K_{1/3}(z) - \\frac{z^{4/3}}{2} K_{2/3}(z)\\Big],

     ``K`` the modified Bessel functions of the second kind (``R(0) =
     sigma^2``). The lateral component ``v`` has the same forms (MIL-F-8785C
     writes them with ``L_v``; pass that scale length).

(H2) Circulant embedding (Dietrich & Newsam 1997): the lags
     ``r_k = R(U k dt)``, ``k = 0 ... M``, mirrored into a circulant of size
     ``m = 2 M``, ``c = (r_0, ..., r_M, r_(M-1), ..., r_1)``, have the
     eigenvalues ``lambda = FFT(c)``. If none is negative,
     ``y = FFT(sqrt(lambda / m) (z_1 + i z_2))`` with independent standard
     normal ``z_1, z_2`` has real and imaginary parts that are two
     independent stationary sequences with covariance ``r_k`` exactly: the
     first ``N`` samples of the real part are ``w``, of the imaginary part
     ``v`` (``w`` is the same whether or not ``v`` is asked for). ``M``
     starts at ``N - 1`` and doubles until the smallest eigenvalue is above
     ``-EMBEDDING_RTOL`` times the largest (those are set to 0).

(H3) The shaping filters (:func:`~unsteady_ss.dryden_filter`,
     :func:`~unsteady_ss.von_karman_filter`) take white noise of intensity
     ``pi`` (autocorrelation ``pi delta(t)``, one-sided PSD 1 per rad/s,
     Eq. T4). Driven by samples held over each step ``dt`` (zero-order
     hold), the samples need the variance ``pi / dt`` (not 1, which gives
     RMS values ``sqrt(pi / dt)`` times too small), and the filter's output
     variance is then ``sigma^2 (1 + O(dt U / L))``.

(H4) The rolling gust ``p_g`` (Eq. R1 of :mod:`unsteady_ss.aero._rotary_gust`,
     with this ``sigma`` and ``L`` as ``sigma_w``, ``L_w``: isotropic
     turbulence) has the autocorrelation ``sigma_p^2 exp(-|t| / tau_p)``,
     ``sigma_p^2 = Phi_p(0) pi / (2 tau_p)``: sampled exactly by the
     first-order recursion ``p_0 = sigma_p z_0``, ``p_k = a p_(k-1) + sigma_p
     sqrt(1 - a^2) z_k``, ``a = exp(-dt / tau_p)``, from standard normal
     ``z_k`` drawn after those of (H2) (so ``w`` and ``v`` do not change).

(H5) The yawing gust ``r_g = G_r v_g`` (Eq. R2): the periodic sequence of
     (H2) whose imaginary part is ``v``, filtered on its DFT grid,
     ``r = IDFT(G_r(i omega_k) DFT(v))`` (``omega_k`` the grid's signed
     frequencies; ``G_r`` made real at the Nyquist bin), and its first
     ``N`` samples kept: stationary and exactly as correlated with ``v`` as
     the grid's ``G_r`` says; its spectrum is ``|G_r|^2`` times the folded
     ``Phi_v``, which is Eq. R2 well below the Nyquist frequency.

References
----------
.. [1] MIL-F-8785C (1980), sec. 3.7: the spectra and their scale lengths.
.. [2] F. M. Hoblit, *Gust Loads on Aircraft: Concepts and Applications*,
   AIAA (1988), sec. 2.4: the von Kármán correlation functions.
.. [3] C. R. Dietrich and G. N. Newsam, "Fast and exact simulation of
   stationary Gaussian processes through circulant embedding of the
   covariance matrix", SIAM J. Sci. Comput. 18(4), 1088-1107 (1997).
"""

from __future__ import annotations

import control
import numpy as np
from scipy import fft, signal, special

from .._validation import as_choice, as_int, as_names, as_uniform_times, uniform_step
from ._rotary_gust import checked_span, roll_gust_kernel, rotary_gust_lags
from ._turbulence import TURBULENCE_MODELS, VON_KARMAN_CONSTANT, checked_scalars

__all__ = [
    "EMBEDDING_RTOL",
    "MAX_EMBEDDING",
    "TURBULENCE_COMPONENTS",
    "turbulence",
]

#: Gust components of :func:`turbulence` and their output names: vertical, lateral,
#: and the rolling and yawing gusts (Eq. H4, H5).
TURBULENCE_COMPONENTS = {"w": "w_gust", "v": "v_gust", "p": "p_gust", "r": "r_gust"}
#: Negative eigenvalues of the circulant (Eq. H2) down to this fraction of
#: the largest are rounding or the far tail of the correlation and are set to 0.
EMBEDDING_RTOL = 1e-10
#: Largest half-size ``M`` of the circulant (Eq. H2): 2^23, an FFT of 16.8
#: million points (270 MB); a step far below ``L / U`` needs a long circulant.
MAX_EMBEDDING = 2**23


def _autocorrelation(lag, sigma, length_scale, model):
    """``R(xi)`` of Eq. H1 at distances ``xi = lag >= 0`` [m]."""
    if model == "dryden":
        x = lag / length_scale
        return sigma**2 * (1.0 - 0.5 * x) * np.exp(-x)  # (H1)
    z = lag / (VON_KARMAN_CONSTANT * length_scale)
    with np.errstate(invalid="ignore"):  # z = 0: the limit R(0) = sigma^2
        r = (z ** (1.0 / 3.0) * special.kv(1.0 / 3.0, z)
             - 0.5 * z ** (4.0 / 3.0) * special.kv(2.0 / 3.0, z))
    r = np.where(z == 0.0, special.gamma(1.0 / 3.0) / 2.0 ** (2.0 / 3.0), r)
    return sigma**2 * 2.0 ** (2.0 / 3.0) / special.gamma(1.0 / 3.0) * r  # (H1)


def _circulant_eigenvalues(n, step, sigma, length_scale, model):
    """Eigenvalues of the smallest circulant of Eq. H2 that has none negative."""
    half = max(n - 1, 1)
    while True:
        r = _autocorrelation(step * np.arange(half + 1), sigma, length_scale, model)
        eig = fft.fft(np.concatenate([r, r[-2:0:-1]])).real  # (H2)
        if eig.min() >= -EMBEDDING_RTOL * eig.max():
            return np.maximum(eig, 0.0)
        if 2 * half > MAX_EMBEDDING:
            raise ValueError(
                f"timepts: a step of {step:g} m of flight is too fine for the scale length "
                f"{length_scale:g} m to embed the correlation in {MAX_EMBEDDING} lags; use a "
                "coarser step or a shorter record")
        half *= 2


def _roll_gust(rng, n, dt, sigma, length_scale, airspeed, span):
    """``n`` samples of ``p_g`` at the step `dt` (Eq. H4)."""
    tau_p = rotary_gust_lags(airspeed, span)[0]  # (R1)
    sigma_p = np.sqrt(roll_gust_kernel(0.0, sigma, length_scale, airspeed, span) * np.pi
                      / (2.0 * tau_p))  # (R1): its variance
    a = np.exp(-dt / tau_p)
    z = rng.standard_normal(n) * sigma_p
    z[1:] *= np.sqrt(-np.expm1(-2.0 * dt / tau_p))  # sqrt(1 - a^2)
    return signal.lfilter([1.0], [1.0, -a], z)  # (H4): p_k = a p_(k-1) + ...


def _yaw_gust(v, dt, airspeed, span):
    """``r_g`` of the periodic ``v`` (Eq. H5), the whole period."""
    omega = 2.0 * np.pi * fft.fftfreq(v.size, dt)
    tau_r = rotary_gust_lags(airspeed, span)[1]  # (R2)
    g = (1j * omega / airspeed) / (1.0 + 1j * tau_r * omega)  # (R2): G_r(i omega)
    g[v.size // 2] = g[v.size // 2].real  # a real filter at the Nyquist bin (an even period)
    return fft.ifft(g * fft.fft(v)).real  # (H5)


def turbulence(timepts, sigma, length_scale, airspeed, *, model="dryden", components=("w",),
               seed=None, span=None):
    """Generate seeded turbulence velocities (Dryden or von Kármán) in the frozen field.

    Parameters
    ----------
    timepts : array_like
        Uniformly spaced times [s], at least 2.
    sigma : float
        RMS gust velocity [m/s], >= 0 (0: still air, zeros).
    length_scale : float
        Scale length ``L`` [m] of the MIL-F-8785C forms (Eq. T2, T3).
    airspeed : float
        True airspeed [m/s]: the field is flown through at ``x = U t``.
    model : {"dryden", "von_karman"}
        The spectrum (Eq. T2 or T3), exact: not a rational approximation.
    components : sequence of {"w", "v", "p", "r"}
        Vertical (output ``w_gust``, positive up) and lateral (``v_gust``)
        velocities, independent, with the same ``sigma`` and ``L``; the
        rolling gust ``p_gust`` [rad/s] (independent of both, Eq. H4) and
        the yawing gust ``r_gust`` [rad/s] (``v_gust``'s rate, Eq. H5), the
        rotary gusts of MIL-F-8785C (:func:`~unsteady_ss.roll_gust_psd`,
        :func:`~unsteady_ss.yaw_gust_psd`; isotropic: ``sigma_w = sigma_v``).
    seed : int, optional
        Seed of ``numpy.random.default_rng`` (>= 0); None: fresh entropy.
        The same seed gives the same ``w_gust`` and ``v_gust`` whatever
        `components`.
    span : float, optional
        Wing span ``b`` [m], required for ``"p"`` and ``"r"``.

    Returns
    -------
    control.TimeResponseData
        ``.time`` the `timepts`, ``.outputs`` shape ``(len(components), N)``
        [m/s or rad/s], ``.output_labels`` those of
        :data:`TURBULENCE_COMPONENTS`, in the order of `components`. The
        samples of ``w`` and ``v`` (and ``p``) are a Gaussian sequence with
        exactly the covariance of the continuous process at the sample points
        (Eq. H1-H2, H4): variance ``sigma^2``, spectrum Eq. T2 / T3 folded about
        the Nyquist frequency; ``r`` is ``v`` filtered on the DFT grid (Eq. H5).

    Raises
    ------
    TypeError, ValueError
        For `timepts` that are not uniform, a scalar out of the range of
        :func:`~unsteady_ss.turbulence_psd`, an unknown `model` or
        component, a bad `seed`, no (or a bad) `span` for ``"p"`` or ``"r"``,
        or a step so fine against ``L / U`` that the correlation does not fit
        :data:`MAX_EMBEDDING` lags.

    See Also
    --------
    unsteady_ss.turbulence_psd : the spectra.
    unsteady_ss.dryden_filter : the shaping filter, driven by white noise.
    unsteady_ss.turbulence_rms : RMS responses without a simulation.

    Notes
    -----
    The package's shaping filters take white noise of intensity ``pi``
    (autocorrelation ``pi delta(t)``, one-sided PSD 1 per rad/s, Eq. T4):
    to drive one yourself with samples held over each step ``dt``, give
    them the variance ``pi / dt``; unit-variance samples give RMS values
    ``sqrt(pi / dt)`` times too small. This generator needs no filter.

    To fly any gust model through the turbulence, put ``w_gust`` on the
    model's input of that name (the other inputs at 0) and simulate, with
    ``control.forced_response`` (below) or :func:`unsteady_ss.simulate`
    (``simulate(A, B[:, [j]], C, D[:, [j]], w, dt)`` for the column ``j``
    of ``w_gust``). Both hold the input linear between samples: sample
    several times faster than the fastest mode the gust excites.

    Examples
    --------
    >>> import numpy as np, unsteady_ss as us
    >>> t = np.arange(0.0, 600.0, 0.05)
    >>> gust = us.turbulence(t, 3.0, 533.0, 73.2, seed=1)
    >>> gust.output_labels, gust.outputs.shape
    (['w_gust'], (1, 12000))

    The Navion in this turbulence (``control.forced_response``):

    >>> import control
    >>> sys = us.longitudinal_model(us.navion(), "quasisteady", gust=True)
    >>> u = np.zeros((sys.ninputs, t.size))
    >>> u[sys.input_labels.index("w_gust")] = gust.outputs[0]
    >>> response = control.forced_response(sys, t, u)
    >>> n_z = response.outputs[sys.output_labels.index("n_z")]
    >>> bool(0.5 < n_z.std() / us.turbulence_rms(sys, 3.0, 533.0, outputs="n_z").rms["n_z"] < 1.5)
    True
    """
    timepts = as_uniform_times(timepts, "timepts", nonnegative=False)
    sigma, tau = checked_scalars(sigma, length_scale, airspeed)
    as_choice(model, "model", TURBULENCE_MODELS)
    names = as_names(components, "components", tuple(TURBULENCE_COMPONENTS), nonempty=True)
    rotary = {"p", "r"} & set(names)
    if rotary and span is None:
        raise ValueError(f"span must be given (the wing span [m]) for the components "
                         f"{sorted(rotary)}")
    span = checked_span(span) if rotary else None
    rng = np.random.default_rng(None if seed is None else as_int(seed, "seed", minimum=0))
    n, dt = timepts.size, uniform_step(timepts)
    step = dt * length_scale / tau  # metres of flight per sample (U dt)
    out = np.zeros((len(names), n))
    if sigma > 0.0:
        eig = _circulant_eigenvalues(n, step, sigma, length_scale, model)
        noise = rng.standard_normal((2, eig.size))
        y = fft.fft(np.sqrt(eig / eig.size) * (noise[0] + 1j * noise[1]))  # (H2)
        parts = {"w": y.real[:n], "v": y.imag[:n]}
        if "r" in names:
            parts["r"] = _yaw_gust(y.imag, dt, length_scale / tau, span)[:n]  # (H5)
        if "p" in names:
            parts["p"] = _roll_gust(rng, n, dt, sigma, length_scale, length_scale / tau,
                                    span)  # (H4)
        out = np.array([parts[k] for k in names])
    return control.TimeResponseData(
        timepts, out, output_labels=[TURBULENCE_COMPONENTS[k] for k in names], issiso=False,
        title=f"{model} turbulence, sigma {sigma:g} m/s, L {length_scale:g} m",
        sysname="turbulence")
