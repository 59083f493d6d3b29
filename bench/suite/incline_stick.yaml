# Passive: a 1 kg brick at rest on a 20 degree incline with mu 0.5 (tan 20 deg = 0.364 < mu) sticks: it stays where it is, friction m g sin(20 deg) = 3.36 N inside the cone; a simulation, no inputs.
name: incline_stick
description: A brick on an incline below its friction angle stays put (passive).

robot:
  urdf: ../../robots/brick.urdf

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:                            # rising towards +x: normal (-sin 20 deg, 0, cos 20 deg)
    - {name: slope, kind: plane, point: [0, 0, 0], normal: [-0.342020, 0, 0.939693]}

contacts:
  - {name: bottom_left, link: brick, point: [-0.1, 0, -0.05], surface: slope, friction: 0.5}
  - {name: bottom_right, link: brick, point: [0.1, 0, -0.05], surface: slope, friction: 0.5}
  - {name: top_left, link: brick, point: [-0.1, 0, 0.05], surface: slope, friction: 0.5}
  - {name: top_right, link: brick, point: [0.1, 0, 0.05], surface: slope, friction: 0.5}

friction: {model: planar}

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.025}

initial:                               # flat on the slope (theta = -20 deg), centre 0.05 m off it
  q: {x: -0.017101, z: 0.046985, theta: -0.349066}
  v: {x: 0.0, z: 0.0, theta: 0.0}
