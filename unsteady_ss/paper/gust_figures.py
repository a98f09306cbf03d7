"""Data behind the gust figures and ``results.json["gust"]`` (computing only).

Each function returns a frozen record (:class:`unsteady_ss._record.Record`);
the plots are in :mod:`unsteady_ss.paper.gust_plotting`, and the JSON and
its schema are derived from the records' fields
(:mod:`unsteady_ss.paper.results`).

The Navion study compares ``longitudinal_model(ac, "unsteady", gust=True)``
with its quasi-steady twin: frequency responses of ``q`` and ``n_z`` per
``w_gust``, RMS values in light, moderate and severe Dryden turbulence at
the aircraft's altitude (MIL-F-8785C), each computed two ways, and the peaks
of the response to the discrete gust of 14 CFR 23.333(c) (a ``1 - cos``
gust 25 mean geometric chords (S/b) long, ``U_de`` = 50 ft/s EAS at ``V_C``; the Navion's
240 ft/s is taken as ``V_C``), beside the load factor of the Pratt formula
of 14 CFR 23.341(c).
"""

from __future__ import annotations

from collections.abc import Mapping

import control
import numpy as np

from .._defaults import EI_BAND
from .._record import Record, not_written
from .._validation import as_frequencies, as_instance, as_int, as_keys, as_positive_scalar
from ..aero import (
    VON_KARMAN_BAND,
    duhamel,
    kussner,
    turbulence_psd,
    von_karman_error,
    von_karman_filter,
)
from ..aircraft import (
    TURBULENCE_SEVERITIES,
    Aircraft,
    discrete_gust_response,
    longitudinal_model,
    navion,
    part23_discrete_gust,
    pratt_load_factor,
    response_psd,
    turbulence_rms,
    turbulence_scales,
)
from ..lti import fit_exponentials

__all__ = [
    "GUST_OUTPUTS",
    "DiscreteGustData",
    "GustBodeData",
    "GustChannel",
    "GustResults",
    "KussnerFigureData",
    "KussnerFitRow",
    "TurbulenceCase",
    "TurbulenceFigureData",
    "VonKarmanRMS",
    "discrete_gust_data",
    "gust_bode_data",
    "gust_results",
    "kussner_figure_data",
    "turbulence_figure_data",
    "valid_band",
]

#: Outputs of the Navion gust study: pitch rate [rad/s] and load factor [g].
GUST_OUTPUTS = ("q", "n_z")
#: Exponential terms of the Küssner fits shown (fitted on KUSSNER_FIT_WINDOW).
KUSSNER_FIT_TERMS = (1, 2, 3, 4)
#: Window [half-chords] and samples of the Küssner fits.
KUSSNER_FIT_WINDOW = 100.0
KUSSNER_FIT_SAMPLES = 801
# Samples of the discrete-gust responses and their length [s].
_GUST_SAMPLES = 2001
_GUST_DURATION = 3.0
# Frequency grid of the Bode and PSD figures [rad/s].
_OMEGA = (1e-2, 1e3, 200)
# The models of the gust study, the keys of the ``models`` arguments.
_GUST_MODELS = ("unsteady", "quasisteady")


def _gust_omega(omega):
    """`omega` [rad/s] of the gust figures: 1-D, finite, > 0, increasing (default grid).

    The phase is unwrapped along `omega`, so an unsorted grid would give
    another (wrong) phase; a frequency <= 0 has no place on the log axes.
    """
    if omega is None:
        return np.geomspace(*_OMEGA)
    return as_frequencies(omega, "omega", increasing=True)


def _gust_models(models):
    """`models` checked: a mapping of exactly :data:`_GUST_MODELS` to models with ``w_gust``."""
    as_keys(as_instance(models, "models", Mapping, f"a dict of {list(_GUST_MODELS)} to models"),
            "models", _GUST_MODELS, _GUST_MODELS)
    for key in _GUST_MODELS:
        labels = getattr(models[key], "input_labels", None)
        if labels is None or "w_gust" not in labels:
            raise ValueError(f"models[{key!r}] must be a model with the input 'w_gust' "
                             "(longitudinal_model(..., gust=True))")
    return {key: models[key] for key in _GUST_MODELS}


