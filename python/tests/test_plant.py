"""Plant.step from Python: each integrator by its scenario name, and a bad name refused with the
names it takes."""

import numpy as np
import pytest

import uvms


def test_every_integrator_steps_and_a_bad_name_is_refused():
    """Plant.step takes each of the scenario's integrator names; the exponential method at twice
    RK4's step ends close to RK4 (their own accuracy is the C++ tests' and the step study's)."""
    m = uvms.Model.default()
    s = uvms.State(m)
    s.phi = np.deg2rad([0, -100, 100, 0, 100, -100])
    ends = {}
    for name, h in [("rk4", 0.005), ("rk6", 0.005), ("etdrk4", 0.01), ("exprk4", 0.01)]:
        plant = uvms.Plant(m, s, seed=1)
        plant.set_velocity_commands(np.full(m.njoints, 0.1))
        for _ in range(round(0.4 / h)):
            plant.step(h, integrator=name)
        ends[name] = plant.state.phi
    for name in ("rk6", "etdrk4", "exprk4"):
        np.testing.assert_allclose(ends[name], ends["rk4"], rtol=0, atol=1e-5)
    # the servos moved the joints: the comparison is not of a plant at rest
    assert np.abs(ends["rk4"] - s.phi).max() > 0.03
    with pytest.raises(ValueError, match="'rk4', 'rk6', 'etdrk4' or 'exprk4', got 'euler'"):
        plant.step(0.01, integrator="euler")
