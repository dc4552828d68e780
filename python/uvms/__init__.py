"""uvms: an underwater vehicle-manipulator system, its hydrodynamics and its resolved
acceleration control (Bin Ambar, Sagara and Takemura, ISOPE 2015), from Python.

The objects and algorithms are the C++ library's (uvms._uvms), with NumPy arrays in and out;
this file adds what is Python's own: the Controller base class, run() with its errors, and the
log as a dict of columns or a pandas DataFrame. docs/python.md is the guide.
"""

from __future__ import annotations

import weakref
from typing import Any, Mapping, Sequence

import numpy as np

from ._uvms import (  # noqa: F401  (the API)
    ActuatorSettings,
    Arm,
    Bands,
    Body,
    BodyData,
    ControlCommand,
    ControlEvents,
    ControllerSettings,
    Data,
    Effects,
    Environment,
    InputError,
    Joint,
    KinematicController,
    KinematicSettings,
    Measurement,
    Model,
    NativeController,
    Plant,
    RacController,
    RacSettings,
    RunResult,
    Scenario,
    SensorSettings,
    State,
    ThrustCurve,
    Thruster,
    ThrusterAllocation,
    TipTrajectory,
    TrajectorySettings,
    __version__,
    arm_jacobians,
    bias_pass,
    body_inertias,
    builtin_model_names,
    builtin_scenario_names,
    controller_model,
    drag_power,
    external_forces,
    forward_dynamics,
    forward_dynamics_crba,
    forward_kinematics,
    forward_velocities,
    inverse_dynamics,
    kinetic_energy,
    load_model,
    load_state,
    mass_matrix,
    matrix_to_rpy,
    momentum,
    momentum_matrices,
    resultant_external_wrench,
    rpy_to_matrix,
    thrust_to_voltage,
)
from . import _uvms

__all__ = [name for name in dir(_uvms) if not name.startswith("_")] + [
    "Controller",
    "ControllerError",
    "load_scenario",
    "run",
]


class Controller:
    """Base class of a controller written in Python.

    The C++ runner calls ``tick(k, t, measurement)`` at every controller period T of the
    scenario, exactly where it calls the built-in controllers: the measurement is what the
    sensors hold at t = kT (a uvms.Measurement, a copy the controller may keep), and the command
    it returns (a uvms.ControlCommand) is held until the next tick (zero-order hold) and acts
    from kT + controller.delay. ``reset(scenario)`` is called once before the run. A command
    must have the model's numbers of joints and thrusters and its ``joint_torque`` must match the
    scenario's joint mode; ``self.command`` is one, made by reset() of this base class.
    """

    command: ControlCommand

    def reset(self, scenario: Scenario) -> None:
        """Called by uvms.run before the first tick; sizes ``self.command`` for the model."""
        model = scenario.model
        self.command = ControlCommand(model.njoints, model.nthrusters)
        rac = scenario.controller.rac
        self.command.joint_torque = (
            scenario.controller.type == "rac" and rac.joint_mode == "torque"
        )

    def tick(self, k: int, t: float, measurement: Measurement) -> ControlCommand:
        """The command for tick k at time t (s) from the measurement."""
        raise NotImplementedError("a uvms.Controller must define tick(k, t, measurement)")


class ControllerError(RuntimeError):
    """A Python controller raised during uvms.run: the run stopped at that tick. ``result`` holds
    the run up to the tick before (its status says controller_error); the controller's own
    exception is the ``__cause__``, with its traceback."""

    def __init__(self, message: str, result: RunResult):
        super().__init__(message)
        self.result = result


def _override_text(key: str, value: Any) -> str:
    """KEY=VALUE as `uvms run --set` takes it, VALUE in YAML flow syntax."""

    def yaml(v: Any) -> str:
        if isinstance(v, bool) or isinstance(v, np.bool_):
            return "true" if v else "false"
        if isinstance(v, (int, np.integer)):
            return str(int(v))
        if isinstance(v, (float, np.floating)):
            return repr(float(v))
        if isinstance(v, str):
            return v
        if isinstance(v, Mapping):
            return "{" + ", ".join(f"{k}: {yaml(x)}" for k, x in v.items()) + "}"
        if isinstance(v, (Sequence, np.ndarray)):
            return "[" + ", ".join(yaml(x) for x in v) + "]"
        raise TypeError(f"override {key}: cannot write a {type(v).__name__} as YAML")

    return f"{key}={yaml(value)}"


_native_used: "weakref.WeakSet[NativeController]" = weakref.WeakSet()


def load_scenario(
    name_or_path: str,
    overrides: Mapping[str, Any] | Sequence[str] | None = None,
) -> Scenario:
    """A scenario file, or a built-in scenario by name (``case1``, ``case2``), with
    ``overrides``: a dict of dotted keys to values (``{"controller.rac.wdot_term": False}``) or
    ``KEY=VALUE`` texts as ``uvms run --set`` takes them. Raises uvms.InputError naming the file,
    line and key for bad input."""
    if overrides is None:
        texts: list[str] = []
    elif isinstance(overrides, Mapping):
        texts = [_override_text(k, v) for k, v in overrides.items()]
    else:
        texts = [str(o) for o in overrides]
    return _uvms._load_scenario(str(name_or_path), texts)