class KussnerFitRow(Record):
    """One exponential fit of Küssner's function ``1 - sum a_i exp(-b_i s)``.

    Attributes
    ----------
    n_terms : int
        Exponential terms of the fit.
    amplitudes, rates : ndarray
        ``a_i``; ``b_i`` [per half-chord].
    max_error, rms_error : float
        Against the exact function at the fit's samples (uniform on the
        window; between the first samples, where ``psi`` rises like
        ``sqrt(2 s)/pi``, the error is larger).

    See Also
    --------
    kussner_figure_data : The fits of 1 to 4 terms.
    unsteady_ss.fit_exponentials : The fit.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss.paper.gust_figures import KussnerFitRow
    >>> row = KussnerFitRow(1, np.array([1.0]), np.array([0.26]), 0.18, 0.03)
    >>> row.to_dict()["rates"]
    [0.26]
    """

    n_terms: int
    amplitudes: np.ndarray
    rates: np.ndarray
    max_error: float
    rms_error: float


class KussnerFigureData(Record):
    """Küssner's function: exact, the classical approximations and fits.

    Attributes
    ----------
    s : ndarray
        Half-chords since the gust front reached the leading edge.
    exact, sears_sparks, jones : ndarray
        ``psi(s)`` (:func:`unsteady_ss.kussner`, three methods).
    approximation_max_error : dict of str to float
        ``"sears_sparks"``, ``"jones"``: max error against exact on `s`.
    fit_window : float
        ``0 <= s <= fit_window`` of the fits.
    fits : tuple of KussnerFitRow
        1 to 4 terms.

    See Also
    --------
    kussner_figure_data : Compute it.
    unsteady_ss.kussner : Küssner's function.
    unsteady_ss.paper.gust_plotting.plot_kussner : Draw it.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.gust_figures import KussnerFigureData, KussnerFitRow
    >>> s = np.linspace(0.0, 20.0, 41)
    >>> exact, jones = us.kussner(s), us.kussner(s, method="jones")
    >>> data = KussnerFigureData(
    ...     s=s, exact=exact, sears_sparks=us.kussner(s, method="sears_sparks"), jones=jones,
    ...     approximation_max_error={"jones": float(np.max(np.abs(jones - exact)))},
    ...     fit_window=20.0, fits=(KussnerFitRow(2, [0.5, 0.5], [0.13, 1.0], 0.08, 0.02),))
    >>> round(data.approximation_max_error["jones"], 2), len(data.to_dict()["fits"])
    (0.08, 1)
    """

    s: np.ndarray
    exact: np.ndarray
    sears_sparks: np.ndarray
    jones: np.ndarray
    approximation_max_error: dict[str, float]
    fit_window: float
    fits: tuple[KussnerFitRow, ...]


def kussner_figure_data(s_max=KUSSNER_FIT_WINDOW, samples=KUSSNER_FIT_SAMPLES):
    """Compute Küssner's function exact, approximated (Sears-Sparks, Jones) and fitted.

    Parameters
    ----------
    s_max : float
        Window of the curves and fits [half-chords], > 0.
    samples : int
        Uniform samples of the window, >= 2.

    Returns
    -------
    KussnerFigureData
        The curves on ``s`` and the fits of 1 to 4 terms with their errors.

    Raises
    ------
    ValueError, TypeError
        For an `s_max` that is not positive or fewer than 2 `samples`.
    RuntimeError
        If a fit fails (e.g. samples too sparse for its fastest rate).

    See Also
    --------
    unsteady_ss.kussner : Küssner's function.
    unsteady_ss.fit_exponentials : The fits.
    unsteady_ss.paper.gust_plotting.plot_kussner : Draw it.

    Examples
    --------
    >>> from unsteady_ss.paper.gust_figures import kussner_figure_data
    >>> data = kussner_figure_data(s_max=20.0, samples=401)
    >>> [round(row.max_error, 3) for row in data.fits]
    [0.184, 0.078, 0.033, 0.006]
    """
    s_max = as_positive_scalar(s_max, "s_max")
    s = np.linspace(0.0, s_max, as_int(samples, "samples", minimum=2))
    exact = kussner(s)
    approx = {m: kussner(s, method=m) for m in ("sears_sparks", "jones")}
    fits = []
    for n in KUSSNER_FIT_TERMS:
        fit = fit_exponentials(s, exact, n, final_value=1.0, initial_value=0.0)
        if not fit.success:
            raise RuntimeError(f"the {n}-term Küssner fit failed: {fit.message}")
        fits.append(KussnerFitRow(n, fit.model.amplitudes, fit.model.rates, fit.max_error,
                                  fit.rms_error))
    return KussnerFigureData(
        s=s, exact=exact, sears_sparks=approx["sears_sparks"], jones=approx["jones"],
        approximation_max_error={m: float(np.max(np.abs(v - exact))) for m, v in approx.items()},
        fit_window=float(s_max), fits=tuple(fits))


