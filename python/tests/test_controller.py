"""Controllers in Python: the runner calls tick() with the same sampling, zero-order hold, delay
and measurements as the built-in controllers (a Python controller that forwards to the built-in
one gives the built-in run bit for bit, with and without a computation delay); an exception in
tick() stops the run and raises ControllerError from it with the partial log; a wrong command is
refused with a clear message."""

import threading
import traceback

import numpy as np
import pytest

import uvms


class Forwarding(uvms.Controller):
    """The scenario's own controller, called from Python, with the measurements it was given."""

    def reset(self, scenario):
        super().reset(scenario)
        self.inner = scenario.make_controller()
        self.seen = []

    def tick(self, k, t, measurement):
        self.seen.append((k, t, measurement.t))
        return self.inner.tick(k, t, measurement)


@pytest.mark.parametrize(
    "overrides",
    [
        {"duration": 3},
        {"duration": 3, "controller.delay": 0.0125},
        {"duration": 3, "controller.type": "kinematic"},
        {"duration": 2, "controller.rac.joint_mode": "torque"},
    ],
)
def test_a_forwarding_python_controller_reproduces_the_builtin_run(overrides):
    sc = uvms.load_scenario("case1", overrides)
    builtin = uvms.run(sc)
    forwarding = Forwarding()
    python = uvms.run(sc, forwarding)
    np.testing.assert_array_equal(python.array, builtin.array)
    assert python.summary_json == builtin.summary_json
    # one tick per period, k and t as the runner counts them, the measurement sampled at t
    T = sc.controller.period
    assert [k for k, _, _ in forwarding.seen] == list(range(builtin.rows))
    for k, t, mt in forwarding.seen:
        assert t == pytest.approx(k * T, abs=1e-12)
        assert mt == pytest.approx(t, abs=1e-12)


def test_builtin_controller_objects_run_directly():
    sc = uvms.load_scenario("case1", {"duration": 2})
    c = sc.make_controller()
    assert isinstance(c, uvms.RacController)
    np.testing.assert_array_equal(uvms.run(sc, c).array, uvms.run(sc).array)


class Failing(uvms.Controller):
    def tick(self, k, t, measurement):
        if k == 4:
            return self.fail_here(k)
        return self.command

    def fail_here(self, k):
        raise ZeroDivisionError(f"no gain left at tick {k}")


def test_an_exception_in_tick_stops_the_run_with_its_traceback_and_the_partial_log(tmp_path):
    sc = uvms.load_scenario("case1", {"duration": 2})
    with pytest.raises(uvms.ControllerError) as info:
        uvms.run(sc, Failing())
    err = info.value
    assert isinstance(err.__cause__, ZeroDivisionError)
    assert "no gain left at tick 4" in str(err)
    frames = [f.name for f in traceback.extract_tb(err.__cause__.__traceback__)]
    assert "fail_here" in frames
    result = err.result
    assert result.rows == 4  # ticks 0-3 logged
    status = result.summary["status"]
    assert status["outcome"] == "controller_error"
    assert status["t_stop_s"] == pytest.approx(0.2)
    assert "ZeroDivisionError: no gain left at tick 4" in status["message"]
    log, summary = result.save(str(tmp_path))
    assert log.endswith("log.partial.csv") and summary.endswith("summary.partial.json")


class WrongSize(uvms.Controller):
    def tick(self, k, t, measurement):
        return uvms.ControlCommand(2, 6)


class NotACommand(uvms.Controller):
    def tick(self, k, t, measurement):
        return [0.0] * 6


def test_a_wrong_command_is_refused():
    sc = uvms.load_scenario("case1", {"duration": 1})
    with pytest.raises(uvms.ControllerError, match="command for 2 joints and 6 thrusters; the model has 6 and 6"):
        uvms.run(sc, WrongSize())
    with pytest.raises(uvms.ControllerError, match="must return a uvms.ControlCommand, got a list"):
        uvms.run(sc, NotACommand())
    with pytest.raises(TypeError, match="tick"):
        uvms.run(sc, object())


def test_a_station_keeping_controller_in_python_holds_the_vehicle():
    """A PD law on the vehicle through the thruster allocation keeps the vehicle near its
    station while the arms hold still: behaviour, not a number from our own output."""

    class StationKeeper(uvms.Controller):
        def reset(self, scenario):
            super().reset(scenario)
            self.alloc = uvms.ThrusterAllocation(scenario.model, scenario.controller.dead_band)
            self.r_d = np.array(scenario.base_position)

        def tick(self, k, t, m):
            e = self.r_d - m.base_position
            wrench = np.concatenate([40 * e - 120 * m.base_velocity[:3], -20 * m.base_rpy - 10 * m.base_velocity[3:]])
            self.alloc.allocate(wrench, uvms.rpy_to_matrix(m.base_rpy), self.command)
            self.command.joint[:] = 0.0
            return self.command

    sc = uvms.load_scenario("case1", {"duration": 10, "trajectory.start": 100})
    r = uvms.run(sc, StationKeeper())
    assert r.completed
    assert np.abs(r["base_err_x_m"]).max() < 0.05
    assert np.abs(r["base_err_yaw_rad"]).max() < 0.1


def test_ctrl_c_stops_a_run_and_keeps_the_partial_result():
    """SIGINT (here from a timer, as _thread.interrupt_main) while C++ runs: the runner stops at
    its next look at Python's signal flag and run() raises KeyboardInterrupt with the result."""
    import _thread
    import signal

    sc = uvms.load_scenario("case1", {"duration": 4000})  # seconds of computing if not stopped
    # Python's own SIGINT handler, whatever this process inherited (a shell's background job
    # starts with SIGINT ignored, and interrupt_main then does nothing)
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt) as info:
            uvms.run(sc)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    result = info.value.result
    status = result.summary["status"]
    assert status["outcome"] == "interrupted"
    assert 0 < result.rows < 80001
    assert status["t_stop_s"] < 4000
