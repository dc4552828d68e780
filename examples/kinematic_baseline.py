"""The kinematic baseline controller (design §7) written in Python, as a uvms.Controller.

It re-implements, in NumPy, what the C++ KinematicController does at each tick
(src/control/kinematic_controller.cpp):

- inverse kinematics with the vehicle assumed at its desired pose: per arm a damped Newton step
  Δφ = Bpᵀ (Bp Bpᵀ + μ² E₃)⁻¹ e, Bp the position rows of eq. 3's B, at most 20 steps, until every
  tip is within 1e-10 m of p_d(t); warm-started from the last solution, at t and at t + T;
- the joint servo command φ̇_cmd = (φ_d(t + T) − φ_d(t)) / T + k_φ (φ_d(t) − φ);
- PD station keeping u_0 = [K_p,r e_r − K_d,r ṙ_0; K_p,ψ θ − K_d,ψ ω_0] in Σ_I, θ the rotation
  vector of R_d R_0ᵀ;
- the C++ thruster allocation (uvms.ThrusterAllocation) for the voltages.

Run as a program it runs case 1 with controller.type = kinematic twice, with the built-in
controller and with this one, and prints the largest absolute difference over the log:

    python examples/kinematic_baseline.py [--duration SECONDS]

It exits non-zero if the difference exceeds 1e-12. The two agree to rounding, not bit for bit:
the C++ build (-march=native) fuses multiply-adds (the position rows of u_0 are
fma(K_p, e_r, −K_d ṙ_0) there), Eigen solves the 3 × 3 system by LDLᵀ where NumPy uses LU, and
sums products in its own order. Only the voltages and joint commands reach the plant, and no
thrust of case 1 comes near a dead-band decision, so the rounding differences stay at that level.
The test suite imports PythonKinematic and compare() from this file (examples/ on sys.path).
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

import uvms

IK_MAX_STEPS = 20  # as KinematicController::kIkMaxSteps
IK_TOLERANCE = 1e-10  # m, as KinematicController::kIkTolerance
IK_DAMPING = 1e-3  # m, μ of the damped least squares


def rotation_vector(R: np.ndarray) -> np.ndarray:
    """θ = angle · axis of the rotation R, through its unit quaternion (as Eigen's AngleAxis from
    a matrix: well conditioned at small angles, where acos((tr R − 1) / 2) is not)."""
    t = R[0, 0] + R[1, 1] + R[2, 2]
    if t > 0.0:
        t = math.sqrt(t + 1.0)
        w = 0.5 * t
        t = 0.5 / t
        v = np.array([(R[2, 1] - R[1, 2]) * t, (R[0, 2] - R[2, 0]) * t, (R[1, 0] - R[0, 1]) * t])
    else:
        # the largest diagonal entry picks the quaternion component computed first
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        t = math.sqrt(R[i, i] - R[j, j] - R[k, k] + 1.0)
        v = np.zeros(3)
        v[i] = 0.5 * t
        t = 0.5 / t
        w = (R[k, j] - R[j, k]) * t
        v[j] = (R[j, i] + R[i, j]) * t
        v[k] = (R[k, i] + R[i, k]) * t
    n = float(np.linalg.norm(v))
    if n == 0.0:
        return np.zeros(3)
    angle = 2.0 * math.atan2(n, abs(w))
    return angle * v / (n if w >= 0.0 else -n)


class PythonKinematic(uvms.Controller):
    """The kinematic baseline: inverse kinematics at the desired vehicle pose, joint servos and a
    PD station keeper (design §7). Its model is the controller's own (uvms.controller_model)."""

    def reset(self, scenario: uvms.Scenario) -> None:
        super().reset(scenario)
        settings = scenario.controller
        self.model = uvms.controller_model(scenario.model, settings)
        self.data = uvms.Data(self.model)
        # the vehicle at its desired pose, for the inverse kinematics
        self.state = uvms.State(self.model)
        self.state.r0 = scenario.base_position
        self.state.rpy = scenario.base_rpy
        self.trajectory = scenario.tip_trajectory()
        self.allocation = uvms.ThrusterAllocation(self.model, settings.dead_band)
        self.T = settings.period
        self.kp = np.array(settings.kinematic.kp)
        self.kd = np.array(settings.kinematic.kd)
        self.joint_gain = settings.kinematic.joint_gain
        self.base_position_d = np.array(scenario.base_position)
        self.R_d = uvms.rpy_to_matrix(scenario.base_rpy)
        self.arms = [(arm.first_joint, arm.njoints) for arm in self.model.arms]
        self.phi_d = None

    def inverse_kinematics(self, t: float, phi: np.ndarray) -> bool:
        """Puts every tip on its path at t (damped Newton from phi, updated in place); whether it
        converged within IK_TOLERANCE."""
        for _ in range(IK_MAX_STEPS):
            self.state.phi = phi
            uvms.forward_kinematics(self.model, self.data, self.state)
            worst = 0.0
            for a, (first, n) in enumerate(self.arms):
                e = self.trajectory.position(a, t) - self.data.tip_position[a]
                worst = max(worst, float(np.linalg.norm(e)))
                _, B = uvms.arm_jacobians(self.model, self.data, a)
                Bp = B[:3]
                G = Bp @ Bp.T + IK_DAMPING**2 * np.eye(3)
                phi[first : first + n] += Bp.T @ np.linalg.solve(G, e)
            if worst < IK_TOLERANCE:
                return True
        return False

    def tick(self, k: int, t: float, m: uvms.Measurement) -> uvms.ControlCommand:
        cmd = self.command
        phi = np.array(m.joint_angles)
        if self.phi_d is None:
            self.phi_d = phi.copy()

        # joint targets now and one period ahead, warm-started from the last solution
        now = self.inverse_kinematics(t, self.phi_d)
        phi_d_next = self.phi_d.copy()
        ahead = self.inverse_kinematics(t + self.T, phi_d_next)
        cmd.events.ik_unconverged = not (now and ahead)
        cmd.joint = (phi_d_next - self.phi_d) / self.T + self.joint_gain * (self.phi_d - phi)

        # PD station keeping in Σ_I: position error and the rotation vector of R_d R_0ᵀ
        R0 = uvms.rpy_to_matrix(m.base_rpy)
        theta = rotation_vector(self.R_d @ R0.T)
        e_r = self.base_position_d - m.base_position
        v = m.base_velocity
        u0 = np.concatenate(
            [self.kp[:3] * e_r - self.kd[:3] * v[:3], self.kp[3:] * theta - self.kd[3:] * v[3:]]
        )
        cmd.base_wrench[:] = u0
        self.allocation.allocate(u0, R0, cmd)
        return cmd


