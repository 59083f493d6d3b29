# Unitree go1 (example-robot-data) walks 0.1 m forward in 0.6 s from standing to standing (its SRDF "standing" pose, the base at 0.27382640276 m: the foot spheres on the floor to 1e-11 m, since a stand fixed at the start and the end carries the weight there and λ φ must vanish; the SRDF-rounded 0.2738 puts them 26 µm inside it), effort minimised; nothing says which feet touch when: a shuffle or a few steps, no feet through the floor.
name: go1_walk
description: Unitree go1 (example-robot-data) moves 0.1 m forward from standing to standing.

robot:
  urdf: {package: example-robot-data, path: robots/go1_description/urdf/go1.urdf}
  floating_base: true
  actuators:                           # the URDF's efforts (N m)
    - {joint: FL_hip_joint, effort: 23.7}
    - {joint: FL_thigh_joint, effort: 23.7}
    - {joint: FL_calf_joint, effort: 35.55}
    - {joint: FR_hip_joint, effort: 23.7}
    - {joint: FR_thigh_joint, effort: 23.7}
    - {joint: FR_calf_joint, effort: 35.55}
    - {joint: RL_hip_joint, effort: 23.7}
    - {joint: RL_thigh_joint, effort: 23.7}
    - {joint: RL_calf_joint, effort: 35.55}
    - {joint: RR_hip_joint, effort: 23.7}
    - {joint: RR_thigh_joint, effort: 23.7}
    - {joint: RR_calf_joint, effort: 35.55}

passive:
  - {kind: urdf_dynamics, damping: read, friction: ignore}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:                              # the URDF's foot spheres (collision radius 0.02 m)
  - {name: FL, link: FL_foot, radius: 0.02, surface: ground, friction: 0.7}
  - {name: FR, link: FR_foot, radius: 0.02, surface: ground, friction: 0.7}
  - {name: RL, link: RL_foot, radius: 0.02, surface: ground, friction: 0.7}
  - {name: RR, link: RR_foot, radius: 0.02, surface: ground, friction: 0.7}

friction: {model: polyhedral, directions: 4}

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.03}

initial:                               # SRDF "standing", the base raised so the foot spheres touch the floor
  q: &stand {root_joint: {position: [0.0, 0.0, 0.27382640276], rpy: [0.0, 0.0, 0.0]},
             FL_hip_joint: 0.0, FL_thigh_joint: 0.8, FL_calf_joint: -1.853,
             FR_hip_joint: 0.0, FR_thigh_joint: 0.8, FR_calf_joint: -1.853,
             RL_hip_joint: 0.0, RL_thigh_joint: 0.8, RL_calf_joint: -1.853,
             RR_hip_joint: 0.0, RR_thigh_joint: 0.8, RR_calf_joint: -1.853}
  v: {root_joint: {linear: [0.0, 0.0, 0.0], angular: [0.0, 0.0, 0.0]}}
final:
  q: {<<: *stand, root_joint: {position: [0.1, 0.0, 0.27382640276], rpy: [0.0, 0.0, 0.0]}}
  v: {root_joint: {linear: [0.0, 0.0, 0.0], angular: [0.0, 0.0, 0.0]}}

costs:
  - {kind: effort, weight: 1.0}
