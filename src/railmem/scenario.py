"""Scenarios: the frozen, validated description of one run (DESIGN.md, "Scenario format").

A scenario is a TOML file or a Python dict with the same keys. Missing keys take the thesis's values,
unknown keys are errors, every number is SI. Files are read here and nowhere else in the package.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import tomli_w

from ._validate import ScenarioError, check, check_choice
from .longitudinal.profiles import Phase
from .longitudinal.resistance import Resistance
from .track.foundation import Track
from .train.couplers import Coupler
from .train.moving_load import MovingLoad
from .train.railcar import Railcar
from .train.sprung_mass import SprungMass
from .wheelrail.hertz import Contact
from .wheelrail.irregularity import Irregularity
from .wheelrail.polach import Adhesion

__all__ = [
    "Scenario", "MeshSpec", "TrainSpec", "Motion", "SolverSpec", "OutputSpec", "ScenarioError",
    "load_scenario", "scenario_from_dict", "scenario_to_dict", "scenario_to_toml", "apply_sets",
    "replace_path", "CAR_MODELS", "domain_length", "scenario_reference",
]

CAR_MODELS: dict[str, type] = {"moving_load": MovingLoad, "sprung_mass": SprungMass, "railcar": Railcar}


@dataclass(frozen=True, slots=True, kw_only=True)
class MeshSpec:
    """The truncated moving domain and its non-uniform mesh.

    Parameters
    ----------
    length : float or None  domain length [m]; default the thesis's: 50 m for a load or a 3-DOF train, 68.5 m
                          for one railcar, 95, 120, 145 m for 2, 3, 4 railcars (45 + 25 N m for N >= 2).
    fine_size : float     element size at the loads and wheels [m] (0.25).
    coarse_size : float   element size far from them [m] (1.0).
    ahead : float or None part of the length ahead of the front load or wheel [m]; default 40 % of what the
                          train does not occupy (the wake behind is the longer part).
    fine_margin : float   fine elements extend this far beyond the outermost loads or wheels [m] (5.0).
    growth : float        ratio of consecutive element sizes between fine and coarse zones (1.25).
    end_condition : str   "clamped" (deflection and slope zero at both ends) or "free".
    """

    length: float | None = None
    fine_size: float = 0.25
    coarse_size: float = 1.0
    ahead: float | None = None
    fine_margin: float = 5.0
    growth: float = 1.25
    end_condition: str = "clamped"

    def __post_init__(self) -> None:
        check(self, "length", unit="m", gt=1.0, le=1.0e4, allow_none=True)
        top = 1.0e4 if self.length is None else self.length
        check(self, "fine_size", unit="m", gt=1e-3, le=0.25 * top)
        check(self, "coarse_size", unit="m", ge=self.fine_size, le=0.25 * top)
        check(self, "ahead", unit="m", gt=0.0, lt=top, allow_none=True)
        check(self, "fine_margin", unit="m", ge=0.0, le=top)
        check(self, "growth", gt=1.0, le=3.0)
        check_choice(self, "end_condition", ("clamped", "free"))


@dataclass(frozen=True, slots=True, kw_only=True)
class TrainSpec:
    """Cars front to back and the couplers between consecutive cars."""

    cars: tuple[MovingLoad | SprungMass | Railcar, ...] = (Railcar(),)
    couplers: tuple[Coupler, ...] = ()

    def __post_init__(self) -> None:
        if len(self.cars) == 0:
            raise ScenarioError("train.cars is empty: at least one car is needed", key="cars",
                                detail="is empty: at least one car is needed")
        models = {c.model for c in self.cars}
        if len(self.cars) > 1 and models != {"railcar"}:
            raise ScenarioError(
                f"train.cars: a train of {len(self.cars)} cars must be made of railcars (found {sorted(models)})",
                key="cars", detail=f"a train of {len(self.cars)} cars must be made of railcars",
            )
        if len(self.couplers) not in (0, len(self.cars) - 1):
            raise ScenarioError(
                f"train.couplers has {len(self.couplers)} entries for {len(self.cars)} cars: "
                f"give {len(self.cars) - 1} (one between each pair) or none for the Table 6.1 values",
                key="couplers", detail=f"has {len(self.couplers)} entries for {len(self.cars)} cars",
            )


@dataclass(frozen=True, slots=True, kw_only=True)
class Motion:
    """How the train moves.

    Parameters
    ----------
    kind : str                "constant", "profile" (phases of constant acceleration) or "braking".
    initial_speed : float     [m/s], in [0, 200] (70).
    phases : tuple of Phase   ``kind = "profile"``: {duration [s], acceleration [m/s^2]} in order.
    braking_torque : float    [N m] on every braked wheel, >= 0 (11e3).
    braked_cars : "all" or tuple of int   indices of the cars whose brakes work.
    """

    kind: str = "braking"
    initial_speed: float = 70.0
    phases: tuple[Phase, ...] = ()
    braking_torque: float = 11.0e3
    braked_cars: str | tuple[int, ...] = "all"

    def __post_init__(self) -> None:
        check_choice(self, "kind", ("constant", "profile", "braking"))
        check(self, "initial_speed", unit="m/s", ge=0.0, le=200.0)
        check(self, "braking_torque", unit="N m", ge=0.0, le=1.0e6)
        if self.kind == "profile" and not self.phases:
            raise ScenarioError("motion.phases is empty: kind = 'profile' needs at least one phase",
                                key="phases", detail="is empty: kind = 'profile' needs at least one phase")
        if isinstance(self.braked_cars, str) and self.braked_cars != "all":
            raise ScenarioError(f"motion.braked_cars = {self.braked_cars!r}: must be 'all' or a list of car indices",
                                key="braked_cars", detail=f"= {self.braked_cars!r}: must be 'all' or a list")


@dataclass(frozen=True, slots=True, kw_only=True)
class SolverSpec:
    """Numerical method.

    Parameters
    ----------
    method : str        "mem", "mem_piecewise" (Koh et al. 2003: no s'' terms) or "fem" (fixed frame).
    scheme : str        train-track coupling: "implicit" (Newton on the contact forces, any dt; default) or
                        "explicit" (fixed point, the thesis's scheme: converges only for small dt, about
                        3.3e-4 s at the default tolerance; a larger step is refused before the run starts,
                        docs/theory/coupling.md).
    time_step : float   dt [s], in [1e-6, 1e-2] (2e-4).
    end : str or float  "halt" (run until the speed is below ``stop_speed``) or a duration [s].
    stop_speed : float  [m/s], > 0 (0.1).
    settle_time : float [s] run first at the initial speed, results start after it (1.0).
    beta, gamma : float Newmark's parameters (1/4, 1/2: constant average acceleration).
    fem_pad : float     extra rail [m] at each end of the FEM domain beyond the moving domain's extents (0).
    contact_tolerance : float  convergence of the contact forces within a step, relative to the static
                        wheel load (1e-6: 0.07 N of a 73.6 kN wheel load).
    max_iterations : int  contact iterations allowed per step (200).
    passes : int        railcars: solves of each step, 1 = the longitudinal forces and s'' lagged one step in
                        the vertical and track equations, 2 = the step repeated with the values just found.
    refresh : int       railcars, implicit scheme: steps between refreshes of the rail receptances (20).
    max_duration : float  a braking run that has not halted after this time [s] stops as diverged (2000).
    irregularity_ramp : float  the irregularity grows smoothly from 0 over this time [s] at the start of the
                        settling phase (0.5; capped at half the settling time; 0 = on from the first step).
    """

    method: str = "mem"
    scheme: str = "implicit"
    time_step: float = 2.0e-4
    end: str | float = "halt"
    stop_speed: float = 0.1
    settle_time: float = 1.0
    beta: float = 0.25
    gamma: float = 0.5
    fem_pad: float = 0.0
    contact_tolerance: float = 1.0e-6
    max_iterations: int = 200
    passes: int = 1
    refresh: int = 20
    max_duration: float = 2000.0
    irregularity_ramp: float = 0.5

    def __post_init__(self) -> None:
        check_choice(self, "method", ("mem", "mem_piecewise", "fem"))
        check(self, "contact_tolerance", gt=0.0, le=1.0e-2)
        check(self, "max_duration", unit="s", gt=0.0, le=1.0e5)
        check(self, "irregularity_ramp", unit="s", ge=0.0, le=100.0)
        for name, hi in (("passes", 5), ("refresh", 100000)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= hi:
                raise ScenarioError(f"solver.{name} = {v!r}: must be a whole number from 1 to {hi}", key=name,
                                    detail=f"= {v!r}: must be a whole number from 1 to {hi}")
        if isinstance(self.max_iterations, bool) or not isinstance(self.max_iterations, int) \
                or not 1 <= self.max_iterations <= 10000:
            raise ScenarioError(f"solver.max_iterations = {self.max_iterations!r}: must be a whole number from 1 to "
                                "10000", key="max_iterations", detail=f"= {self.max_iterations!r}: must be a whole "
                                "number from 1 to 10000")
        check_choice(self, "scheme", ("explicit", "implicit"))
        check(self, "time_step", unit="s", ge=1.0e-6, le=1.0e-2)
        if isinstance(self.end, str):
            check_choice(self, "end", ("halt",))
        else:
            check(self, "end", unit="s", gt=0.0, le=1.0e4)
        check(self, "stop_speed", unit="m/s", gt=0.0, le=10.0)
        check(self, "settle_time", unit="s", ge=0.0, le=100.0)
        check(self, "beta", gt=0.0, le=0.5)
        check(self, "gamma", ge=0.5, le=1.0)
        check(self, "fem_pad", unit="m", ge=0.0, le=1.0e4)


@dataclass(frozen=True, slots=True, kw_only=True)
class OutputSpec:
    """What is kept. ``every``: keep every n-th step (>= 1); ``snapshot_times`` [s] after the start (those after
    the end of the run, or after the halt, are not taken)."""

    every: int = 10
    snapshot_times: tuple[float, ...] = (0.5, 1.0)

    def __post_init__(self) -> None:
        if isinstance(self.every, bool) or not isinstance(self.every, int) or not 1 <= self.every <= 10**6:
            raise ScenarioError(f"output.every = {self.every!r}: must be a whole number from 1 to 1000000",
                                key="every", detail=f"= {self.every!r}: must be a whole number from 1 to 1000000")
        for i, t in enumerate(self.snapshot_times):
            check(None, f"snapshot_times[{i}]", value=t, unit="s", ge=0.0, le=1.0e4)


@dataclass(frozen=True, slots=True, kw_only=True)
class Scenario:
    """One run: track, irregularity, mesh, train, contact, adhesion, motion, resistance, solver, output."""

    title: str = ""
    track: Track = field(default_factory=Track)
    irregularity: Irregularity = field(default_factory=Irregularity)
    mesh: MeshSpec = field(default_factory=MeshSpec)
    train: TrainSpec = field(default_factory=TrainSpec)
    contact: Contact = field(default_factory=Contact)
    adhesion: Adhesion = field(default_factory=Adhesion)
    motion: Motion = field(default_factory=Motion)
    resistance: Resistance = field(default_factory=Resistance)
    solver: SolverSpec = field(default_factory=SolverSpec)
    output: OutputSpec = field(default_factory=OutputSpec)

    def __post_init__(self) -> None:
        _check_consistency(self)


def _check_consistency(s: Scenario) -> None:
    """Combinations of fields that are each valid alone but not together."""
    err = ScenarioError
    if s.irregularity.active and s.irregularity.wavelength < 2.0 * s.mesh.fine_size:
        raise err(
            f"irregularity.wavelength = {s.irregularity.wavelength:g} m: must be at least two fine elements "
            f"(2 x mesh.fine_size = {2 * s.mesh.fine_size:g} m) to be resolved", key="irregularity.wavelength")
    if s.motion.kind == "braking" and s.train.cars[0].model == "moving_load":
        raise err("motion.kind = 'braking' needs railcars: a moving load has no wheels to brake (use 'profile')",
                  key="motion.kind")
    if s.solver.end == "halt" and s.motion.kind == "constant":
        raise err("solver.end = 'halt' never ends at constant speed: give a duration in s", key="solver.end")
    if s.motion.kind == "profile" and s.solver.end == "halt" and all(p.acceleration >= 0 for p in s.motion.phases):
        raise err("solver.end = 'halt' but motion.phases never decelerate: give a duration in s", key="solver.end")
    if not isinstance(s.motion.braked_cars, str):
        for i in s.motion.braked_cars:
            if isinstance(i, bool) or not isinstance(i, int) or not 0 <= i < len(s.train.cars):
                raise err(f"motion.braked_cars contains {i!r}: car indices go from 0 to {len(s.train.cars) - 1}",
                          key="motion.braked_cars")
    # the domain must hold the train with room ahead
    r = _train_positions(s)
    extent = max(r) - min(r)
    length = domain_length(s)
    if extent >= 0.9 * length:
        raise err(f"mesh.length = {length:g} m: too short for a train {extent:g} m long "
                  "(needs at least 1.1 x its length)", key="mesh.length")
    if s.mesh.ahead is not None and s.mesh.ahead > length - extent - 1.0:
        raise err(f"mesh.ahead = {s.mesh.ahead:g} m: leaves less than 1 m behind the train "
                  f"(length {length:g} m, train {extent:g} m)", key="mesh.ahead")


def domain_length(s: Scenario) -> float:
    """The moving domain's length [m]: ``mesh.length``, or the thesis's for the train (MeshSpec)."""
    if s.mesh.length is not None:
        return s.mesh.length
    n = len(s.train.cars)
    if s.train.cars[0].model != "railcar":
        return 50.0
    return 68.5 if n == 1 else 45.0 + 25.0 * n


def _train_positions(s: Scenario) -> list[float]:
    """Moving-frame positions [m] of every load or wheel, origin at the leading car's centre."""
    out: list[float] = []
    for i, car in enumerate(s.train.cars):
        if isinstance(car, MovingLoad):
            out.extend(car.positions)
        elif isinstance(car, Railcar):
            x0 = -sum(c.car_length for c in s.train.cars[:i])
            out.extend(x0 + w for w in car.wheel_offsets)
        else:
            out.append(0.0)
    return out


