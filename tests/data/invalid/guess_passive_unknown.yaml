# initial_guess.passive names an element the file does not have
name: cart
robot: {urdf: ../../../robots/cart.urdf}
environment: {}
joint_limits: {source: "off"}
horizon: {steps: 10, time_step: {kind: fixed, h: 0.02}}
initial: {q: {x: 0.1}, v: {x: 0.0}}
passive:
  - {kind: clutch, name: clutch, joint: x, stiffness: 50.0}
initial_guess: {kind: interpolate, passive: {clucth: engaged}}
