# the URDF's Coulomb joint friction is not modelled: refused unless 'friction: ignore'
name: cart
robot: {urdf: damped_cart.urdf}
environment: {}
joint_limits: {source: "off"}
horizon: {steps: 10, time_step: {kind: fixed, h: 0.02}}
initial: {q: {x: 0.1}, v: {x: 0.0}}
passive:
  - {kind: urdf_dynamics, damping: read}