# ----------------------------------------------------------------------------------------- loading

_SECTIONS = {
    "track": Track, "irregularity": Irregularity, "mesh": MeshSpec, "contact": Contact, "adhesion": Adhesion,
    "motion": Motion, "resistance": Resistance, "solver": SolverSpec, "output": OutputSpec,
}


def _type_ok(value: Any, tp: Any) -> tuple[bool, Any]:
    """Check ``value`` against the annotation ``tp``; returns (ok, converted value)."""
    origin = typing.get_origin(tp)
    if tp is Any:
        return True, value
    if origin in (typing.Union, types.UnionType):
        for arg in typing.get_args(tp):
            ok, v = _type_ok(value, arg)
            if ok:
                return True, v
        return False, value
    if tp is type(None):
        return value is None, value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            return False, value
        return True, float(value)
    if tp is int:
        return (isinstance(value, int) and not isinstance(value, bool)), value
    if tp is str:
        return isinstance(value, str), value
    if tp is bool:
        return isinstance(value, bool), value
    if origin is tuple:
        if not isinstance(value, list | tuple):
            return False, value
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            out = []
            for v in value:
                ok, cv = _type_ok(v, args[0])
                if not ok:
                    return False, value
                out.append(cv)
            return True, tuple(out)
        if len(args) != len(value):
            return False, value
        out = []
        for v, a in zip(value, args, strict=True):
            ok, cv = _type_ok(v, a)
            if not ok:
                return False, value
            out.append(cv)
        return True, tuple(out)
    return False, value


