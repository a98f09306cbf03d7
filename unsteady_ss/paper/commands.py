"""The work of the ``unsteady-ss`` commands for a user's own aircraft and data.

``unsteady-ss model AIRCRAFT.toml --out DIR`` is :func:`model_report`
(``unsteady_ss.paper._model_command``); ``unsteady-ss identify
CONFIG.toml --out DIR`` is :func:`identify_report`
(``unsteady_ss.paper._identify_command``), whose configuration file
:func:`read_identify_config` reads (``unsteady_ss.paper._identify_config``).
Both write through the main job's output folder: whole or not at all, and
a folder with files is replaced only with ``force``.
"""

from ._identify_command import IDENTIFY_FILES, identify_report, nuisance_estimates
from ._identify_config import CONFIG_SCHEMA, IdentifyConfig, read_identify_config
from ._model_command import MODEL_FILES, model_report

__all__ = ["CONFIG_SCHEMA", "IDENTIFY_FILES", "MODEL_FILES", "IdentifyConfig", "identify_report",
           "model_report", "nuisance_estimates", "read_identify_config"]
