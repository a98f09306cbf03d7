"""The ``unsteady-ss`` commands for a user's own aircraft and flight data.

``unsteady-ss model AIRCRAFT.toml --out DIR`` is :func:`model_report`;
``unsteady-ss identify CONFIG.toml --out DIR`` is :func:`identify_report`,
whose configuration file :func:`read_identify_config` reads. Both write
through the package's output folder: whole or not at all, and a folder with
files is replaced only with ``force``. This layer is built on the library
layers only (``aircraft``, ``identification`` and below), not on the
reproduction of the paper; :mod:`unsteady_ss.cli` parses their arguments.

Modules (private; this namespace is the layer's API)
----------------------------------------------------
_model            a user's aircraft: modes, Bode, gust RMS (PNG, CSV, JSON)
_identify         output error on a user's flight data: estimates, fit plots, diagnostics
_identify_config  the identify configuration file, checked key by key
"""

from ._identify import (IDENTIFY_FILES, IdentifyDiagnostics, RecordPiece, identify_report,
                        nuisance_estimates)
from ._identify_config import CONFIG_SCHEMA, IdentifyConfig, read_identify_config
from ._model import (MODEL_FILES, BodeChannel, ModelAircraft, ModelBode, ModelGustRMS, ModelReport,
                     model_report)

__all__ = [
    "BodeChannel",
    "CONFIG_SCHEMA",
    "IDENTIFY_FILES",
    "IdentifyConfig",
    "IdentifyDiagnostics",
    "MODEL_FILES",
    "ModelAircraft",
    "ModelBode",
    "ModelGustRMS",
    "ModelReport",
    "RecordPiece",
    "identify_report",
    "model_report",
    "nuisance_estimates",
    "read_identify_config",
]
