# A quadruped nobody here wrote finds a periodic gait from a standing guess: solo12 of the Open
# Dynamic Robot Initiative (LAAS-CNRS, MPI-IS), loaded from the example-robot-data package
# (BSD-2-Clause; pip install example-robot-data). 2.5 kg, a free-flying base (pinocchio's
# free-flyer: root_joint.x ... root_joint.qw) and 12 actuated joints.
# Numbers: the standing pose is the package's SRDF "standing" state (base 0.235 m high); the
# feet are spheres of 0.019 m (their frames are 19.1 mm above the floor in that pose); torques
# are bounded by 2.7 N m, solo12's joint torque (Grimminger et al., RA-L 2020); rubber feet
# mu = 0.7. The URDF's joint limits are +-10 rad (placeholders), so only the knees get a
# stop, keeping their bend as in the standing pose.
# The gait is one period of 0.6 s (24 steps of 25 ms): every coordinate but x repeats, x
# advances at least 0.12 m, effort is minimised. Nothing says which feet touch when.
name: solo_trot
description: solo12 (example-robot-data) finds a periodic gait from a standing guess.

robot:
  urdf: {package: example-robot-data, path: robots/solo_description/robots/solo12.urdf}
  floating_base: true
  actuators:
    - {joint: FL_HAA, effort: 2.7}
    - {joint: FL_HFE, effort: 2.7}
    - {joint: FL_KFE, effort: 2.7}
    - {joint: FR_HAA, effort: 2.7}
    - {joint: FR_HFE, effort: 2.7}
    - {joint: FR_KFE, effort: 2.7}
    - {joint: HL_HAA, effort: 2.7}
    - {joint: HL_HFE, effort: 2.7}
    - {joint: HL_KFE, effort: 2.7}
    - {joint: HR_HAA, effort: 2.7}
    - {joint: HR_HFE, effort: 2.7}
    - {joint: HR_KFE, effort: 2.7}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:
  - {name: FL, link: FL_FOOT, radius: 0.019, surface: ground, friction: 0.7}
  - {name: FR, link: FR_FOOT, radius: 0.019, surface: ground, friction: 0.7}
  - {name: HL, link: HL_FOOT, radius: 0.019, surface: ground, friction: 0.7}
  - {name: HR, link: HR_FOOT, radius: 0.019, surface: ground, friction: 0.7}

friction: {model: polyhedral, directions: 4, max_sliding_speed: 10.0}

joint_limits:
  source: urdf
  joints: [FL_KFE, FR_KFE, HL_KFE, HR_KFE]
  override: {FL_KFE: [-2.8, -0.2], FR_KFE: [-2.8, -0.2], HL_KFE: [0.2, 2.8], HR_KFE: [0.2, 2.8]}

dynamics:
  integrator: backward_euler
  contact_condition: discrete_gradient

horizon:
  steps: 24
  time_step: {kind: fixed, h: 0.025}   # T = 0.6 s

initial:
  q: {root_joint.x: 0.0, root_joint.y: 0.0}

constraints:
  - kind: periodic                      # eq. (38); the base's quaternion repeats through log3
    q: [root_joint.y, root_joint.z, root_joint.qx, root_joint.qy, root_joint.qz, root_joint.qw,
        FL_HAA, FL_HFE, FL_KFE, FR_HAA, FR_HFE, FR_KFE, HL_HAA, HL_HFE, HL_KFE, HR_HAA, HR_HFE, HR_KFE]
  - {kind: stride, joint: root_joint.x, min: 0.12}

costs:
  - {kind: effort, weight: 1.0}

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 0.0]

initial_guess:                          # standing still, the base slid forward by the stride
  kind: interpolate
  states:
    - knot: 0
      q: &stand {root_joint.x: 0.0, root_joint.y: 0.0, root_joint.z: 0.235, root_joint.qx: 0.0, root_joint.qy: 0.0,
                 root_joint.qz: 0.0, root_joint.qw: 1.0, FL_HAA: 0.1, FL_HFE: 0.8, FL_KFE: -1.6, FR_HAA: -0.1,
                 FR_HFE: 0.8, FR_KFE: -1.6, HL_HAA: 0.1, HL_HFE: -0.8, HL_KFE: 1.6, HR_HAA: -0.1, HR_HFE: -0.8,
                 HR_KFE: 1.6}
    - knot: 24
      q: {<<: *stand, root_joint.x: 0.12}

solver:
  ipopt: {max_iter: 3000}
