# symmetric.passive_pairs names a joint spring, which carries no state across knots to mirror
name: cart
robot: {urdf: ../../../robots/cart.urdf}
environment: {}
joint_limits: {source: "off"}
horizon: {steps: 10, time_step: {kind: fixed, h: 0.02}}
passive:
  - {kind: joint_spring, name: spring, joint: x, stiffness: 50.0}
  - {kind: clutch, name: clutch, joint: x, stiffness: 50.0}
constraints:
  - {kind: symmetric, flip: [x], passive_pairs: [[clutch, spring]]}
