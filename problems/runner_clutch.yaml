# The runner of runner.yaml (FastRunner-like, seed section 4.4) with its knee springs on clutches
# (seed eqs. 41-42: "an active clutch that connects a large suspensory spring to the knee joint
# during stance and then disconnects the spring during swing"): the same 800 N m/rad spring about
# 0.7 rad, times an engagement c in {0, 1} per step, which may switch only at a knot where the knee
# is at 0.7 rad. The half gait wraps onto its mirror, clutches included (symmetric.passive_pairs):
# the left clutch's engagement before step 1 is the right's over step 30 and the other way round,
# so eq. (42) holds at the wrap (knot 0) too, with no `initial` on either clutch.
# The guess is runner.yaml's standing guess with both clutches engaged throughout
# (initial_guess.passive). With the engagement's default guess 0 (free) a free stance knee cannot
# hold the runner and the solve did not converge (3330 iterations from this standing guess, measured
# with `initial: free` before the clutches were mirrored).
name: runner_clutch
description: The FastRunner-like runner of runner.yaml with its knee springs on clutches (eqs. 41-42), periodic run at 3 m/s.

robot:
  urdf: ../robots/runner.urdf
  actuators:
    - {joint: hip_left, effort: 150.0}
    - {joint: hip_right, effort: 150.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  # The tarsus is drawn as a 15 mm cylinder whose end is centred on the mtp joint, where the
  # toe1 contact's point is: with the ball of the foot loaded, the drawing's rim sinks by up to
  # its radius (6-7 mm measured at knots) although the contact point is on the floor. The body
  # check is told so here, for this pair only; a contact sphere of the drawing's radius would
  # make the two agree (not done: it changes the plan).
  bodies: {ignore: [{link: tarsus_left, surface: ground}, {link: tarsus_right, surface: ground}]}

contacts:                              # the mtp ball, the toe_mid joint and the toe tip of each foot
  - {name: toe1_left,  link: mtp_left_link,      surface: ground, friction: 1.0}
  - {name: toe2_left,  link: toe_mid_left_link,  surface: ground, friction: 1.0}
  - {name: toe3_left,  link: toe_tip_left_link,  point: [0, 0, -0.04], surface: ground, friction: 1.0}
  - {name: toe1_right, link: mtp_right_link,     surface: ground, friction: 1.0}
  - {name: toe2_right, link: toe_mid_right_link, surface: ground, friction: 1.0}
  - {name: toe3_right, link: toe_tip_right_link, point: [0, 0, -0.04], surface: ground, friction: 1.0}

joint_limits:                          # 16 stops: knee [0.5, 2.4], mtp [-2.2, -0.4], toes [-0.8, 0.3] rad
  source: urdf
  joints: [knee_left, mtp_left, toe_mid_left, toe_tip_left, knee_right, mtp_right, toe_mid_right, toe_tip_right]

passive:
  - {kind: clutch, name: knee_clutch_left,  joint: knee_left,  stiffness: 800.0, rest: 0.7}
  - {kind: clutch, name: knee_clutch_right, joint: knee_right, stiffness: 800.0, rest: 0.7}
  - {kind: joint_spring, name: mtp_spring_left,      joint: mtp_left,      stiffness: 30.0, rest: -1.9, damping: 0.2}
  - {kind: joint_spring, name: mtp_spring_right,     joint: mtp_right,     stiffness: 30.0, rest: -1.9, damping: 0.2}
  - {kind: joint_spring, name: toe_mid_spring_left,  joint: toe_mid_left,  stiffness: 10.0, rest: 0.0, damping: 0.2}
  - {kind: joint_spring, name: toe_mid_spring_right, joint: toe_mid_right, stiffness: 10.0, rest: 0.0, damping: 0.2}
  - {kind: joint_spring, name: toe_tip_spring_left,  joint: toe_tip_left,  stiffness: 10.0, rest: 0.0, damping: 0.2}
  - {kind: joint_spring, name: toe_tip_spring_right, joint: toe_tip_right, stiffness: 10.0, rest: 0.0, damping: 0.2}
  - {kind: tendon, name: strap_left,  a: {link: shank_left,  point: [0, 0, -0.05]}, b: {link: tarsus_left,  point: [0, 0, 0.06]},
     stiffness: 20000.0, rest_length: 0.47}
  - {kind: tendon, name: strap_right, a: {link: shank_right, point: [0, 0, -0.05]}, b: {link: tarsus_right, point: [0, 0, 0.06]},
     stiffness: 20000.0, rest_length: 0.47}
  - {kind: loop_closure, name: four_bar_left,  a: {link: rod_left,  point: [0, 0, -0.55]}, b: {link: tarsus_left,  point: [0, 0, 0.06]}, axes: [x, z]}
  - {kind: loop_closure, name: four_bar_right, a: {link: rod_right, point: [0, 0, -0.55]}, b: {link: tarsus_right, point: [0, 0, 0.06]}, axes: [x, z]}

dynamics: {integrator: backward_euler, contact_condition: discrete_gradient}

horizon:
  steps: 30
  time_step: {kind: free_common, h_min: 0.004, h_max: 0.008, guess: 0.008}

initial:
  q: {base_x: 0.0}

constraints:
  - kind: symmetric
    pairs: [[hip_left, hip_right], [knee_left, knee_right], [ankle_left, ankle_right], [rod_left, rod_right],
            [mtp_left, mtp_right], [toe_mid_left, toe_mid_right], [toe_tip_left, toe_tip_right]]
    exclude: {q: [base_x]}
    passive_pairs: [[knee_clutch_left, knee_clutch_right]]
  - {kind: stride, joint: base_x, min: 0.3}
  - {kind: com_velocity, min: 3.0}

costs:
  - {kind: cost_of_transport, distance: base_x}
  - {kind: effort, weight: 1.0e-5}

complementarity:
  form: relaxed
  schedule: [1.0e-2, 1.0e-3, 0.0]

solver:
  ipopt: {max_iter: 1500}

initial_guess:                         # runner.yaml's: standing on legs at 0.7 rad, toes flat 2 cm up, at 3 m/s; clutches engaged
  kind: interpolate
  passive: {knee_clutch_left: engaged, knee_clutch_right: engaged}
  states:
    - knot: 0
      q: {base_x: 0.0, base_z: 1.28, base_pitch: 0.0,
          hip_left: -0.15, knee_left: 0.7, rod_left: 0.7, ankle_left: -0.7, mtp_left: -1.4208, toe_mid_left: 0.0, toe_tip_left: 0.0,
          hip_right: -0.55, knee_right: 0.7, rod_right: 0.7, ankle_right: -0.7, mtp_right: -1.0208, toe_mid_right: 0.0, toe_tip_right: 0.0}
      v: {base_x: 3.0}
    - knot: 30
      q: {base_x: 0.72, base_z: 1.28, base_pitch: 0.0,
          hip_left: -0.55, knee_left: 0.7, rod_left: 0.7, ankle_left: -0.7, mtp_left: -1.0208, toe_mid_left: 0.0, toe_tip_left: 0.0,
          hip_right: -0.15, knee_right: 0.7, rod_right: 0.7, ankle_right: -0.7, mtp_right: -1.4208, toe_mid_right: 0.0, toe_tip_right: 0.0}
      v: {base_x: 3.0}
