# a passive element kind that does not exist
name: cart
robot: {urdf: ../../../robots/cart.urdf}
environment: {}
joint_limits: {source: "off"}
horizon: {steps: 10, time_step: {kind: fixed, h: 0.02}}
initial: {q: {x: 0.1}, v: {x: 0.0}}
passive:
  - {kind: sprung, joint: x, stiffness: 50.0}