class GustChannel(Record):
    """One output per ``w_gust``: magnitude [unit per m/s] and phase [deg].

    Attributes
    ----------
    magnitude : ndarray
        ``|H(i omega)|`` [output unit per m/s].
    phase_deg : ndarray
        Unwrapped phase [deg].

    See Also
    --------
    gust_bode_data : The channels of both models.
    unsteady_ss.ChannelResponse : Any channel of any model.

    Examples
    --------
    >>> import numpy as np
    >>> from unsteady_ss.paper.gust_figures import GustChannel
    >>> GustChannel(np.array([0.01, 0.02]), np.array([-10.0, -20.0])).to_dict()
    {'magnitude': [0.01, 0.02], 'phase_deg': [-10.0, -20.0]}
    """

    magnitude: np.ndarray
    phase_deg: np.ndarray


class GustBodeData(Record):
    """Frequency responses per ``w_gust`` of both models.

    Attributes
    ----------
    omega : ndarray
        [rad/s].
    unsteady, quasisteady : dict of str to GustChannel
        Per output of :data:`GUST_OUTPUTS`.
    nstates : dict of str to int
        States of each model.
    valid_band : ndarray or None
        ``(0, omega_max)`` [rad/s]: the frequencies the models hold at
        (see :func:`gust_bode_data`), None if not known (kept in memory
        only: a record read from ``results.json`` has None).

    See Also
    --------
    gust_bode_data : Compute it.
    unsteady_ss.paper.gust_plotting.plot_gust_bode : Draw it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_figures import GustBodeData
    >>> [f.name for f in dataclasses.fields(GustBodeData)][:4]
    ['omega', 'unsteady', 'quasisteady', 'nstates']
    """

    omega: np.ndarray
    unsteady: dict[str, GustChannel]
    quasisteady: dict[str, GustChannel]
    nstates: dict[str, int]
    valid_band: np.ndarray | None = not_written(default=None)


def _channels(sys, omega):
    h = np.asarray(sys(1j * omega)).reshape(sys.noutputs, sys.ninputs, omega.size)
    col = sys.input_labels.index("w_gust")
    out = {}
    for k in GUST_OUTPUTS:
        r = h[sys.output_labels.index(k), col]
        out[k] = GustChannel(np.abs(r), np.degrees(np.unwrap(np.angle(r))))
    return out


def valid_band(aircraft):
    """Give the frequencies [rad/s] at which the models of `aircraft` hold: ``(0, omega_max)``.

    The models are low-reduced-frequency models: the tail's Ei-term lag
    states are fitted on ``0 <= k <= 0.5`` rad per wing half-chord
    (``EI_BAND``, the band of the paper's Fig. 5; above it Eq. 17's
    ``|C_Lt|`` grows like ``k``), the other lag states (Eq. 12, 15-16 and
    the Küssner fit) on windows of 30 to 100 half-chords, so at ``k``
    of 0.01 to 0.03 and above. Below, every fit meets its quasi-steady
    limit exactly (its final value is fixed). With ``k = omega c / (2 U)``
    that is ``omega <= 0.5 * 2 U / c``.

    Parameters
    ----------
    aircraft : Aircraft
        Its airspeed ``U`` [m/s] and wing chord ``c`` [m].

    Returns
    -------
    ndarray
        ``(0.0, omega_max)`` [rad/s].

    Raises
    ------
    TypeError
        If `aircraft` is not an Aircraft.

    See Also
    --------
    gust_bode_data : Records it for the plot.
    unsteady_ss.fit_aerodynamics : The fits and their band.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> from unsteady_ss.paper.gust_figures import valid_band
    >>> [round(float(w), 1) for w in valid_band(us.navion())]  # 73.2 m/s, c = 1.74 m
    [0.0, 42.1]
    """
    as_instance(aircraft, "aircraft", Aircraft, "an Aircraft")
    speed, chord = aircraft.condition.airspeed, aircraft.airframe.wing_chord
    return np.array([0.0, EI_BAND[1] * 2.0 * speed / chord])


