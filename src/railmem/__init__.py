"""railmem: dynamic response of high-speed rail under train braking, by the moving element method.

The curated API: build a :class:`Scenario` (or :func:`load_scenario` a TOML file), :func:`run` it,
read the :class:`Result` (an xarray Dataset and a summary dict).
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("railmem")
except PackageNotFoundError:  # running from a source tree
    __version__ = "0.1.0"

from ._validate import ScenarioError as ScenarioError
from .results.io import write_result as write_result
from .results.result import Result as Result
from .scenario import Scenario as Scenario
from .scenario import load_scenario as load_scenario
from .scenario import replace_path as replace_path
from .simulate import run as run
from .solver.history import Status as Status

__all__ = ["Scenario", "ScenarioError", "load_scenario", "replace_path", "run", "Result", "Status",
           "write_result", "__version__"]
