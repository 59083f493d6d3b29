# an initial state that breaks the URDF's mimic coupling (follow_z = 2 lead_z + 0.1 = 0.1, given 0.3)
name: sliders
robot:
  urdf: ../mimic_sliders.urdf
  actuators:
    - {joint: lead_z, effort: 100.0}
environment:
  gravity: [0.0, 0.0, -9.81]
joint_limits: {source: "off"}
horizon:
  steps: 10
  time_step: {kind: fixed, h: 0.05}
initial:
  q: {lead_z: 0.0, follow_z: 0.3}
final:
  q: {lead_z: 0.3}
costs:
  - {kind: effort, weight: 1.0}