def gust_bode_data(models, omega=None, *, aircraft=None):
    """Compute the frequency responses of ``q`` and ``n_z`` per ``w_gust``.

    Parameters
    ----------
    models : dict
        ``"unsteady"``, ``"quasisteady"`` -> model with input ``w_gust``.
    omega : array_like, optional
        Frequencies [rad/s], > 0 and increasing (default 200 from 0.01 to
        1000).
    aircraft : Aircraft, optional
        The aircraft of `models`: with it the record holds the band the
        models are valid in, :func:`valid_band` (``k = omega c / (2 U)
        <= 0.5``, the reduced-frequency band of the lag-state fits; 42 rad/s
        for the Navion), and the plot is drawn within it.

    Returns
    -------
    GustBodeData
        Magnitude [rad/s or g per m/s] and unwrapped phase [deg] of each
        output and model.

    Raises
    ------
    ValueError, TypeError
        For `models` without exactly those keys, a model without the input
        ``w_gust``, an `omega` that is not positive and increasing, or an
        `aircraft` that is not an Aircraft.

    See Also
    --------
    unsteady_ss.compare_models : Any channel of every model.
    unsteady_ss.paper.gust_plotting.plot_gust_bode : Draw it.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> aircraft = us.navion()
    >>> models = {k: us.longitudinal_model(aircraft, k, gust=True)
    ...           for k in ("unsteady", "quasisteady")}
    >>> from unsteady_ss.paper.gust_figures import gust_bode_data
    >>> data = gust_bode_data(models, omega=np.geomspace(0.1, 100.0, 20))
    >>> dict(data.nstates), data.unsteady["n_z"].magnitude.shape
    ({'unsteady': 32, 'quasisteady': 8}, (20,))
    >>> ratio = data.unsteady["n_z"].magnitude / data.quasisteady["n_z"].magnitude
    >>> bool(ratio[-1] < 1.0)  # the unsteady lift lags: less load at high frequency
    True
    """
    omega, models = _gust_omega(omega), _gust_models(models)
    band = None if aircraft is None else valid_band(aircraft)
    return GustBodeData(omega=omega, unsteady=_channels(models["unsteady"], omega),
                        quasisteady=_channels(models["quasisteady"], omega),
                        nstates={k: int(m.nstates) for k, m in models.items()},
                        valid_band=band)


class TurbulenceCase(Record):
    """RMS responses in one severity of Dryden turbulence.

    Attributes
    ----------
    sigma, length_scale : float
        ``sigma_w`` [m/s] and ``L`` [m] (MIL-F-8785C).
    rms_unsteady, rms_quasisteady : dict of str to float
        Lyapunov (Eq. A3) RMS of each output [rad/s, g].
    rms_ratio : dict of str to float
        Unsteady over quasi-steady.
    two_way_difference : float
        Largest ``|Lyapunov / quadrature - 1|`` over outputs and models.

    See Also
    --------
    turbulence_figure_data : One per severity.
    unsteady_ss.turbulence_rms : The RMS values.

    Examples
    --------
    >>> from unsteady_ss.paper.gust_figures import TurbulenceCase
    >>> case = TurbulenceCase(sigma=3.18, length_scale=533.0, rms_unsteady={"n_z": 0.1},
    ...                       rms_quasisteady={"n_z": 0.11}, rms_ratio={"n_z": 0.91},
    ...                       two_way_difference=7e-13)
    >>> case.to_dict()["rms_ratio"]
    {'n_z': 0.91}
    """

    sigma: float
    length_scale: float
    rms_unsteady: dict[str, float]
    rms_quasisteady: dict[str, float]
    rms_ratio: dict[str, float]
    two_way_difference: float


