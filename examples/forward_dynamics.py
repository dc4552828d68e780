#!/usr/bin/env python3
"""Forward dynamics of the paper's robot at a random state, by both algorithms.

Shows the Model/Data/State API and the algorithms of eq. 1-13: the articulated-body algorithm
(uvms.forward_dynamics) and the mass-matrix route (uvms.forward_dynamics_crba) give the same
ζ̇; inverse dynamics of that ζ̇ gives back the input u (eq. 13); the mass matrix is symmetric
positive definite; the momentum s = [η; μ] summed over the bodies equals C ν_0 + D φ̇ (eq. 8),
and the kinetic energy equals ½ ζᵀ M ζ. Exits 1 if a check fails.

Run:  python3 examples/forward_dynamics.py [--seed N]
"""

import argparse
import sys

import numpy as np

import uvms


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1, help="seed of the random state (default 1)")
    args = parser.parse_args()

    model = uvms.Model.default()  # the paper's robot: a vehicle and two 3-joint arms
    data = uvms.Data(model)  # the workspace: every algorithm writes its results here
    state = uvms.State(model)

    # a random state and input (r0, phi and zeta are writable views; rpy is set as a whole)
    rng = np.random.default_rng(args.seed)
    state.r0 = rng.uniform(-1.0, 1.0, 3)
    state.rpy = rng.uniform(-0.5, 0.5, 3)
    state.phi = rng.uniform(-np.pi, np.pi, model.njoints)
    state.zeta = np.concatenate([rng.normal(0.0, 0.1, 6), rng.normal(0.0, 0.5, model.njoints)])
    u = np.concatenate([rng.normal(0.0, 10.0, 6), rng.normal(0.0, 1.0, model.njoints)])

    # the results are read-only views into data, overwritten by the next call: copy to keep them
    zeta_dot_aba = uvms.forward_dynamics(model, data, state, u).copy()
    zeta_dot_crba = uvms.forward_dynamics_crba(model, data, state, u).copy()
    M = data.M.copy()  # forward_dynamics_crba leaves M(q) in data
    u_back = uvms.inverse_dynamics(model, data, state, zeta_dot_aba)

    scale = np.abs(zeta_dot_aba).max()
    agree = np.abs(zeta_dot_aba - zeta_dot_crba).max()
    residual = np.abs(u_back - u).max()
    print(f"model {model.name}: {model.nbodies} bodies, {model.njoints} joints, nv = {model.nv}")
    print("zeta_dot (ABA):", np.array2string(zeta_dot_aba, precision=4))
    print(f"max |ABA - CRBA|                       = {agree:.3e}  (max |zeta_dot| = {scale:.3g})")
    print(f"max |inverse_dynamics(zeta_dot) - u|   = {residual:.3e}")

    eigenvalues = np.linalg.eigvalsh(M)
    print(f"mass matrix: {M.shape[0]} x {M.shape[1]}, max |M - M^T| = {np.abs(M - M.T).max():.1e}, "
          f"smallest eigenvalue {eigenvalues[0]:.5g}, largest {eigenvalues[-1]:.5g}")

    # momentum and kinetic energy: kinematics, velocities and body inertias first
    uvms.forward_kinematics(model, data, state)
    uvms.forward_velocities(model, data, state)
    uvms.body_inertias(model, data)
    s = uvms.momentum(model, data).copy()
    C, D = uvms.momentum_matrices(model, data)
    s_eq8 = C @ state.zeta[:6] + D @ state.zeta[6:]
    energy = uvms.kinetic_energy(model, data)
    energy_M = 0.5 * state.zeta @ M @ state.zeta
    print("momentum s = [eta; mu]:", np.array2string(s, precision=4))
    print(f"max |s - (C nu_0 + D phi_dot)| (eq. 8) = {np.abs(s - s_eq8).max():.3e}")
    print(f"kinetic energy {energy:.6g} J (added mass included); "
          f"1/2 zeta^T M zeta = {energy_M:.6g} J")

    ok = (agree <= 1e-9 * max(scale, 1.0) and residual <= 1e-9 * max(np.abs(u).max(), 1.0)
          and eigenvalues[0] > 0.0 and np.abs(s - s_eq8).max() <= 1e-9 * max(np.abs(s).max(), 1.0)
          and abs(energy - energy_M) <= 1e-9 * max(energy, 1.0))
    print("all checks passed" if ok else "a check FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
