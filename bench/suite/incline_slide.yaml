# Passive: the brick of incline_stick.yaml on a 35 degree incline (tan 35 deg = 0.700 > mu 0.5) slides down from rest at g (sin - mu cos) = 1.61 m/s^2: 0.201 m along the slope in 0.5 s, without tipping; a simulation, no inputs.
name: incline_slide
description: A brick on an incline above its friction angle slides down (passive).

robot:
  urdf: ../../robots/brick.urdf

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:                            # rising towards +x: normal (-sin 35 deg, 0, cos 35 deg)
    - {name: slope, kind: plane, point: [0, 0, 0], normal: [-0.573576, 0, 0.819152]}

contacts:
  - {name: bottom_left, link: brick, point: [-0.1, 0, -0.05], surface: slope, friction: 0.5}
  - {name: bottom_right, link: brick, point: [0.1, 0, -0.05], surface: slope, friction: 0.5}
  - {name: top_left, link: brick, point: [-0.1, 0, 0.05], surface: slope, friction: 0.5}
  - {name: top_right, link: brick, point: [0.1, 0, 0.05], surface: slope, friction: 0.5}

friction: {model: planar}

horizon:
  steps: 20
  time_step: {kind: fixed, h: 0.025}

initial:                               # flat on the slope (theta = -35 deg), centre 0.05 m off it
  q: {x: -0.028679, z: 0.040958, theta: -0.610865}
  v: {x: 0.0, z: 0.0, theta: 0.0}