class VonKarmanRMS(Record):
    """RMS responses in moderate von Kármán turbulence: the exact spectrum and its filters.

    Attributes
    ----------
    sigma, length_scale : float
        ``sigma_w`` [m/s] and ``L`` [m] (MIL-F-8785C, von Kármán).
    rms : dict of (str, str) to float
        ``(model, output)`` -> RMS of the exact spectrum (quadrature, Eq. A2)
        [rad/s, g].
    filter_error : dict of (str, str, str) to float
        ``(filter, model, output)`` -> the filter's RMS over the exact one,
        minus 1; filters ``"handbook_3"`` (MIL-HDBK-1797) and ``"fit_1"``
        ... ``"fit_6"``.

    See Also
    --------
    turbulence_figure_data : Computes it.
    unsteady_ss.turbulence_rms : The RMS values and the filters' errors.

    Examples
    --------
    >>> from unsteady_ss.paper.gust_figures import VonKarmanRMS
    >>> case = VonKarmanRMS(sigma=3.18, length_scale=762.0, rms={("unsteady", "n_z"): 0.2},
    ...                     filter_error={("handbook_3", "unsteady", "n_z"): -0.14})
    >>> case.to_dict()["filter_error"]
    {'handbook_3/unsteady/n_z': -0.14}
    """

    sigma: float
    length_scale: float
    rms: dict[tuple[str, str], float]
    filter_error: dict[tuple[str, str, str], float]


class TurbulenceFigureData(Record):
    """Spectra, response PSDs and RMS values of the Navion in turbulence.

    Attributes
    ----------
    omega : ndarray
        [rad/s].
    altitude, airspeed : float
        [m], [m/s].
    input_psd : dict of str to ndarray
        ``"dryden"``, ``"von_karman"`` (exact) and ``"von_karman_handbook"``
        (the third-order filter's ``|H|^2``), moderate turbulence
        [(m/s)^2 per rad/s].
    response_psd : dict of str to dict of str to ndarray
        Model -> output -> PSD in moderate Dryden turbulence.
    cases : dict of str to TurbulenceCase
        Per severity.
    von_karman_max_db : dict of str to float
        Max PSD error [dB] on the band of each approximation:
        ``"handbook"`` and ``"fit_1"`` ... ``"fit_6"``.
    von_karman_band : ndarray
        ``(x_low, x_high)`` of ``x = L omega / U``.
    von_karman : VonKarmanRMS
        RMS values in moderate von Kármán turbulence, exact, and the RMS
        errors of the rational filters.
    valid_band : ndarray or None
        ``(0, omega_max)`` [rad/s], the models' band (:func:`valid_band`):
        the plot shades the response PSD beyond it (the RMS values
        integrate every frequency); not written to JSON.

    See Also
    --------
    turbulence_figure_data : Compute it.
    unsteady_ss.paper.gust_plotting.plot_turbulence : Draw it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_figures import TurbulenceFigureData
    >>> "cases" in [f.name for f in dataclasses.fields(TurbulenceFigureData)]
    True
    """

    omega: np.ndarray
    altitude: float
    airspeed: float
    input_psd: dict[str, np.ndarray]
    response_psd: dict[str, dict[str, np.ndarray]]
    cases: dict[str, TurbulenceCase]
    von_karman_max_db: dict[str, float]
    von_karman_band: np.ndarray
    von_karman: VonKarmanRMS
    valid_band: np.ndarray | None = not_written(default=None)


def _case(models, scales, airspeed):
    rms = {}
    difference = 0.0
    for key, sys in models.items():
        lyap = turbulence_rms(sys, scales.sigma, scales.length_scale, airspeed,
                              outputs=list(GUST_OUTPUTS), method="filter").rms
        quad = turbulence_rms(sys, scales.sigma, scales.length_scale, airspeed,
                              outputs=list(GUST_OUTPUTS), method="quadrature").rms
        difference = max(difference, max(abs(lyap[k] / quad[k] - 1.0) for k in GUST_OUTPUTS))
        rms[key] = lyap
    return TurbulenceCase(
        sigma=scales.sigma, length_scale=scales.length_scale, rms_unsteady=rms["unsteady"],
        rms_quasisteady=rms["quasisteady"],
        rms_ratio={k: rms["unsteady"][k] / rms["quasisteady"][k] for k in GUST_OUTPUTS},
        two_way_difference=difference)


