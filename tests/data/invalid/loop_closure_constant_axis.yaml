# a planar four-bar cannot hold the out-of-plane axis y: its row would never change
name: four_bar
robot: {urdf: ../../../robots/four_bar.urdf}
environment: {gravity: [0.0, 0.0, -9.81]}
joint_limits: {source: "off"}
horizon: {steps: 10, time_step: {kind: fixed, h: 0.01}}
initial: {q: {crank_joint: 1.2}, v: {crank_joint: 0.0}}
passive:
  - {kind: loop_closure, a: {link: coupler, point: [0.35, 0, 0]}, b: {link: rocker, point: [0.3, 0, 0]}}
