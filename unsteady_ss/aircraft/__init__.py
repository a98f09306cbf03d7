"""Aircraft: units, atmosphere, descriptions and TOML files, longitudinal models.

Modules (private; this namespace is the layer's API)
----------------------------------------------------
_units        SI factors and the unit names of TOML files
_atmosphere   U.S. Standard Atmosphere 1976 to 47 km, CompressibilityWarning
_aircraft     Aircraft, read_aircraft / write_aircraft, the Navion (data/navion.toml)
_longitudinal unsteady, quasi-steady and alpha-dot longitudinal models (Eq. 18-28), modes
_handling     short-period reduction, handling qualities, alpha-dot recovery
_time_domain  independent Duhamel integration of Eq. 25-28
_analysis     Bode and impulse data of the models (Fig. 6)
_parameter_model any aircraft parameter by name, for the estimator (ParameterModel)
_gust_analysis turbulence scales (MIL-F-8785C), response PSD and RMS two ways, 1 - cos gusts
"""

from ._aircraft import (
    NAVION_COMPLETE_FILE,
    NAVION_FILE,
    Aircraft,
    navion,
    read_aircraft,
    write_aircraft,
)
from ._analysis import (
    ChannelResponse,
    ModelComparisonData,
    compare_models,
    frequency_response_data,
    impulse_response_data,
)
from ._atmosphere import Atmosphere, CompressibilityWarning, isa_density, standard_atmosphere
from ._gust_analysis import (
    DiscreteGustResponse,
    TURBULENCE_SEVERITIES,
    TurbulenceScales,
    discrete_gust_response,
    one_minus_cosine_gust,
    response_psd,
    turbulence_rms,
    turbulence_scales,
)
from ._handling import (
    AlphaDotRecovery,
    HandlingQualities,
    alpha_dot_recovery,
    handling_qualities,
    short_period_model,
)
from ._longitudinal import (
    AERODYNAMICS,
    AerodynamicFits,
    FitQualityWarning,
    Mode,
    alpha_dot_derivatives,
    fit_aerodynamics,
    longitudinal_model,
    modes_table,
)
from ._parameter_model import (
    ParameterModel,
    TABLE1_ALIASES,
)
from ._time_domain import DuhamelSimulation, integrate_longitudinal

__all__ = [
    "AERODYNAMICS",
    "AerodynamicFits",
    "Aircraft",
    "AlphaDotRecovery",
    "Atmosphere",
    "ChannelResponse",
    "CompressibilityWarning",
    "DiscreteGustResponse",
    "DuhamelSimulation",
    "FitQualityWarning",
    "HandlingQualities",
    "Mode",
    "ModelComparisonData",
    "NAVION_COMPLETE_FILE",
    "NAVION_FILE",
    "ParameterModel",
    "TABLE1_ALIASES",
    "TURBULENCE_SEVERITIES",
    "TurbulenceScales",
    "alpha_dot_derivatives",
    "alpha_dot_recovery",
    "compare_models",
    "discrete_gust_response",
    "fit_aerodynamics",
    "frequency_response_data",
    "handling_qualities",
    "impulse_response_data",
    "integrate_longitudinal",
    "isa_density",
    "longitudinal_model",
    "modes_table",
    "navion",
    "one_minus_cosine_gust",
    "read_aircraft",
    "response_psd",
    "short_period_model",
    "standard_atmosphere",
    "turbulence_rms",
    "turbulence_scales",
    "write_aircraft",
]