def _von_karman_case(models, scales, airspeed):
    """The exact von Kármán RMS and each filter's RMS error, per model and output."""
    rms, errors = {}, {}
    filters = [("handbook", 3)] + [("fit", n) for n in range(1, 7)]
    for key, sys in models.items():
        for approximation, order in filters:
            got = turbulence_rms(sys, scales.sigma, scales.length_scale, airspeed,
                                 outputs=list(GUST_OUTPUTS), model="von_karman",
                                 method="filter", approximation=approximation, order=order)
            errors.update({(got.filter, key, k): got.filter_error[k] for k in GUST_OUTPUTS})
        exact = turbulence_rms(sys, scales.sigma, scales.length_scale, airspeed,
                               outputs=list(GUST_OUTPUTS), model="von_karman").rms
        rms.update({(key, k): exact[k] for k in GUST_OUTPUTS})
    return VonKarmanRMS(sigma=scales.sigma, length_scale=scales.length_scale, rms=rms,
                        filter_error=errors)


def turbulence_figure_data(aircraft, models, omega=None):
    """Compute the turbulence spectra, the Navion's response PSDs and RMS values, both models.

    Parameters
    ----------
    aircraft : Aircraft
        With its ``altitude`` (taken as height above ground).
    models : dict
        ``"unsteady"``, ``"quasisteady"`` -> model with input ``w_gust``.
    omega : array_like, optional
        Frequencies [rad/s] of the PSD curves, > 0 and increasing.

    Returns
    -------
    TurbulenceFigureData
        The spectra on `omega`, and RMS values per severity, each computed
        two ways (Lyapunov and quadrature).

    Raises
    ------
    ValueError, TypeError
        For `models` without exactly those keys, a model without the input
        ``w_gust``, or an `omega` that is not positive and increasing.

    See Also
    --------
    unsteady_ss.turbulence_psd : The input spectra.
    unsteady_ss.response_psd, unsteady_ss.turbulence_rms : The responses.
    unsteady_ss.paper.gust_plotting.plot_turbulence : Draw it.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> aircraft = us.navion()
    >>> models = {k: us.longitudinal_model(aircraft, k, gust=True)
    ...           for k in ("unsteady", "quasisteady")}
    >>> from unsteady_ss.paper.gust_figures import turbulence_figure_data
    >>> data = turbulence_figure_data(aircraft, models, omega=np.geomspace(0.1, 100.0, 20))
    >>> sorted(data.cases), round(data.cases["moderate"].rms_ratio["n_z"], 2)
    (['light', 'moderate', 'severe'], 0.92)
    >>> round(data.von_karman_max_db["handbook"], 2), data.cases["severe"].two_way_difference < 1e-9
    (0.48, True)
    """
    omega, models = _gust_omega(omega), _gust_models(models)
    speed, altitude = aircraft.condition.airspeed, aircraft.condition.altitude
    moderate = turbulence_scales(altitude, "moderate")
    karman = turbulence_scales(altitude, "moderate", "von_karman")
    handbook = von_karman_filter(karman.sigma, karman.length_scale, speed)
    input_psd = {
        "dryden": turbulence_psd(omega, moderate.sigma, moderate.length_scale, speed),
        "von_karman": turbulence_psd(omega, karman.sigma, karman.length_scale, speed,
                                     model="von_karman"),
        "von_karman_handbook": np.abs(np.asarray(handbook(1j * omega)).ravel()) ** 2,
    }
    psd = {k: dict(response_psd(m, omega, moderate.sigma, moderate.length_scale, speed,
                                outputs=list(GUST_OUTPUTS)).psd) for k, m in models.items()}
    cases = {sev: _case(models, turbulence_scales(altitude, sev), speed)
             for sev in TURBULENCE_SEVERITIES}
    errors = {"handbook": von_karman_error().max_db}
    errors.update({f"fit_{n}": von_karman_error(order=n, method="fit").max_db
                   for n in range(1, 7)})
    return TurbulenceFigureData(omega=omega, altitude=float(altitude), airspeed=speed,
                                input_psd=input_psd, response_psd=psd, cases=cases,
                                von_karman_max_db=errors,
                                von_karman_band=np.array(VON_KARMAN_BAND),
                                von_karman=_von_karman_case(models, karman, speed),
                                valid_band=valid_band(aircraft))


