# P4 (seed section 4.2, Fig. 4): a planar gripper (five actuated joints, three contact points)
# grasps a ball resting on the ground and lifts it to a strictly specified goal position while
# minimising effort. Seven possible contacts: each gripper point vs the ball, each gripper point
# vs the ground, the ball vs the ground; contacts between two moving bodies use the relative
# velocity of the two material points and equal-and-opposite forces (cto's ellipse geometry).
# As in the seed: an intermediate grasp state at a knot (the user's grasp: palm on the ball's top,
# ball still on the ground), the final state of ball and gripper, force closure on the ball before
# lifting, and a three-point initial guess (initial -> grasp -> final, linear) with zero inputs
# and forces. The order in which the fingers touch the ball is not given: the solver finds it.
#
# With the seed's statement alone (palm 18 cm above the ball, closure only around the grasp, plain
# effort) cto converges too, in ~55 s, to a legitimate but acrobatic optimum: the gripper drops onto
# the ball, flips over, kicks off the floor with a fingertip, knocks the ball up and catches it.
# Plain effort makes falling free and the floor a free source of upward impulse. What made the lift
# a lift (tried one at a time, then together): start 3 cm above the ball; hold
# the goal for the last two steps (no catching at an apex); force closure from the grasp to the end;
# the gripper may touch the floor but not push off it (0.5 N cap); torques weighted as forces at a
# 0.1 m lever; the palm's tilt limited to 0.5 rad; one more step in the epsilon schedule.
name: gripper_lift
description: Planar gripper grasps a ball on the ground and lifts it to a goal (effort, force closure from the grasp on).

robot:
  urdf: ../robots/gripper.urdf
  actuators:
    - {joint: gripper_x,     effort: 20.0}   # N
    - {joint: gripper_z,     effort: 20.0}   # N (the gripper and ball weigh 4.9 N)
    - {joint: gripper_pitch, effort: 2.0}    # N m
    - {joint: finger_left,   effort: 1.0}    # N m
    - {joint: finger_right,  effort: 1.0}    # N m

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {name: ball,   kind: ellipse, link: ball, center: [0, 0, 0], semi_axes: [0.05, 0.05]}   # a circle, r = 0.05 m

contacts:
  - {name: left_tip_ball,    link: left_tip,  surface: ball,   friction: 0.6}
  - {name: right_tip_ball,   link: right_tip, surface: ball,   friction: 0.6}
  - {name: palm_ball,        link: palm, point: [0, 0, -0.02], surface: ball, friction: 0.6}
  - {name: left_tip_ground,  link: left_tip,  surface: ground, friction: 0.5}
  - {name: right_tip_ground, link: right_tip, surface: ground, friction: 0.5}
  - {name: palm_ground,      link: palm, point: [0, 0, -0.02], surface: ground, friction: 0.5}
  - {name: ball_ground,      link: ball, radius: 0.05, surface: ground, friction: 0.5}

friction: {model: planar, max_sliding_speed: 10.0}

joint_limits:                          # URDF finger limits; the palm may tilt by 0.5 rad at most
  source: urdf
  joints: [gripper_pitch, finger_left, finger_right]
  override: {gripper_pitch: [-0.5, 0.5]}

dynamics:                              # backward Euler as eq. (7) and the seed's position-level eqs. (8), (13).
  integrator: backward_euler           # With discrete_gradient (no positive contact work) Ipopt does not
  contact_condition: position          # converge from this guess (3000 iterations in the ε = 1e-3 stage,
                                       # also warm-started from this optimum); under `position`
                                       # the contacts do 0.73 J of work on the ball and the gripper (verdict: solved_unphysical)

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.05}   # T = 1.0 s; grasp at knot 5 (0.25 s), held still from knot 18 (0.9 s)

initial:                               # palm 3 cm above the ball's top, fingers straight; all at rest
  q: {ball_x: 0.0, ball_z: 0.05, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.15, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}
  v: {ball_x: 0.0, ball_z: 0.0, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.0, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}
final:                                 # the goal: ball 0.15 m up and 0.10 m across, under the palm, at rest
  q: {ball_x: 0.10, ball_z: 0.20, gripper_x: 0.10, gripper_z: 0.27, gripper_pitch: 0.0}
  v: {ball_x: 0.0, ball_z: 0.0, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.0, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}

constraints:
  - kind: waypoint                     # the user's grasp: palm's underside on the ball's top, ball on the ground
    knot: 5
    q: {ball_x: 0.0, ball_z: 0.05, gripper_x: 0.0, gripper_z: 0.12, gripper_pitch: 0.0}
  - kind: force_closure                # from the grasp on: before lifting (the seed's) and, so that the ball
    object: ball                       # is carried rather than tossed and caught, while lifting; resist
    contacts: [left_tip_ball, right_tip_ball, palm_ball]   # 0.5 N pushes and 0.025 N m twists
    window: [5, 20]
    disturbance: 0.5
    torque_arm: 0.05
  - {kind: waypoint, knot: 18, q: {ball_x: 0.10, ball_z: 0.20, gripper_x: 0.10, gripper_z: 0.27, gripper_pitch: 0.0}}
  - {kind: waypoint, knot: 19, q: {ball_x: 0.10, ball_z: 0.20, gripper_x: 0.10, gripper_z: 0.27, gripper_pitch: 0.0}}
  - kind: force_cap                    # the gripper may touch the floor but not push off it
    contacts: [left_tip_ground, right_tip_ground, palm_ground]
    cap: 0.5
  - kind: force_cap                    # handle the ball gently: at most 8 N on each gripper point
    contacts: [left_tip_ball, right_tip_ball, palm_ball]
    cap: 8.0

costs:                                 # effort; torques weighted by 1/(0.1 m)^2, so a newton at a fingertip
  - {kind: effort, name: base_force, joints: [gripper_x, gripper_z]}                 # costs about as
  - {kind: effort, name: joint_torque, weight: 100.0, joints: [gripper_pitch, finger_left, finger_right]}   # much as one at the base
  - {kind: contact_force, name: grip_force, weight: 0.01, contacts: [left_tip_ball, right_tip_ball, palm_ball]}

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 1.0e-4, 0.0]

initial_guess:                         # the seed's three-point guess (initial -> grasp -> final); u and forces zero
  kind: interpolate
  states:
    - {knot: 0,  q: {ball_x: 0.0, ball_z: 0.05, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.15, gripper_pitch: 0.0, finger_left: 0.0, finger_right: 0.0}}
    - {knot: 5,  q: {ball_x: 0.0, ball_z: 0.05, ball_pitch: 0.0, gripper_x: 0.0, gripper_z: 0.12, gripper_pitch: 0.0, finger_left: 0.343, finger_right: 0.343}}
    - {knot: 20, q: {ball_x: 0.10, ball_z: 0.20, ball_pitch: 0.0, gripper_x: 0.10, gripper_z: 0.27, gripper_pitch: 0.0, finger_left: 0.343, finger_right: 0.343}}
