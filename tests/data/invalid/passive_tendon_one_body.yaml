# a tendon between two points of one rigid body can never change length
name: cart
robot: {urdf: ../../../robots/cart.urdf}
environment: {}
joint_limits: {source: "off"}
horizon: {steps: 10, time_step: {kind: fixed, h: 0.02}}
initial: {q: {x: 0.1}, v: {x: 0.0}}
passive:
  - {kind: tendon, a: {link: cart}, b: {link: cart, point: [0.05, 0, 0]}, stiffness: 100.0, rest_length: 0.02}