def _type_name(tp: Any) -> str:
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        return " or ".join(_type_name(a) for a in typing.get_args(tp))
    if tp is type(None):
        return "absent"
    if typing.get_origin(tp) is tuple:
        return "a list"
    return {float: "a number", int: "a whole number", str: "a string", bool: "true/false"}.get(tp, str(tp))


def _k(key: Any) -> str:
    """A key as it can be printed on one line (quoted when it is not a plain name)."""
    return key if isinstance(key, str) and key.isidentifier() else repr(key)


def _build(cls: type, data: Any, path: str, base: Any = None) -> Any:
    """Build the frozen dataclass ``cls`` from a mapping, naming fields by their TOML ``path``."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{path} must be a table of keys, not {data!r}", key=path)
    hints = typing.get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)]
    kwargs = {}
    for key, value in data.items():
        if key not in names:
            allowed = ", ".join(n for n in names if n != "model")
            raise ScenarioError(f"{path}.{_k(key)} is not a known key; allowed: {allowed}", key=f"{path}.{_k(key)}")
        ok, v = _type_ok(value, hints[key])
        if not ok:
            raise ScenarioError(f"{path}.{key} = {value!r}: must be {_type_name(hints[key])}", key=f"{path}.{key}")
        kwargs[key] = v
    try:
        return dataclasses.replace(base, **kwargs) if base is not None else cls(**kwargs)
    except ScenarioError as e:
        if e.key and e.detail and not e.key.startswith(path):
            raise ScenarioError(f"{path}.{e.key} {e.detail}", key=f"{path}.{e.key}", detail=e.detail) from None
        raise


def _build_car(data: Any, path: str) -> Any:
    if not isinstance(data, dict):
        raise ScenarioError(f"{path} must be a table of keys", key=path)
    data = dict(data)
    model = data.get("model", "railcar")
    if model not in CAR_MODELS:
        raise ScenarioError(f"{path}.model = {model!r}: must be one of {', '.join(map(repr, CAR_MODELS))}",
                            key=f"{path}.model")
    cls = CAR_MODELS[model]
    preset = data.pop("preset", None)
    base = None
    if preset is not None:
        if not isinstance(preset, str):
            raise ScenarioError(f"{path}.preset = {preset!r}: must be a string", key=f"{path}.preset")
        try:
            base = cls.preset(preset)
        except ScenarioError as e:
            raise ScenarioError(f"{path}.{e.key} {e.detail}", key=f"{path}.preset") from None
    return _build(cls, data, path, base)


def scenario_from_dict(data: dict[str, Any]) -> Scenario:
    """Build and validate a scenario from a dict with the TOML keys (missing keys: the thesis's values)."""
    if not isinstance(data, dict):
        raise ScenarioError("a scenario must be a table of sections")
    kwargs: dict[str, Any] = {}
    for key, value in data.items():
        if key == "title":
            if not isinstance(value, str):
                raise ScenarioError(f"title = {value!r}: must be a string", key="title")
            kwargs["title"] = value
        elif key == "train":
            kwargs["train"] = _build_train(value)
        elif key in _SECTIONS:
            if key == "motion" and isinstance(value, dict) and "phases" in value:
                value = dict(value)
                phases = value.pop("phases")
                if not isinstance(phases, list):
                    raise ScenarioError(f"motion.phases = {phases!r}: must be a list of tables", key="motion.phases")
                built = tuple(_build(Phase, p, f"motion.phases.{i}") for i, p in enumerate(phases))
                kwargs[key] = _build(Motion, value, "motion", Motion(kind=value.get("kind", "profile"),
                                                                     phases=built) if built else None)
            else:
                kwargs[key] = _build(_SECTIONS[key], value, key)
        else:
            allowed = ", ".join(["title", "train", *_SECTIONS])
            raise ScenarioError(f"{_k(key)} is not a known section; allowed: {allowed}", key=_k(key))
    try:
        return Scenario(**kwargs)
    except ScenarioError:
        raise


def _build_train(value: Any) -> TrainSpec:
    if not isinstance(value, dict):
        raise ScenarioError("train must be a table with cars and couplers", key="train")
    unknown = set(value) - {"cars", "couplers"}
    if unknown:
        bad = _k(sorted(unknown, key=str)[0])
        raise ScenarioError(f"train.{bad} is not a known key; allowed: cars, couplers", key=f"train.{bad}")
    cars_raw = value.get("cars", [{}])
    cpl_raw = value.get("couplers", [])
    if not isinstance(cars_raw, list):
        raise ScenarioError("train.cars must be a list of tables ([[train.cars]])", key="train.cars")
    if not isinstance(cpl_raw, list):
        raise ScenarioError("train.couplers must be a list of tables ([[train.couplers]])", key="train.couplers")
    cars = tuple(_build_car(c, f"train.cars.{i}") for i, c in enumerate(cars_raw))
    couplers = tuple(_build(Coupler, c, f"train.couplers.{i}") for i, c in enumerate(cpl_raw))
    try:
        return TrainSpec(cars=cars, couplers=couplers)
    except ScenarioError as e:
        raise ScenarioError(str(e) if str(e).startswith("train") else f"train.{e}", key=f"train.{e.key}") from None


def _parse_value(text: str) -> Any:
    """A --set value: a TOML value (number, string, boolean, list), else the bare string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def apply_sets(data: dict[str, Any], sets: list[str]) -> dict[str, Any]:
    """Apply ``key=value`` overrides with dotted paths and list indices (``train.cars.0.car_body_mass=2e4``)."""
    import copy

    data = copy.deepcopy(data)
    for item in sets:
        if "=" not in item:
            raise ScenarioError(f"--set {item!r}: must be key=value, e.g. motion.braking_torque=9e3", key=item)
        path, text = item.split("=", 1)
        keys = path.strip().split(".")
        if not all(keys):
            raise ScenarioError(f"--set {item!r}: empty key in the dotted path", key=path)
        node: Any = data
        for i, k in enumerate(keys[:-1]):
            nxt = keys[i + 1]
            if isinstance(node, list):
                idx = _index(k, node, path)
                node = node[idx]
                continue
            if k not in node:
                node[k] = [{}] if (k == "cars" or nxt.isdigit()) else {}
            node = node[k]
        last = keys[-1]
        if isinstance(node, list):
            node[_index(last, node, path)] = _parse_value(text)
        elif isinstance(node, dict):
            node[last] = _parse_value(text)
        else:
            raise ScenarioError(f"--set {path}: {'.'.join(keys[:-1])} is not a table", key=path)
    return data


def _index(k: str, node: list, path: str) -> int:
    if not k.isdigit():
        raise ScenarioError(f"--set {path}: {k!r} must be a list index", key=path)
    idx = int(k)
    while idx >= len(node) and idx < 64:
        node.append({})
    if idx >= len(node):
        raise ScenarioError(f"--set {path}: index {idx} out of range", key=path)
    return idx


def load_scenario(source: str | Path | dict | None = None, sets: list[str] | None = None) -> Scenario:
    """Load a scenario from a TOML file, a dict, or (None) the thesis's default single-railcar braking case."""
    if source is None:
        data: dict[str, Any] = {}
    elif isinstance(source, dict):
        data = source
    else:
        path = Path(source)
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as e:
            raise ScenarioError(f"{path}: cannot read the scenario ({e.strerror})", key=str(path)) from None
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise ScenarioError(f"{path}: not valid TOML ({e})", key=str(path)) from None
    if sets:
        data = apply_sets(data, sets)
    return scenario_from_dict(data)


# ----------------------------------------------------------------------------------------- writing

def _plain(obj: Any) -> Any:
    if dataclasses.is_dataclass(obj):
        return {f.name: _plain(getattr(obj, f.name)) for f in dataclasses.fields(obj)
                if getattr(obj, f.name) is not None}
    if isinstance(obj, tuple | list):
        return [_plain(v) for v in obj]
    if isinstance(obj, float) and math.isinf(obj):
        return str(obj)
    return obj


def scenario_to_dict(s: Scenario) -> dict[str, Any]:
    """The full scenario as a dict with the TOML keys (every default written out; None fields omitted)."""
    return _plain(s)


def scenario_to_toml(s: Scenario) -> str:
    """The full scenario as TOML text; ``load_scenario`` of it gives back an equal scenario."""
    return tomli_w.dumps(scenario_to_dict(s))


def replace_path(s: Scenario, path: str, value: Any) -> Scenario:
    """A copy of ``s`` with the field at dotted ``path`` set to ``value`` (validated again).

    ``train.cars.N.preset`` replaces car N by the preset (its other fields back to the preset's values).
    """
    keys = path.split(".")
    d = scenario_to_dict(s)
    if len(keys) == 4 and keys[:2] == ["train", "cars"] and keys[3] == "preset":
        car = d["train"]["cars"][int(keys[2])]
        d["train"]["cars"][int(keys[2])] = {"model": car.get("model", "railcar"), "preset": value}
        return scenario_from_dict(d)
    return scenario_from_dict(_set_in(d, keys, value))


def _set_in(d: Any, keys: list[str], value: Any) -> Any:
    if isinstance(d, list):
        d[int(keys[0])] = value if len(keys) == 1 else _set_in(d[int(keys[0])], keys[1:], value)
    else:
        d[keys[0]] = value if len(keys) == 1 else _set_in(d.setdefault(keys[0], {}), keys[1:], value)
    return d


def scenario_reference() -> str:
    """docs/scenario-reference.md, generated from the dataclasses (a test keeps the file up to date)."""
    import inspect

    lines = ["# Scenario reference", "", "Generated from the dataclasses by `railmem.scenario.scenario_reference()`; "
             "every number is SI. Missing keys take the defaults below (the thesis's values).", ""]
    sections = [("(top level)", None), *_SECTIONS.items()]
    for name, cls in sections:
        if cls is None:
            lines += ["## title", "", "`title` (string): free text, default empty.", ""]
            continue
        lines += [f"## [{name}]", "", "```text", inspect.cleandoc(cls.__doc__ or ""), "```", ""]
        lines += _field_table(cls)
    for model, cls in CAR_MODELS.items():
        lines += [f"## [[train.cars]] model = \"{model}\"", "", "```text", inspect.cleandoc(cls.__doc__ or ""), "```",
                  ""]
        lines += _field_table(cls, skip=("model",))
    for title, cls in (("[[train.couplers]]", Coupler), ("motion.phases (list of tables)", Phase)):
        lines += [f"## {title}", "", "```text", inspect.cleandoc(cls.__doc__ or ""), "```", ""] + _field_table(cls)
    return "\n".join(lines) + "\n"


def _field_table(cls: type, skip: tuple[str, ...] = ()) -> list[str]:
    hints = typing.get_type_hints(cls)
    rows = ["| key | type | default |", "|---|---|---|"]
    for f in dataclasses.fields(cls):
        if f.name in skip or f.name == "phases" or f.name == "cars" or f.name == "couplers":
            continue
        if f.default is not dataclasses.MISSING:
            default = f.default
        elif f.default_factory is not dataclasses.MISSING:  # type: ignore[misc]
            default = "(section)"
        else:
            default = "(required)"
        rows.append(f"| `{f.name}` | {_type_name(hints[f.name])} | `{default!r}` |")
    return [*rows, ""]
