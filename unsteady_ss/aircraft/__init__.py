"""Aircraft: units, atmosphere, descriptions and TOML files, longitudinal models.

Modules
-------
units         SI factors and the unit names of TOML files
atmosphere    U.S. Standard Atmosphere 1976 to 47 km, CompressibilityWarning
aircraft      Aircraft, read_aircraft / write_aircraft, the Navion (data/navion.toml)
longitudinal  unsteady, quasi-steady and alpha-dot longitudinal models (Eq. 18-28), modes
handling      short-period reduction, handling qualities, alpha-dot recovery
time_domain   independent Duhamel integration of Eq. 25-28
analysis      Bode and impulse data of the models (Fig. 6)
parameter_model  any aircraft parameter by name, for the estimator (ParameterModel)
gust_analysis  turbulence scales (MIL-F-8785C), response PSD and RMS two ways, 1 - cos gusts
"""

from .aircraft import (
    NAVION_COMPLETE_FILE,
    NAVION_FILE,
    Aircraft,
    navion,
    read_aircraft,
    write_aircraft,
)
from .analysis import (
    ChannelResponse,
    ModelComparisonData,
    compare_models,
    frequency_response_data,
    impulse_response_data,
)
from .atmosphere import Atmosphere, CompressibilityWarning, isa_density, standard_atmosphere
from .gust_analysis import (
    DiscreteGustResponse,
    TurbulenceScales,
    discrete_gust_response,
    one_minus_cosine_gust,
    response_psd,
    turbulence_rms,
    turbulence_scales,
)
from .handling import (
    AlphaDotRecovery,
    HandlingQualities,
    alpha_dot_recovery,
    handling_qualities,
    short_period_model,
)
from .longitudinal import (
    AerodynamicFits,
    FitQualityWarning,
    Mode,
    alpha_dot_derivatives,
    fit_aerodynamics,
    longitudinal_model,
    modes_table,
)
from .parameter_model import ParameterModel
from .time_domain import DuhamelSimulation, integrate_longitudinal

__all__ = [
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