class DiscreteGustData(Record):
    """Response of both models to the 14 CFR 23.333(c) discrete gust.

    Attributes
    ----------
    gust_length : float
        25 mean geometric chords S/b [m].
    amplitude : float
        Peak gust velocity [m/s TAS] (50 ft/s EAS).
    time, gust : ndarray
        [s], [m/s] (not written to JSON).
    responses : dict of str to dict of str to ndarray
        Model -> output -> response (not written to JSON).
    peaks : dict of str to dict of str to float
        Model -> output -> signed peak (``n_z`` increment [g], ``q`` [rad/s]).
    peak_times : dict of str to dict of str to float
        [s].
    peak_ratio : dict of str to float
        Unsteady over quasi-steady peak, per output.
    pratt_load_factor : float
        ``Delta n = K_g rho_0 U_de V_e a / (2 W/S)`` of 14 CFR 23.341(c),
        with the airplane's normal-force slope ``a`` and the mean geometric
        chord, for comparison [g].
    wing_duhamel_error : float
        The check of the lag states on a 2-D wing held fixed in the same
        gust: ``max |state space with the 4-term fit - Duhamel with the exact
        Küssner function|`` over the peak lift.

    See Also
    --------
    discrete_gust_data : Compute it.
    unsteady_ss.part23_discrete_gust : The gust.
    unsteady_ss.paper.gust_plotting.plot_discrete_gust : Draw it.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_figures import DiscreteGustData
    >>> {"peaks", "pratt_load_factor"} <= {f.name for f in dataclasses.fields(DiscreteGustData)}
    True
    """

    gust_length: float
    amplitude: float
    time: np.ndarray = not_written()
    gust: np.ndarray = not_written()
    responses: dict = not_written()
    peaks: dict[str, dict[str, float]]
    peak_times: dict[str, dict[str, float]]
    peak_ratio: dict[str, float]
    pratt_load_factor: float
    wing_duhamel_error: float


def _wing_duhamel_error(aircraft, fit_row, time, gust):
    """Lag states of a 4-term Küssner fit against Duhamel with the exact function."""
    speed, chord = aircraft.condition.airspeed, aircraft.airframe.wing_chord
    rates = fit_row.rates * 2.0 * speed / chord  # per second (Eq. 11)
    sys = control.ss(np.diag(-rates), (rates / speed).reshape(-1, 1),
                     fit_row.amplitudes.reshape(1, -1),
                     [[(1.0 - fit_row.amplitudes.sum()) / speed]],
                     inputs=["w_gust"], outputs=["CL"])
    lift = control.forced_response(sys, time, gust).outputs
    exact = duhamel(kussner, 2.0 * speed * time / chord, gust / speed)
    return float(np.max(np.abs(lift - exact)) / np.max(np.abs(exact)))


