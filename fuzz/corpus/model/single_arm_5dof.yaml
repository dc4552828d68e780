# Test model: the paper's vehicle with ONE arm of five revolute joints with mixed axes (z, y, x, a
# skewed unit axis, z), non-trivial origin rotations, links along different own axes, a full
# (non-diagonal) inertia and added mass on link 4, the CoM of link 2 off its axis, and centres of
# buoyancy apart from the centres of mass on links 1, 2 and 5. Schema: docs/model_format.md.
# Links are solid cylinders (inertias and added masses of a cylinder, rounded to 4 digits); the
# whole system is about neutrally buoyant.

name: single_arm_5dof

environment:
  fluid_density: 1000.0
  gravity: [0.0, 0.0, 9.81]
  current: [0.0, 0.0, 0.0]

vehicle:
  name: vehicle
  mass: 104.52
  inertia: [2.4, 2.4, 2.4]
  # (111.12 kg total − 3.2712 kg of link displacement) / ρ
  volume: 0.107849
  center_of_buoyancy: [0.0, 0.0, -0.03]
  added_mass: [73.19, 30.57, 99.54]
  added_inertia: [0.64, 1.28, 0.64]
  box: [0.870, 0.640, 0.335]
  drag_coefficient: [1.2, 1.2, 1.2]

thrust_curve:
  dead_band: 1.2
  max_voltage: 4.0
  forward: [1.341, -1.363, -0.026]
  reverse: [-0.763, -0.835, 0.019]

thrusters:
  - {name: horizontal_port,      position: [0.0, -0.25, 0.0], direction: [1.0, 0.0, 0.0]}
  - {name: horizontal_starboard, position: [0.0, 0.25, 0.0],  direction: [1.0, 0.0, 0.0]}
  - {name: vertical_fore,        position: [0.35, 0.0, 0.0],  direction: [0.0, 0.0, 1.0]}
  - {name: vertical_aft,         position: [-0.35, 0.0, 0.0], direction: [0.0, 0.0, 1.0]}
  - {name: lateral_top,          position: [0.0, 0.0, -0.16], direction: [0.0, 1.0, 0.0]}
  - {name: lateral_bottom,       position: [0.0, 0.0, 0.16],  direction: [0.0, 1.0, 0.0]}

arms:
  - name: arm
    joints:
      - name: shoulder_roll        # axis z of a frame pitched 90°: along vehicle +x
        origin: {xyz: [0.435, 0.0, 0.12], rpy_deg: [0.0, 90.0, 0.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 6.0, speed_limit: 6.5}
        link:
          name: link_1             # along its own z; the housing's air pocket lifts the CoB
          mass: 2.0
          inertia: [2.679e-3, 2.679e-3, 2.025e-3]
          com: [0.0, 0.0, 0.05]
          volume: 6.36173e-4
          center_of_buoyancy: [0.0, 0.004, 0.045]
          added_mass: [0.6362, 0.6362, 0.06362]
          added_inertia: [0.5301e-3, 0.5301e-3, 0.06441e-3]
          drag_coefficient: 1.0
          diameter: 0.09
          tip: [0.0, 0.0, 0.10]
      - name: shoulder_pitch       # axis y
        origin: {xyz: [0.0, 0.0, 0.10], rpy_deg: [90.0, 0.0, 0.0]}
        axis: [0.0, 1.0, 0.0]
        servo: {torque_limit: 6.0, speed_limit: 6.5}
        link:
          name: link_2             # along its own x; the cable run puts the CoM off the axis
          mass: 1.8
          inertia: [1.44e-3, 10.09e-3, 10.09e-3]
          com: [0.125, 0.0, 0.004]
          volume: 1.25664e-3
          center_of_buoyancy: [0.125, 0.0, 0.0]
          added_mass: [0.1257, 1.257, 1.257]
          added_inertia: [0.1005e-3, 6.545e-3, 6.545e-3]
          drag_coefficient: 1.1
          diameter: 0.08
          tip: [0.25, 0.0, 0.0]
      - name: elbow_roll           # axis x
        origin: {xyz: [0.25, 0.0, 0.0], rpy_deg: [0.0, 0.0, 30.0]}
        axis: [1.0, 0.0, 0.0]
        servo: {torque_limit: 3.8, speed_limit: 6.5}
        link:
          name: link_3             # along its own y
          mass: 1.2
          inertia: [2.618e-3, 0.735e-3, 2.618e-3]
          com: [0.0, 0.075, 0.0]
          volume: 5.77268e-4
          center_of_buoyancy: [0.0, 0.075, 0.0]
          added_mass: [0.5773, 0.05773, 0.5773]
          added_inertia: [1.082e-3, 0.03536e-3, 1.082e-3]
          drag_coefficient: 1.0
          diameter: 0.07
          tip: [0.0, 0.15, 0.0]
      - name: wrist_skew           # a skewed unit axis
        origin: {xyz: [0.0, 0.15, 0.0], rpy: [-0.7853981634, 0.1745329252, 0.0]}
        axis: [0.0, 0.6, 0.8]
        servo: {torque_limit: 3.8, speed_limit: 6.5}
        link:
          name: link_4             # along (0.6, 0, 0.8) of its own frame: full inertia
          mass: 1.0
          inertia: [[2.439e-3, 0.0, -1.492e-3], [0.0, 3.558e-3, 0.0], [-1.492e-3, 0.0, 1.569e-3]]
          com: [0.06, 0.0, 0.08]
          volume: 5.65487e-4
          center_of_buoyancy: [0.06, 0.0, 0.08]
          added_mass: [[0.3823, 0.0, -0.2443], [0.0, 0.5655, 0.0], [-0.2443, 0.0, 0.2398]]
          added_inertia: [[1.216e-3, 0.0, -0.8926e-3], [0.0, 1.885e-3, 0.0],
                          [-0.8926e-3, 0.0, 0.6949e-3]]
          drag_coefficient: 0.9
          diameter: 0.06
          tip: [0.12, 0.0, 0.16]
      - name: wrist_roll           # axis z, along link 4's direction
        origin: {xyz: [0.12, 0.0, 0.16], rpy_deg: [0.0, 36.8698976, 0.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 2.0, speed_limit: 6.5}
        link:
          name: gripper            # along its own z; heavy jaws, a float on one side
          mass: 0.6
          inertia: [0.8138e-3, 0.8138e-3, 0.1875e-3]
          com: [0.0, 0.0, 0.07]
          volume: 2.35619e-4
          center_of_buoyancy: [0.003, 0.0, 0.06]
          added_mass: [0.2356, 0.2356, 0.02356]
          added_inertia: [0.2827e-3, 0.2827e-3, 0.007363e-3]
          drag_coefficient: 1.2
          diameter: 0.05
          tip: [0.0, 0.0, 0.12]

reference_configuration:
  joint_angles_deg: [10.0, -30.0, 20.0, 45.0, -15.0]
