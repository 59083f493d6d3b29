# P4b, the other local optimum (seed section 4.2): the gripper of gripper_lift.yaml held above the
# ball, and only two things asked: the initial state, and the ball's height at the end. No grasp,
# no final state of the gripper, no force closure. The seed: "using a single finger to hit the ball
# into the air satisfies this problem statement". The guess is cto's default (initial state, with
# the ball's height interpolated to its goal; u and forces zero).
name: gripper_hit
description: Gripper above a ball; only the initial state and the ball's final height are given (the seed's "hit" optimum).

robot:
  urdf: ../robots/gripper.urdf
  actuators:
    - {joint: gripper_x,     effort: 20.0}
    - {joint: gripper_z,     effort: 20.0}
    - {joint: gripper_pitch, effort: 2.0}
    - {joint: finger_left,   effort: 1.0}
    - {joint: finger_right,  effort: 1.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {name: ball,   kind: ellipse, link: ball, center: [0, 0, 0], semi_axes: [0.05, 0.05]}

contacts:
  - {name: left_tip_ball,    link: left_tip,  surface: ball,   friction: 0.6}
  - {name: right_tip_ball,   link: right_tip, surface: ball,   friction: 0.6}
  - {name: palm_ball,        link: palm, point: [0, 0, -0.02], surface: ball, friction: 0.6}
  - {name: left_tip_ground,  link: left_tip,  surface: ground, friction: 0.5}
  - {name: right_tip_ground, link: right_tip, surface: ground, friction: 0.5}
  - {name: palm_ground,      link: palm, point: [0, 0, -0.02], surface: ground, friction: 0.5}
  - {name: ball_ground,      link: ball, radius: 0.05, surface: ground, friction: 0.5}

friction: {model: planar, max_sliding_speed: 10.0}

joint_limits:
  source: urdf
  joints: [gripper_pitch, finger_left, finger_right]
  override: {gripper_pitch: [-0.5, 0.5]}

dynamics:                              # backward Euler as eq. (7) and the seed's position-level eqs. (8), (13).
  integrator: backward_euler           # With discrete_gradient (no positive contact work) Ipopt does not
  contact_condition: position          # converge from this guess (3000 iterations in the ε = 1e-3 stage,
                                       # also warm-started from this optimum); under `position`
                                       # the palm bats the ball up with 3.7 J of contact work (verdict: solved_unphysical)

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.05}

initial:
  q: {ball_x: 0.0, ball_z: 0.05, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.15, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}
  v: {ball_x: 0.0, ball_z: 0.0, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.0, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}
final:
  q: {ball_z: 0.20}                    # the ball's goal height, nothing else

costs:                                 # the same effort as gripper_lift.yaml
  - {kind: effort, name: base_force, joints: [gripper_x, gripper_z]}
  - {kind: effort, name: joint_torque, weight: 100.0, joints: [gripper_pitch, finger_left, finger_right]}

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 1.0e-4, 0.0]
