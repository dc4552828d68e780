"""NumPy in and out: results are views into the C++ memory (no copy; read-only for Data,
writable for State), array arguments are checked with a ValueError naming the function, the
argument and the size needed, and converted only where they must be."""

import numpy as np
import pytest

import uvms
from conftest import random_state, small_model


def test_results_are_views_into_data(model):
    data = uvms.Data(model)
    s = random_state(model, np.random.default_rng(1))
    a = uvms.forward_dynamics(model, data, s, np.zeros(model.nv))
    b = data.zeta_dot
    assert np.shares_memory(a, b)
    assert not a.flags.writeable
    first = a.copy()
    uvms.forward_dynamics(model, data, s, np.ones(model.nv))
    assert not np.array_equal(a, first)  # the view follows data: copy() keeps a result
    with pytest.raises(ValueError):
        a[0] = 1.0


def test_state_arrays_are_writable_views(model):
    s = uvms.State(model)
    s.phi[2] = 0.5
    assert s.phi[2] == 0.5
    zeta = s.zeta
    zeta[:] = 1.0
    assert np.all(s.zeta == 1.0)
    s.r0 = [1, 2, 3]  # a list, converted
    assert np.array_equal(s.r0, [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"phi must be a vector of njoints = 6 numbers, got an array of shape \(5,\)"):
        s.phi = np.zeros(5)
    with pytest.raises(ValueError, match="q0 must be a unit quaternion"):
        s.q0 = [1, 1, 0, 0]
    s.q0 = [0, 0, 0, 1]  # w, x, y, z: half a turn about z
    np.testing.assert_allclose(s.R0, np.diag([-1.0, -1.0, 1.0]), atol=1e-15)


@pytest.mark.parametrize(
    "bad, got",
    [
        (np.zeros(3), r"an array of shape \(3,\) and dtype float64"),
        (np.zeros((12, 1)), r"an array of shape \(12, 1\) and dtype float64"),
        (np.zeros(12, dtype=complex), r"an array of shape \(12,\) and dtype complex128"),
        (np.array(["a"] * 12), r"an array of shape \(12,\) and dtype <U1"),
        ("abc", "a str"),
        (None, "a NoneType"),
        ([1.0, 2.0], "a list"),
        ([1.0] * 11 + [True], r"a vector of nv = 12 numbers \(element 11 is a bool\), got a list"),
        ([1.0] * 11 + ["x"], r"a vector of nv = 12 numbers \(element 11 is a str\), got a list"),
    ],
)
def test_bad_arguments_name_the_function_and_argument(model, bad, got):
    data, s = uvms.Data(model), uvms.State(model)
    with pytest.raises(ValueError, match=r"^forward_dynamics: u must be " + (got if got.startswith("a vector") else "a vector of nv = 12 numbers, got " + got)):
        uvms.forward_dynamics(model, data, s, bad)


def test_real_array_likes_are_converted(model):
    data, s = uvms.Data(model), uvms.State(model)
    ref = uvms.forward_dynamics(model, data, s, np.arange(12.0)).copy()
    for u in (
        list(range(12)),
        tuple(float(x) for x in range(12)),
        [np.int64(x) for x in range(12)],
        np.arange(12),
        np.arange(12, dtype=np.float32),
        np.arange(24.0)[::2] / 2,  # not contiguous
        memoryview(np.arange(12.0)),
    ):
        np.testing.assert_array_equal(uvms.forward_dynamics(model, data, s, u), ref)


def test_state_of_another_model_is_refused(model):
    data = uvms.Data(model)
    with pytest.raises(ValueError, match=r"forward_kinematics.*state.phi"):
        uvms.forward_kinematics(model, data, uvms.State(small_model()))
    s = uvms.State(model)
    with pytest.raises(ValueError, match="zeta must be a vector of nv = 12"):
        s.zeta = np.zeros(5)