def discrete_gust_data(aircraft, models, kussner_fit):
    """Compute the peaks of ``q`` and ``n_z`` in the 14 CFR 23.333(c) gust, both models.

    Parameters
    ----------
    aircraft : Aircraft
        The aircraft of the models (its speed, chord and wing loading).
    models : dict
        ``"unsteady"``, ``"quasisteady"`` -> model with input ``w_gust``.
    kussner_fit : KussnerFitRow
        The fit used for the 2-D wing check.

    Returns
    -------
    DiscreteGustData
        The responses, their signed peaks [rad/s, g] and peak times [s],
        the Pratt load factor [g] and the 2-D wing check.

    Raises
    ------
    ValueError, TypeError
        For `models` without exactly those keys or a model without the
        input ``w_gust``.

    See Also
    --------
    unsteady_ss.discrete_gust_response : One model in a 1 - cos gust.
    unsteady_ss.pratt_load_factor : The formula of 14 CFR 23.341(c).
    unsteady_ss.paper.gust_plotting.plot_discrete_gust : Draw it.

    Examples
    --------
    >>> import numpy as np
    >>> import unsteady_ss as us
    >>> aircraft = us.navion()
    >>> models = {k: us.longitudinal_model(aircraft, k, gust=True)
    ...           for k in ("unsteady", "quasisteady")}
    >>> from unsteady_ss.paper.gust_figures import KussnerFitRow, discrete_gust_data
    >>> jones = KussnerFitRow(2, np.array([0.5, 0.5]), np.array([0.13, 1.0]), 0.08, 0.02)
    >>> data = discrete_gust_data(aircraft, models, jones)  # the check with R. T. Jones's psi
    >>> round(data.peaks["unsteady"]["n_z"], 2), round(data.pratt_load_factor, 2)
    (2.87, 2.86)
    >>> round(data.peak_ratio["n_z"], 2), data.wing_duhamel_error < 0.1
    (0.9, True)
    """
    models = _gust_models(models)
    setup = part23_discrete_gust(aircraft)  # 14 CFR 23.333(c)
    length, amplitude = setup.length, setup.amplitude
    time = np.linspace(0.0, _GUST_DURATION, _GUST_SAMPLES)
    runs = {k: discrete_gust_response(m, time, amplitude, length, setup.airspeed,
                                      outputs=list(GUST_OUTPUTS)) for k, m in models.items()}
    gust = runs["unsteady"].gust
    return DiscreteGustData(
        gust_length=length, amplitude=float(amplitude), time=time, gust=gust,
        responses={k: r.outputs for k, r in runs.items()},
        peaks={k: r.peaks for k, r in runs.items()},
        peak_times={k: r.peak_times for k, r in runs.items()},
        peak_ratio={k: runs["unsteady"].peaks[k] / runs["quasisteady"].peaks[k]
                    for k in GUST_OUTPUTS},
        pratt_load_factor=pratt_load_factor(aircraft).load_factor,
        wing_duhamel_error=_wing_duhamel_error(aircraft, kussner_fit, time, gust))


class GustResults(Record):
    """``results.json["gust"]``: the Küssner fits and the Navion gust study.

    Attributes
    ----------
    kussner : KussnerFigureData
    bode : GustBodeData
    turbulence : TurbulenceFigureData
    discrete_gust : DiscreteGustData

    See Also
    --------
    gust_results : Compute it.
    unsteady_ss.paper.results.Results : The whole of results.json.

    Examples
    --------
    >>> import dataclasses
    >>> from unsteady_ss.paper.gust_figures import GustResults
    >>> [f.name for f in dataclasses.fields(GustResults)]
    ['kussner', 'bode', 'turbulence', 'discrete_gust']
    """

    kussner: KussnerFigureData
    bode: GustBodeData
    turbulence: TurbulenceFigureData
    discrete_gust: DiscreteGustData


def gust_results(aircraft=None):
    """Compute everything of the gust study for `aircraft` (default the Navion).

    Parameters
    ----------
    aircraft : Aircraft, optional
        With an ``altitude``.

    Returns
    -------
    GustResults

    See Also
    --------
    unsteady_ss.discrete_gust_response : The 1 - cos gust responses of a model.
    unsteady_ss.turbulence_rms : RMS responses in Dryden or von Karman turbulence.
    unsteady_ss.pratt_load_factor : The certification formula, for comparison.

    Examples
    --------
    The unsteady model's peak load factor in the 14 CFR 23.333(c) gust
    against Pratt's formula (the two agree to about 1 %):

    >>> from unsteady_ss.paper.gust_figures import gust_results
    >>> gust = gust_results().discrete_gust
    >>> round(gust.pratt_load_factor, 2)
    2.86
    >>> abs(gust.peaks["unsteady"]["n_z"] / gust.pratt_load_factor - 1) < 0.02
    True
    """
    aircraft = navion() if aircraft is None else aircraft
    models = {k: longitudinal_model(aircraft, k, gust=True) for k in _GUST_MODELS}
    fig = kussner_figure_data()
    return GustResults(kussner=fig, bode=gust_bode_data(models, aircraft=aircraft),
                       turbulence=turbulence_figure_data(aircraft, models),
                       discrete_gust=discrete_gust_data(aircraft, models, fig.fits[-1]))
