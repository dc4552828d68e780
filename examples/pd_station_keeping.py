#!/usr/bin/env python3
"""A controller written in Python: PD station keeping of the vehicle, the arms held still.

StationKeeper subclasses uvms.Controller. At every tick (t = kT) it reads only the measurement
(tracked pose, estimated twist), computes a vehicle wrench u_0 = [f_0; τ_0] in Σ_I from the
position and attitude errors and the velocity, turns it into thruster voltages with
uvms.ThrusterAllocation, and commands zero joint rates. The C++ runner runs the plant (thrusters
with their dead band, servos, tracker noise) around it. The scenario is case 1 with the
trajectory's start moved after the end of the run, so that the arms do not move; the run is
repeated with the scenario's own RAC for comparison.

Run:  python3 examples/pd_station_keeping.py [--duration 40] [--out examples_out/pd_station_keeping]
"""

import argparse
import sys
from pathlib import Path

import numpy as np

import uvms


class StationKeeper(uvms.Controller):
    """u_0 = Kp e - Kd ν̂_0 about the vehicle's centre of mass (Σ_I), zero joint rates."""

    def __init__(self, kp=(40.0, 40.0, 40.0, 20.0, 20.0, 20.0),
                 kd=(120.0, 120.0, 120.0, 10.0, 10.0, 10.0)):
        self.kp = np.array(kp)  # N/m ×3, N m/rad ×3
        self.kd = np.array(kd)  # N s/m ×3, N m s/rad ×3

    def reset(self, scenario):
        super().reset(scenario)  # sizes self.command for the model (and its joint mode)
        self.allocation = uvms.ThrusterAllocation(scenario.model, scenario.controller.dead_band)
        self.position_d = np.array(scenario.base_position)  # station: the initial pose
        self.R_d = uvms.rpy_to_matrix(scenario.base_rpy)

    def tick(self, k, t, measurement):
        R = uvms.rpy_to_matrix(measurement.base_rpy)  # ^I R_0 as tracked
        E = self.R_d @ R.T  # attitude error as a rotation, Σ_I
        attitude_error = 0.5 * np.array([E[2, 1] - E[1, 2], E[0, 2] - E[2, 0], E[1, 0] - E[0, 1]])
        error = np.concatenate([self.position_d - measurement.base_position, attitude_error])
        u0 = self.kp * error - self.kd * measurement.base_velocity  # ν̂_0 = [ṙ_0; ω_0], Σ_I
        self.allocation.allocate(u0, R, self.command)  # thrusts, voltages, saturation flags
        self.command.joint[:] = 0.0  # joint servos in velocity mode: hold still
        return self.command


def max_errors(result):
    """Max abs vehicle position error (m) and attitude error (rad), per axis."""
    position = [np.abs(result[f"base_err_{a}_m"]).max() for a in "xyz"]
    attitude = [np.abs(result[f"base_err_{a}_rad"]).max() for a in ("roll", "pitch", "yaw")]
    return np.array(position), np.array(attitude)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=40.0, help="run length, s (default 40)")
    parser.add_argument("--out", type=Path, default=Path("examples_out/pd_station_keeping"),
                        help="output directory of the PD run's log.csv and summary.json")
    args = parser.parse_args()

    # case 1 with the arms still: their trajectory starts after the run has ended
    scenario = uvms.load_scenario(
        "case1", {"duration": args.duration, "trajectory.start": args.duration + 1.0})

    runs = {"PD (Python)": uvms.run(scenario, StationKeeper()),
            "RAC (built-in)": uvms.run(scenario)}
    runs["PD (Python)"].save(str(args.out))

    print(f"{scenario.name}, arms still, {scenario.duration:g} s, "
          f"tracker noise {scenario.sensors.position_noise:g} m / "
          f"{scenario.sensors.attitude_noise:g} rad")
    print(f"{'controller':<16} {'max |position error| x y z (m)':<34} "
          f"max |attitude error| roll pitch yaw (rad)")
    for name, result in runs.items():
        position, attitude = max_errors(result)
        print(f"{name:<16} {np.array2string(position, precision=4):<34} "
              f"{np.array2string(attitude, precision=4)}")
    pd = runs["PD (Python)"].summary
    print(f"PD run: {pd['status']['outcome']}, thruster-saturated ticks "
          f"{pd['status']['thruster_saturated_ticks']}; files in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
