# the mirror swaps xa and xb, but the paired clutches rest at different positions (0 and 0.1 m)
name: two_carts
robot: {urdf: ../../../robots/two_carts.urdf}
environment: {}
joint_limits: {source: "off"}
horizon: {steps: 10, time_step: {kind: fixed, h: 0.02}}
passive:
  - {kind: clutch, name: clutch_a, joint: xa, stiffness: 50.0, rest: 0.0}
  - {kind: clutch, name: clutch_b, joint: xb, stiffness: 50.0, rest: 0.1}
constraints:
  - {kind: symmetric, pairs: [[xa, xb]], passive_pairs: [[clutch_a, clutch_b]]}
