# A planar one-legged spring hopper (robots/hopper.urdf, Raibert's hopper on its boom: the body
# slides in x and z without turning) hops periodically, at least 0.30 m per hop, minimizing the
# mechanical cost of transport. Hip and knee are actuated; the knee carries a spring (ours:
# 30 N m/rad about the standing knee, -1.0 rad) and its URDF stops as complementarity.
# No mode schedule and no hop are given: the guess stands still, slid over the stride. What
# makes it a hop and not a shuffle is said in the file, with the gait terms of issue 23:
# - swing_clearance: the foot is either loaded (at least 5 % of the weight) or 3 cm up, so it
#   cannot skim the floor;
# - duty_factor at_most 0.7: the foot is 3 cm up for at least 30 % of the period (a flight);
# - slip_work: a joule of friction work costs as much as a unit of cost of transport (m g d
#   joules of actuator work), so the foot lands and leaves without skidding.
# The start's height is free: periodic repeats it at the end (the gait chooses it).
name: hopper
description: Planar one-legged spring hopper, periodic hop of at least 0.30 m with a flight phase.

robot:
  urdf: ../robots/hopper.urdf
  actuators:
    - {joint: hip, effort: 40.0}
    - {joint: knee, effort: 40.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:                              # the foot sphere of the URDF (15 mm): the shank's rim stays above the floor
  - {name: foot, link: foot, radius: 0.015, surface: ground, friction: 0.8}

friction: {model: planar}

joint_limits: {source: urdf, joints: [knee]}

passive:
  - {kind: joint_spring, name: knee_spring, joint: knee, stiffness: 30.0, rest: -1.0}

horizon:
  steps: 30
  time_step: {kind: free_common, h_min: 0.01, h_max: 0.04, guess: 0.02}

initial:
  q: {base_x: 0.0}                     # the problem is invariant under translation in x

constraints:
  - {kind: periodic, q: [base_z, hip, knee]}          # every velocity repeats too (eq. 38)
  - {kind: stride, joint: base_x, min: 0.30}
  - {kind: swing_clearance, contacts: [foot], clearance: 0.03}
  - {kind: duty_factor, contacts: [foot], at_most: 0.7, clearance: 0.03}

costs:
  - {kind: cost_of_transport, distance: base_x}
  - {kind: slip_work, weight: 1.0}

initial_guess:                         # standing (hip 0.5, knee -1.0: the foot sphere on the floor), slid 0.30 m
  kind: interpolate
  states:
    - knot: 0
      q: {base_x: 0.0, base_z: 0.541549537134, hip: 0.5, knee: -1.0}
    - knot: 30
      q: {base_x: 0.30, base_z: 0.541549537134, hip: 0.5, knee: -1.0}
