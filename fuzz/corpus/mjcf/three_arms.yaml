# Test model: the paper's vehicle with THREE arms of 3, 2 and 4 revolute joints, mounted at the
# bow, on the port side and under the hull, in different orientations. Schema:
# docs/model_format.md. Links are solid cylinders (inertias and added masses of a cylinder,
# rounded to 4 digits); the whole system is about neutrally buoyant.

name: three_arms

environment:
  fluid_density: 1000.0
  gravity: [0.0, 0.0, 9.81]

effects: {added_mass: true, drag: true, gravity: true, buoyancy: true}

vehicle:
  mass: 104.52
  inertia: [2.4, 2.4, 2.4]
  # (118.62 kg total − 7.9584 kg of link displacement) / ρ
  volume: 0.110662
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
  - name: bow                      # at the bow, like the paper's arms, pointing forward
    joints:
      - name: bow_1
        origin: {xyz: [0.435, 0.0, 0.10], rpy_deg: [0.0, 90.0, 0.0]}
        servo: {torque_limit: 6.0, speed_limit: 6.5}
        link:
          mass: 2.0
          inertia: [2.679e-3, 2.679e-3, 2.025e-3]
          com: [0.0, 0.0, 0.05]
          volume: 6.36173e-4
          center_of_buoyancy: [0.0, 0.0, 0.05]
          added_mass: [0.6362, 0.6362, 0.06362]
          added_inertia: [0.5301e-3, 0.5301e-3, 0.06441e-3]
          drag_coefficient: 1.0
          diameter: 0.09
          tip: [0.0, 0.0, 0.10]
      - name: bow_2
        origin: {xyz: [0.0, 0.0, 0.10], rpy_deg: [180.0, -90.0, 0.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 6.0, speed_limit: 6.5}
        link:
          mass: 2.2
          inertia: [1.76e-3, 17.38e-3, 17.38e-3]
          com: [0.15, 0.0, 0.0]
          volume: 1.50796e-3
          center_of_buoyancy: [0.15, 0.0, 0.0]
          added_mass: [0.1508, 1.508, 1.508]
          added_inertia: [0.1206e-3, 11.31e-3, 11.31e-3]
          drag_coefficient: 1.0
          diameter: 0.08
          tip: [0.30, 0.0, 0.0]
      - name: bow_3
        origin: {xyz: [0.30, 0.0, 0.0], rpy_deg: [0.0, 0.0, -20.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 3.8, speed_limit: 6.5}
        link:
          mass: 1.2
          inertia: [0.735e-3, 6.617e-3, 6.617e-3]
          com: [0.13, 0.0, 0.0]
          volume: 9.62113e-4
          center_of_buoyancy: [0.125, 0.0, 0.0]
          added_mass: [0.09621, 0.9621, 0.9621]
          added_inertia: [0.05893e-3, 5.011e-3, 5.011e-3]
          drag_coefficient: 1.0
          diameter: 0.07
          tip: [0.25, 0.0, 0.0]
  - name: port                     # on the port side, first axis pointing outwards (−y)
    joints:
      - name: port_1
        origin: {xyz: [0.1, -0.32, 0.0], rpy_deg: [90.0, 0.0, 0.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 6.0, speed_limit: 6.5}
        link:
          mass: 1.5
          inertia: [2.4e-3, 2.4e-3, 1.2e-3]
          com: [0.0, 0.0, 0.06]
          volume: 6.03186e-4
          center_of_buoyancy: [0.0, 0.0, 0.06]
          added_mass: [0.6032, 0.6032, 0.06032]
          added_inertia: [0.7238e-3, 0.7238e-3, 0.04825e-3]
          drag_coefficient: 1.0
          diameter: 0.08
          tip: [0.0, 0.0, 0.12]
      - name: port_2
        origin: {xyz: [0.0, 0.0, 0.12], rpy_deg: [0.0, -90.0, 0.0]}
        axis: [0.0, 1.0, 0.0]
        servo: {torque_limit: 3.8, speed_limit: 6.5}
        link:
          mass: 1.0
          inertia: [0.45e-3, 10.43e-3, 10.43e-3]
          com: [0.18, 0.0, 0.0]
          volume: 9.89602e-4
          center_of_buoyancy: [0.175, 0.0, 0.003]
          added_mass: [0.09896, 0.9896, 0.9896]
          added_inertia: [0.04453e-3, 10.1e-3, 10.1e-3]
          drag_coefficient: 1.1
          diameter: 0.06
          tip: [0.35, 0.0, 0.0]
  - name: keel                     # under the hull, aft and to starboard, yawed 45°
    joints:
      - name: keel_1
        origin: {xyz: [-0.2, 0.1, 0.1675], rpy_deg: [0.0, 0.0, 45.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 6.0, speed_limit: 6.5}
        link:
          mass: 2.5
          inertia: [3.646e-3, 3.646e-3, 3.125e-3]
          com: [0.0, 0.0, 0.05]
          volume: 7.85398e-4
          center_of_buoyancy: [0.0, 0.0, 0.05]
          added_mass: [0.7854, 0.7854, 0.07854]
          added_inertia: [0.6545e-3, 0.6545e-3, 0.09817e-3]
          drag_coefficient: 1.0
          diameter: 0.10
          tip: [0.0, 0.0, 0.10]
      - name: keel_2
        origin: {xyz: [0.0, 0.0, 0.10], rpy_deg: [90.0, 0.0, 0.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 6.0, speed_limit: 6.5}
        link:
          mass: 2.0
          inertia: [1.6e-3, 15.8e-3, 15.8e-3]
          com: [0.15, 0.0, 0.0]
          volume: 1.50796e-3
          center_of_buoyancy: [0.15, 0.0, 0.0]
          added_mass: [0.1508, 1.508, 1.508]
          added_inertia: [0.1206e-3, 11.31e-3, 11.31e-3]
          drag_coefficient: 1.0
          diameter: 0.08
          tip: [0.30, 0.0, 0.0]
      - name: keel_3
        origin: {xyz: [0.30, 0.0, 0.0], rpy_deg: [0.0, 0.0, -30.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 3.8, speed_limit: 6.5}
        link:
          mass: 1.2
          inertia: [0.735e-3, 4.368e-3, 4.368e-3]
          com: [0.10, 0.0, 0.0]
          volume: 7.6969e-4
          center_of_buoyancy: [0.10, 0.0, 0.0]
          added_mass: [0.07697, 0.7697, 0.7697]
          added_inertia: [0.04714e-3, 2.566e-3, 2.566e-3]
          drag_coefficient: 1.0
          diameter: 0.07
          tip: [0.20, 0.0, 0.0]
      - name: keel_4
        origin: {xyz: [0.20, 0.0, 0.0], rpy_deg: [0.0, 90.0, 0.0]}
        axis: [0.0, 0.0, 1.0]
        servo: {torque_limit: 2.0, speed_limit: 6.5}
        link:
          mass: 0.5
          inertia: [0.4948e-3, 0.4948e-3, 0.1563e-3]
          com: [0.0, 0.0, 0.055]
          volume: 1.9635e-4
          center_of_buoyancy: [0.004, 0.0, 0.05]
          added_mass: [0.1963, 0.1963, 0.01963]
          added_inertia: [0.1636e-3, 0.1636e-3, 0.006136e-3]
          drag_coefficient: 1.2
          diameter: 0.05
          tip: [0.0, 0.0, 0.10]

reference_configuration:
  joint_angles: [0.0, 0.5, -0.5, 0.3, -0.8, 0.0, 0.6, -0.4, 0.0]
