# a clutch that the mirror pairs has its state before knot 0 from its partner: 'initial' contradicts it
name: cart
robot: {urdf: ../../../robots/cart.urdf}
environment: {}
joint_limits: {source: "off"}
horizon: {steps: 10, time_step: {kind: fixed, h: 0.02}}
passive:
  - {kind: clutch, name: clutch, joint: x, stiffness: 50.0, initial: free}
constraints:
  - {kind: symmetric, flip: [x], passive_pairs: [[clutch, clutch]]}
