"""unsteady_ss: Wells & Queijo (1978) unsteady aerodynamics as state-space models.

Nondimensional time throughout is ``s``, wing half-chords travelled
(:mod:`unsteady_ss.aero._reduced_time`, Eq. 11).

Layers (each imports only the layers below it)
----------------------------------------------
paper           the reproduction: reference data, experiment, figures, main job
aircraft        units, atmosphere, Aircraft + TOML, longitudinal models, analysis
aero            reduced time, Wagner, indicial functions, Duhamel, Ei term, plunge
identification  flight data, the output-error estimator (its options), its results
lti             exponential and rational models, lag states, blocks, simulator
(core)          _validation, _defaults, _timebase, _threads, _frozen

Every public name of the library layers is importable from here; the
``paper`` layer loads only when it is used, e.g. ``import unsteady_ss.paper``,
``from unsteady_ss import experiment`` or ``unsteady_ss.jones_elliptic_wing``
(the names of :data:`_LAZY`).
"""

import importlib

from .aero import (
    JONES_FEHLNER_GEOMETRY,
    JONES_KUSSNER,
    JONES_WAGNER,
    PAPER_CONSTANTS,
    SEARS_SPARKS_KUSSNER,
    EiTermFit,
    GustPenetrationFit,
    PadeDelayFit,
    PlungeModelReport,
    SingularIndicial,
    Singularity,
    WingTailConfiguration,
    WingTailConstants,
    WingTailFit,
    WingTailGeometry,
    constants_fit_errors,
    delay_tail_lift,
    delay_tail_lift_model,
    dryden_filter,
    duhamel,
    ei_term,
    finite_wing_kussner,
    fit_ei_term,
    fit_gust_penetration,
    fit_pade_delay,
    fit_wing_tail_constants,
    gust_downwash_kernel,
    gust_effective_angle,
    half_chord_rate,
    jones_fehlner_example,
    kussner,
    plunge_tail_lift,
    plunge_tail_lift_model,
    pv_kernel_transform,
    reduced_time,
    sears,
    tail_downwash_indicial,
    tail_downwash_kernel,
    tail_downwash_singularity,
    tail_lift_indicial,
    theodorsen,
    time_from_reduced,
    turbulence_psd,
    von_karman_error,
    von_karman_filter,
    wagner,
    wing_lift_indicial,
)
from .aircraft import (
    NAVION_COMPLETE_FILE,
    NAVION_FILE,
    AerodynamicFits,
    Aircraft,
    AlphaDotRecovery,
    Atmosphere,
    ChannelResponse,
    CompressibilityWarning,
    DiscreteGustResponse,
    DuhamelSimulation,
    FitQualityWarning,
    HandlingQualities,
    Mode,
    alpha_dot_derivatives,
    alpha_dot_recovery,
    ParameterModel,
    ModelComparisonData,
    TurbulenceScales,
    compare_models,
    discrete_gust_response,
    fit_aerodynamics,
    frequency_response_data,
    handling_qualities,
    impulse_response_data,
    integrate_longitudinal,
    isa_density,
    longitudinal_model,
    modes_table,
    navion,
    one_minus_cosine_gust,
    read_aircraft,
    short_period_model,
    response_psd,
    standard_atmosphere,
    turbulence_rms,
    turbulence_scales,
    write_aircraft,
)
from .identification import (
    FlightData,
    Nuisance,
    OutputErrorOptions,
    OutputErrorResult,
    output_error,
    read_flight_data,
)
from .lti import (
    TIME_BASES,
    ExponentialFit,
    ExponentialModel,
    RationalModel,
    StateSpaceDescription,
    exponential_statespace,
    fit_exponentials,
    simulate,
    time_base_of,
    vector_fit,
)

__version__ = "0.1.0"

