# A free 2 kg box (robots/free_box.urdf on a floating base: pinocchio's free flyer, position and
# unit quaternion) let go 0.15 m above the floor, tilted by roll 0.2, pitch -0.1 and yaw 0.3 rad,
# with no input at all: it falls, lands on a corner, rocks down onto its bottom face and comes to
# rest with its centre 0.05 m (half its height) above the floor. Nobody tells the solver when or
# where it lands: the plan is a simulation found by the complementarity constraints, checked by
# the physical verdict and by `cto replay` (the LCP stepper with the same polyhedral cone).
name: box_drop
description: A tilted box dropped on the floor on a free-flyer base (3D polyhedral cone, d = 4).

robot:
  urdf: ../robots/free_box.urdf
  floating_base: true                  # coordinates root_joint.x .. root_joint.qw, velocities root_joint.vx .. root_joint.wz

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:                              # the eight corners of the 0.3 x 0.2 x 0.1 m box
  - {name: bottom_1, link: box, point: [ 0.15,  0.1, -0.05], surface: ground, friction: 0.5}
  - {name: bottom_2, link: box, point: [-0.15,  0.1, -0.05], surface: ground, friction: 0.5}
  - {name: bottom_3, link: box, point: [-0.15, -0.1, -0.05], surface: ground, friction: 0.5}
  - {name: bottom_4, link: box, point: [ 0.15, -0.1, -0.05], surface: ground, friction: 0.5}
  - {name: top_1,    link: box, point: [ 0.15,  0.1,  0.05], surface: ground, friction: 0.5}
  - {name: top_2,    link: box, point: [-0.15,  0.1,  0.05], surface: ground, friction: 0.5}
  - {name: top_3,    link: box, point: [-0.15, -0.1,  0.05], surface: ground, friction: 0.5}
  - {name: top_4,    link: box, point: [ 0.15, -0.1,  0.05], surface: ground, friction: 0.5}

friction: {model: polyhedral, directions: 4, max_sliding_speed: 10.0}

joint_limits: {source: "off"}

dynamics:
  integrator: backward_euler
  contact_condition: discrete_gradient

horizon:
  steps: 30
  time_step: {kind: fixed, h: 0.02}    # T = 0.6 s

initial:                               # the base pose by position and roll-pitch-yaw (or root_joint.x ... root_joint.qw)
  q: {root_joint: {position: [0.0, 0.0, 0.2], rpy: [0.2, -0.1, 0.3]}}
  v: {root_joint: {linear: [0.0, 0.0, 0.0], angular: [0.0, 0.0, 0.0]}}   # the base's twist in its own frame (or root_joint.vx ... root_joint.wz)

initial_guess:                         # from the start pose down to a resting one (without it, ~2,300 iterations instead of ~120)
  kind: interpolate
  states:
    - {knot: 0, q: {root_joint: {position: [0.0, 0.0, 0.2], rpy: [0.2, -0.1, 0.3]}}}
    - {knot: 30, q: {root_joint: {position: [0.0, 0.0, 0.05], rpy: [0.0, 0.0, 0.3]}}}

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 0.0]
