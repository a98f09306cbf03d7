"""System identification: flight data, the output-error estimator, its results.

This layer knows nothing of aerodynamics: a model is any
``params -> control.StateSpace`` builder.

Modules (private; this namespace is the layer's API)
----------------------------------------------------
_flight_data  one manoeuvre's sampled inputs and measured outputs (known input delays)
_flight_files :func:`read_flight_data`: CSV / ASCII records, columns, units, checks
_estimator    :func:`output_error`: validation, the Gauss-Newton loop, the result
_parameters   the parameter vector: system parameters, initial states, biases
_evaluator    the model at a vector: builder calls, responses, sensitivities
_gauss_newton the likelihood, the damped Gauss-Newton step, the convergence test
_statistics   Cramér-Rao bounds, colored-residual correction, checks of the result
_result       :class:`OutputErrorResult` (save/load, to_dict/from_dict, to_pandas)

:class:`FlightData` and :class:`OutputErrorResult` are records of the core
codec (:mod:`unsteady_ss._record`), saved in its lossless encoding.
``check_format``, ``load_json``, ``save_json``, ``to_json_ready`` and
``from_json_ready`` are that codec's, named here for the Monte-Carlo
result of the paper layer, which is not yet a record.
"""

from ._estimator import output_error
from ._flight_data import FlightData
from ._flight_files import read_flight_data
from ._result import OutputErrorResult
from .._record import check_format, from_json_ready, load_json, save_json, to_json_ready
from ._statistics import covariance

__all__ = [
    "FlightData",
    "OutputErrorResult",
    "check_format",
    "covariance",
    "from_json_ready",
    "load_json",
    "output_error",
    "read_flight_data",
    "save_json",
    "to_json_ready",
]
