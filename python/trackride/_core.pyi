# Type stubs of the extension module under the trackride package (python/src). Its functions
# take what the Python layer (trackride/__init__.py) has checked and converted: paths, JSON
# text of dicts, dotted-key assignments as (key, JSON text of the value), floats, float64
# arrays; documents come back as JSON text.

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

class InputError(ValueError):
    """A bad input: a file, a key or a value that cannot be used."""

class SimulationError(RuntimeError):
    """A run that failed part-way (e.g. a unit's gas exhausted in an impact)."""

def simulate(
    scenario_path: Optional[str],
    scenario_json: Optional[str],
    vehicle_path: Optional[str],
    vehicle_json: Optional[str],
    assignments: Sequence[Tuple[str, str]],
    terrain_file: Optional[str],
    envelope: Optional[str],
    duration_s: Optional[float],
    speed_kmh: Optional[float],
    seed: Optional[int],
    model: Optional[str],
    keep_series: bool,
) -> Tuple[str, List[str], List[npt.NDArray[np.float64]], float]: ...
def statics(
    vehicle_path: Optional[str],
    vehicle_json: Optional[str],
    assignments: Sequence[Tuple[str, str]],
) -> str: ...
def modes(
    vehicle_path: Optional[str],
    vehicle_json: Optional[str],
    assignments: Sequence[Tuple[str, str]],
    speed_kmh: float,
    model_name: str,
) -> str: ...
def comfort(acc: npt.NDArray[np.float64], rate_hz: float, signal: str, skip_s: float) -> str: ...
def terrain(
    scenario_path: Optional[str],
    scenario_json: Optional[str],
    vehicle_path: Optional[str],
    vehicle_json: Optional[str],
    assignments: Sequence[Tuple[str, str]],
    length_m: Optional[float],
) -> Tuple[float, List[Tuple[str, npt.NDArray[np.float64]]]]: ...
def sweep_local(
    study_path: str,
    out: Optional[str],
    threads: Optional[int],
    charts: bool,
    max_runs: int,
) -> Tuple[str, str]: ...
def run_chunk(study_path: str, runs: Sequence[int], identity: str, max_runs: int) -> List[str]: ...

class StudySession:
    def __init__(self, study_path: str, out: Optional[str], max_runs: int) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def out(self) -> str: ...
    @property
    def identity(self) -> str: ...
    @property
    def total(self) -> int: ...
    @property
    def done(self) -> int: ...
    def todo(self) -> List[int]: ...
    def append(self, lines: Sequence[str]) -> None: ...
    def finish(self, charts: bool) -> str: ...
    def close(self) -> None: ...

class Simulator:
    """The step API: a scenario's vehicle advanced by communication steps."""

    def __init__(
        self,
        scenario_path: Optional[str],
        scenario_json: Optional[str],
        vehicle_path: Optional[str],
        vehicle_json: Optional[str],
        assignments: Sequence[Tuple[str, str]],
    ) -> None: ...
    def step(
        self,
        h_s: float,
        speed_m_s: float,
        ground_m: Optional[npt.NDArray[np.float64]] = None,
    ) -> Dict[str, Any]: ...
    def outputs(self) -> Dict[str, Any]: ...
    @property
    def stations(self) -> List[str]: ...
    @property
    def initial_speed_m_s(self) -> float: ...