TOLERANCE = 1e-12  # the agreement issue 12 asks for, over every log column


def scenario(duration: float | None = None) -> uvms.Scenario:
    """Case 1 with the kinematic baseline (shortened to `duration` s when given)."""
    overrides: dict[str, object] = {"controller.type": "kinematic"}
    if duration is not None:
        overrides["duration"] = duration
    return uvms.load_scenario("case1", overrides)


def differences(duration: float | None = None) -> tuple[uvms.RunResult, np.ndarray]:
    """The built-in run and |built-in − Python| entry by entry (rows × columns of the log);
    an entry NaN in one log and not in the other counts as an infinite difference."""
    builtin = uvms.run(scenario(duration))
    python = uvms.run(scenario(duration), PythonKinematic())
    a, b = np.array(builtin.array), np.array(python.array)
    if a.shape != b.shape:
        raise RuntimeError(f"the logs differ in shape: {a.shape} and {b.shape}")
    d = np.abs(a - b)
    nan_a, nan_b = np.isnan(a), np.isnan(b)
    d[nan_a & nan_b] = 0.0
    d[nan_a != nan_b] = math.inf
    return builtin, d


def compare(duration: float | None = None) -> float:
    """The largest absolute difference over every log column between case 1 run with the
    built-in kinematic controller and with PythonKinematic (the whole 40 s by default)."""
    _, d = differences(duration)
    return float(d.max()) if d.size else 0.0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=None,
                        help="run length, s (default: the scenario's, 40 s)")
    args = parser.parse_args(argv)
    builtin, d = differences(args.duration)
    a = builtin.array
    worst = d.max(axis=0)
    print(f"case 1, kinematic baseline, t = 0 to {a[-1, 0]:g} s: {a.shape[0]} rows × "
          f"{a.shape[1]} columns, built-in controller against PythonKinematic")
    differing = np.flatnonzero(d.max(axis=1))
    if differing.size == 0:
        print("the logs are identical")
        return 0
    print(f"rows that differ: {differing.size}, the first at t = {a[differing[0], 0]:g} s")
    print("largest |built-in − Python| by column:")
    for j in np.argsort(worst)[::-1][:5]:
        i = int(np.argmax(d[:, j]))
        print(f"  {builtin.columns[j]:<22} {worst[j]:.3g} at t = {a[i, 0]:g} s")
    verdict = "within" if worst.max() <= TOLERANCE else "NOT within"
    print(f"largest over the log: {worst.max():.3g}, {verdict} {TOLERANCE:g}")
    return 0 if worst.max() <= TOLERANCE else 1


if __name__ == "__main__":
    sys.exit(main())