__all__ = [
    "AerodynamicFits",
    "Aircraft",
    "AlphaDotRecovery",
    "Atmosphere",
    "ChannelResponse",
    "CompressibilityWarning",
    "DiscreteGustResponse",
    "DuhamelSimulation",
    "EiTermFit",
    "ExponentialFit",
    "ExponentialModel",
    "FitQualityWarning",
    "FlightData",
    "GustPenetrationFit",
    "HandlingQualities",
    "JONES_FEHLNER_GEOMETRY",
    "JONES_KUSSNER",
    "JONES_WAGNER",
    "Mode",
    "ModelComparisonData",
    "NAVION_COMPLETE_FILE",
    "NAVION_FILE",
    "Nuisance",
    "OutputErrorOptions",
    "OutputErrorResult",
    "PAPER_CONSTANTS",
    "PadeDelayFit",
    "ParameterModel",
    "PlungeModelReport",
    "RationalModel",
    "SEARS_SPARKS_KUSSNER",
    "SingularIndicial",
    "Singularity",
    "StateSpaceDescription",
    "TIME_BASES",
    "TurbulenceScales",
    "WingTailConfiguration",
    "WingTailConstants",
    "WingTailFit",
    "WingTailGeometry",
    "alpha_dot_derivatives",
    "alpha_dot_recovery",
    "compare_models",
    "constants_fit_errors",
    "delay_tail_lift",
    "delay_tail_lift_model",
    "discrete_gust_response",
    "dryden_filter",
    "duhamel",
    "ei_term",
    "exponential_statespace",
    "finite_wing_kussner",
    "fit_aerodynamics",
    "fit_ei_term",
    "fit_exponentials",
    "fit_gust_penetration",
    "fit_pade_delay",
    "fit_wing_tail_constants",
    "frequency_response_data",
    "gust_downwash_kernel",
    "gust_effective_angle",
    "half_chord_rate",
    "handling_qualities",
    "impulse_response_data",
    "integrate_longitudinal",
    "isa_density",
    "jones_fehlner_example",
    "kussner",
    "longitudinal_model",
    "modes_table",
    "navion",
    "one_minus_cosine_gust",
    "output_error",
    "plunge_tail_lift",
    "plunge_tail_lift_model",
    "pv_kernel_transform",
    "read_aircraft",
    "read_flight_data",
    "reduced_time",
    "response_psd",
    "sears",
    "short_period_model",
    "simulate",
    "standard_atmosphere",
    "tail_downwash_indicial",
    "tail_downwash_kernel",
    "tail_downwash_singularity",
    "tail_lift_indicial",
    "theodorsen",
    "time_base_of",
    "time_from_reduced",
    "turbulence_psd",
    "turbulence_rms",
    "turbulence_scales",
    "vector_fit",
    "von_karman_error",
    "von_karman_filter",
    "wagner",
    "wing_lift_indicial",
    "write_aircraft",
]

#: Names of the ``paper`` layer reachable as attributes of the package,
#: loaded on first use (they bring in matplotlib): name -> (module, attribute
#: or None for the module itself).
_LAZY = {
    "paper": ("unsteady_ss.paper", None),
    "experiment": ("unsteady_ss.paper.experiment", None),
    "figures": ("unsteady_ss.paper.figures", None),
    "plotting": ("unsteady_ss.paper.plotting", None),
    "estimation_plotting": ("unsteady_ss.paper.estimation_plotting", None),
    "plot_estimation_fit": ("unsteady_ss.paper.estimation_plotting", "plot_estimation_fit"),
    "plot_estimation_convergence": ("unsteady_ss.paper.estimation_plotting",
                                    "plot_estimation_convergence"),
    "reference_data": ("unsteady_ss.paper.reference_data", None),
    "jones_elliptic_wing": ("unsteady_ss.paper.reference_data", "jones_elliptic_wing"),
}


def __getattr__(name):
    """Load a name of the ``paper`` layer on first access (PEP 562)."""
    if name in _LAZY:
        module_name, attribute = _LAZY[name]
        module = importlib.import_module(module_name)
        return module if attribute is None else getattr(module, attribute)
    raise AttributeError(f"module 'unsteady_ss' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
