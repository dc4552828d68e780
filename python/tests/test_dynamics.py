"""The algorithms from Python: cross-checks against the CLI (`uvms dynamics` prints eq. 13's
terms as JSON with full precision), between the two forward-dynamics algorithms, inverse against
forward dynamics, and physics (the mass matrix is symmetric positive definite, the kinetic energy
is ½ ζᵀ M ζ, s = C ν_0 + D φ̇)."""

import json

import numpy as np
import pytest

import uvms
from conftest import random_state, run_cli


def state_file(tmp_path, s: uvms.State, u) -> str:
    path = tmp_path / "state.json"
    path.write_text(
        json.dumps(
            {
                "base_position": list(s.r0),
                "base_quaternion": list(s.q0),
                "joint_angles": list(s.phi),
                "joint_velocities": list(s.zeta[6:]),
                "base_velocity": list(s.zeta[:6]),
                "u": list(u),
            }
        )
    )
    return str(path)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_matches_uvms_dynamics(cli, tmp_path, model, seed):
    rng = np.random.default_rng(seed)
    s = random_state(model, rng)
    u = rng.uniform(-5, 5, model.nv)
    path = state_file(tmp_path, s, u)
    out = run_cli(cli, "dynamics", "paper_uvms", "--state", path)
    assert out.returncode == 0, out.stderr
    ref = json.loads(out.stdout)
    # the state as the CLI read it back (the quaternion normalised again)
    s_file = uvms.load_state(model, path)
    data = uvms.Data(model)
    zeta_dot = uvms.forward_dynamics_crba(model, data, s_file, u).copy()
    np.testing.assert_array_equal(data.M, np.array(ref["M"]))
    np.testing.assert_array_equal(data.bias, np.array(ref["bias"]))
    np.testing.assert_array_equal(zeta_dot, np.array(ref["zeta_dot"]))
    uvms.forward_kinematics(model, data, s_file)
    uvms.forward_velocities(model, data, s_file)
    uvms.body_inertias(model, data)
    np.testing.assert_allclose(uvms.momentum(model, data), ref["momentum"], rtol=0, atol=1e-12)
    C, D = uvms.momentum_matrices(model, data)
    np.testing.assert_allclose(C, ref["C"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(D, ref["D"], rtol=0, atol=1e-12)
    assert uvms.kinetic_energy(model, data) == pytest.approx(ref["kinetic_energy"], rel=1e-12)


def test_forward_dynamics_algorithms_agree_and_invert(model):
    rng = np.random.default_rng(7)
    data = uvms.Data(model)
    for _ in range(10):
        s = random_state(model, rng)
        u = rng.uniform(-10, 10, model.nv)
        aba = uvms.forward_dynamics(model, data, s, u).copy()
        crba = uvms.forward_dynamics_crba(model, data, s, u).copy()
        np.testing.assert_allclose(aba, crba, rtol=1e-10, atol=1e-12)
        tau = uvms.inverse_dynamics(model, data, s, aba)
        np.testing.assert_allclose(tau, u, rtol=0, atol=1e-10 * (1 + np.abs(u).max()))


def test_mass_matrix_energy_and_momentum_matrices(model):
    rng = np.random.default_rng(8)
    data = uvms.Data(model)
    s = random_state(model, rng)
    uvms.forward_kinematics(model, data, s)
    uvms.forward_velocities(model, data, s)
    uvms.body_inertias(model, data)
    M = uvms.mass_matrix(model, data).copy()
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())
    assert np.linalg.eigvalsh(M).min() > 0
    assert uvms.kinetic_energy(model, data) == pytest.approx(0.5 * s.zeta @ M @ s.zeta, rel=1e-12)
    C, D = uvms.momentum_matrices(model, data)
    sm = uvms.momentum(model, data)
    np.testing.assert_allclose(C @ s.zeta[:6] + D @ s.zeta[6:], sm, rtol=0, atol=1e-12)


def test_arm_jacobians_give_the_tip_velocity(model):
    """ν_e = A ν_0 + B φ̇ (eq. 3) against a central difference of the tip position."""
    rng = np.random.default_rng(9)
    data = uvms.Data(model)
    s = random_state(model, rng)
    uvms.forward_kinematics(model, data, s)
    h = 1e-6
    for arm in range(model.narms):
        A, B = uvms.arm_jacobians(model, data, arm)
        first = model.arms[arm].first_joint
        n = model.arms[arm].njoints
        v = A @ s.zeta[:6] + B @ s.zeta[6 + first : 6 + first + n]

        # the base and joints moved along ζ for ±h: via the rpy-free path (rotation matrix)
        def tip(dt):
            moved = s.copy()
            moved.r0 = s.r0 + dt * s.zeta[:3]
            w = s.zeta[3:6] * dt
            angle = np.linalg.norm(w)
            k = w / angle
            K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
            dR = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * (K @ K)
            moved.rpy = uvms.matrix_to_rpy(dR @ s.R0)
            moved.phi = s.phi + dt * s.zeta[6:]
            d = uvms.Data(model)
            uvms.forward_kinematics(model, d, moved)
            return d.tip_position[arm].copy()

        fd = (tip(h) - tip(-h)) / (2 * h)
        np.testing.assert_allclose(v[:3], fd, rtol=0, atol=1e-7)


def test_external_forces_and_the_momentum_theorem(model):
    """ṡ = resultant external wrench plus the input about the origin: a central difference of
    s along the motion forward dynamics predicts (the momentum theorem, design §3)."""
    rng = np.random.default_rng(10)
    s = random_state(model, rng)
    u = rng.uniform(-5, 5, model.nv)
    data = uvms.Data(model)
    zd = uvms.forward_dynamics(model, data, s, u).copy()
    wrench = uvms.resultant_external_wrench(model, data)
    expected = wrench.copy()
    expected[:3] += u[:3]
    expected[3:] += u[3:6] + np.cross(s.r0, u[:3])

    def s_at(dt):
        x = s.copy()
        x.r0 = s.r0 + dt * s.zeta[:3] + 0.5 * dt * dt * zd[:3]
        w = s.zeta[3:6] * dt + 0.5 * dt * dt * zd[3:6]
        angle = np.linalg.norm(w)
        k = w / angle
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        dR = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * (K @ K)
        x.rpy = uvms.matrix_to_rpy(dR @ s.R0)
        x.phi = s.phi + dt * s.zeta[6:] + 0.5 * dt * dt * zd[6:]
        x.zeta = s.zeta + dt * zd
        d = uvms.Data(model)
        uvms.forward_kinematics(model, d, x)
        uvms.forward_velocities(model, d, x)
        uvms.body_inertias(model, d)
        return uvms.momentum(model, d).copy()

    h = 1e-5
    sdot = (s_at(h) - s_at(-h)) / (2 * h)
    np.testing.assert_allclose(sdot, expected, rtol=0, atol=1e-5 * (1 + np.abs(expected).max()))