def run(
    scenario: Scenario | str,
    controller: Any = None,
    *,
    progress: bool = False,
) -> RunResult:
    """Runs ``scenario`` (a uvms.Scenario, or a name or path for load_scenario) in the C++ runner
    and returns its RunResult: ``controller`` None for the scenario's own (RAC or the kinematic
    baseline), a built-in controller object, or a uvms.Controller written in Python. The GIL is
    released while C++ runs (taken for each Python tick). Ctrl-C stops the run and raises
    KeyboardInterrupt with the partial result as its ``result`` attribute; an exception in a
    Python controller raises ControllerError from it."""
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if isinstance(controller, NativeController):
        # a built-in controller keeps its state (filters, the last command, ...) from tick to
        # tick and cannot be reset: a second run would start from the end of the first
        if controller in _native_used:
            raise ValueError(
                "uvms.run: this built-in controller has run before and keeps that run's state; "
                "make a new one (scenario.make_controller()) for each run"
            )
        _native_used.add(controller)
    elif controller is not None and hasattr(controller, "reset"):
        controller.reset(scenario)
    result = _uvms._run(scenario, controller, progress)
    error = result._take_error()
    if error is not None:
        if isinstance(error, KeyboardInterrupt):
            error.result = result
            raise error
        status = result.summary["status"]
        raise ControllerError(
            f"the controller raised at t = {status['t_stop_s']:g} s: "
            f"{type(error).__name__}: {error}; the run up to then is in the error's result",
            result,
        ) from error
    if result.summary["status"]["outcome"] == "controller_error":
        raise ControllerError(result.summary["status"]["message"], result)
    return result


class _ReadOnly:
    """A scenario's settings, read-only: an assignment to a copy would be lost without a word.
    Changes go through the loader, which checks them: load_scenario(name, overrides)."""

    __slots__ = ("_obj", "_path")

    def __init__(self, obj: Any, path: str):
        object.__setattr__(self, "_obj", obj)
        object.__setattr__(self, "_path", path)

    def __getattr__(self, name: str) -> Any:
        value = getattr(self._obj, name)
        if type(value).__module__ == _uvms.__name__ and not callable(value):
            return _ReadOnly(value, f"{self._path}.{name}")
        if isinstance(value, np.ndarray):
            value = value.copy()
            value.flags.writeable = False
        return value

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(
            f"scenario.{self._path}.{name} is read-only: give the change as an override, "
            f"uvms.load_scenario(name, {{'{self._path}.{name}': ...}}) (the keys are in "
            "docs/scenario_format.md), which checks it"
        )

    def copy(self) -> Any:
        """A writable copy of the settings object (e.g. to build a controller from)."""
        return self._obj

    def __repr__(self) -> str:
        return f"<read-only scenario.{self._path}: {type(self._obj).__name__}>"


def _settings_property(name: str) -> property:
    getter = getattr(Scenario, name).fget

    def get(self: Scenario) -> Any:
        return _ReadOnly(getter(self), name)

    return property(get, doc=f"the scenario's {name} settings (read-only; see load_scenario)")


for _name in ("trajectory", "controller", "actuators", "sensors", "bands"):
    setattr(Scenario, _name, _settings_property(_name))
del _name


def _plain(value: Any) -> Any:
    return value._obj if isinstance(value, _ReadOnly) else value


def _taking_read_only(f):
    """f, accepting a scenario's read-only settings where it takes settings objects."""

    def call(*args, **kwargs):
        return f(*[_plain(a) for a in args], **{k: _plain(v) for k, v in kwargs.items()})

    call.__doc__, call.__name__ = f.__doc__, getattr(f, "__name__", "call")
    return call


# the constructors and functions that take settings: sc.controller etc. may be passed as they are
for _cls in (Plant, RacController, KinematicController, TipTrajectory):
    _cls.__init__ = _taking_read_only(_cls.__init__)
controller_model = _taking_read_only(controller_model)
del _cls


def _log(self: RunResult) -> dict[str, np.ndarray]:
    """The log's columns by name, each a read-only NumPy view (no copy)."""
    a = self.array
    return {name: a[:, i] for i, name in enumerate(self.columns)}


def _dataframe(self: RunResult):
    """The log as a pandas DataFrame (a copy; needs pandas)."""
    try:
        import pandas as pd
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("RunResult.dataframe() needs pandas: pip install pandas") from e
    return pd.DataFrame(np.array(self.array), columns=list(self.columns))


def _column(self: RunResult, name: str) -> np.ndarray:
    """One column of the log by name (a read-only view)."""
    try:
        i = self.columns.index(name)
    except ValueError:
        raise KeyError(f"no column {name!r}; the columns are {', '.join(self.columns)}") from None
    return self.array[:, i]


RunResult.log = property(_log)
RunResult.dataframe = _dataframe
RunResult.__getitem__ = _column


def __getattr__(name: str) -> Any:
    """uvms.campaign, imported when first used (so that `python -m uvms.campaign` runs it once)."""
    if name == "campaign":
        import importlib

        return importlib.import_module(".campaign", __name__)
    raise AttributeError(f"module 'uvms' has no attribute {name!r}")
