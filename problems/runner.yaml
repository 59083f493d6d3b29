# FastRunner-like runner (seed section 4.4, Figs. 7-8): robots/runner.urdf, a planar 25 kg biped
# of the seed's class: 13 DOF (17 coordinates less the two four-bars' 2 x 2 loop rows), only the
# two hips actuated, 6 toe contact points (three articulated toe segments per foot), 16 joint
# limits as complementarity (knee, mtp, toe_mid, toe_tip: two stops each), springs on the knees
# and the toe joints, a pull-only strap (tendon) behind each knee, and a parallelogram four-bar
# per leg (loop_closure) that keeps the tarsus parallel to the thigh. A periodic half gait (one
# step; the mirror of eq. 39) at >= 3 m/s, minimizing the mechanical cost of transport (eq. 37).
# No mode schedule: the guess is a standing pose slid forward at 3 m/s, feet 2 cm in the air;
# stance and flight are found by the solver. problems/runner_point.yaml is the same leg without
# its toes.
#
# What is ours (the seed gives the structure, no numbers; see the URDF): every stiffness and
# rest. knee spring 800 N m/rad about 0.7 rad: the stance leg's effective stiffness is
# k / (L_shank sin(knee))^2 = 6.4 kN/m at 0.7 rad (at 1.2 rad, 2.3 kN/m, a first try collapsed
# the stance leg and the feet dragged). The knee spring is a plain joint_spring: FastRunner
# clutches it (eqs. 41-42, engaged in stance only), which a clutch kind can put on this entry.
# The toe springs shape the foot so that stance loads the toes and swing clears them: at rest the
# mtp joint (-1.3 rad) points the first toe segment 0.15-0.2 rad below the horizontal when the
# tarsus leans as at touch-down and toe-off (-0.1 rad from vertical) and above it when the tarsus
# leans back at mid-stance (-0.44 rad), so the foot lands on toe_mid, stands on the mtp ball and
# rolls back onto toe_mid at toe-off (the floor holding toe_mid up against the mtp spring); the
# two distal joints curl up at rest (-0.3 rad each), so the tip stays >= 2 cm above the floor and
# does not drag in swing. Measured (cto solve, load ~5 on 2 cores): the first build's rests,
# mtp -1.9 and toes 0, hold the whole foot up (each stance on the mtp ball only, 628 iterations);
# mtp -1.6, toes 0: solved (641), the toes 4-8 mm above the floor through stance, never loaded;
# mtp -1.5, toes 0 (k 30 or 100): the toes land flat for 2-3 steps, the exact stage fails and the
# relaxed one ends inaccurate (1472, 1864); mtp -1.3, toes 0: the foot rolls ball -> toe_mid ->
# tip, but the swinging tip skims at 0-1 mm and it does not converge (2303); a tip curled down
# (+0.25) with mtp -1.6: solved (500), the toes never loaded; mtp -1.3 with the toes curled only
# -0.15: solved (900, objective 0.276), the tip touches without load; mtp -1.4 with these curled
# toes: 1322 iterations in the first stage alone (stopped). The toe tip never carries load here.
# The toe joints are damped (0.2 N m s/rad),
# which damps the light segments' fast modes. The small effort term regularises the bang-bang hip
# torques that eq. (37) alone gives (on runner_point without it, and with h up to 12 ms, the hip
# torque jumped 0 -> 79 N m in one step and the replay flagged three steps at a ratio of 5.9).
name: runner
description: FastRunner-like planar runner (13 DOF, hips actuated, 6 toe contacts, 16 limits, springs, straps, four-bars), periodic run at 3 m/s.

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
  - {kind: joint_spring, name: knee_spring_left,  joint: knee_left,  stiffness: 800.0, rest: 0.7}
  - {kind: joint_spring, name: knee_spring_right, joint: knee_right, stiffness: 800.0, rest: 0.7}
  - {kind: joint_spring, name: mtp_spring_left,      joint: mtp_left,      stiffness: 30.0, rest: -1.3, damping: 0.2}
  - {kind: joint_spring, name: mtp_spring_right,     joint: mtp_right,     stiffness: 30.0, rest: -1.3, damping: 0.2}
  - {kind: joint_spring, name: toe_mid_spring_left,  joint: toe_mid_left,  stiffness: 10.0, rest: -0.3, damping: 0.2}
  - {kind: joint_spring, name: toe_mid_spring_right, joint: toe_mid_right, stiffness: 10.0, rest: -0.3, damping: 0.2}
  - {kind: joint_spring, name: toe_tip_spring_left,  joint: toe_tip_left,  stiffness: 10.0, rest: -0.3, damping: 0.2}
  - {kind: joint_spring, name: toe_tip_spring_right, joint: toe_tip_right, stiffness: 10.0, rest: -0.3, damping: 0.2}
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

initial_guess:                         # standing on legs at 0.7 rad (the spring's rest), toes flat 2 cm up, at 3 m/s
  kind: interpolate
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
