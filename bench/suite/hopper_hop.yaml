# A one-legged planar hopper on a boom moves its body 0.3 m forward in 0.9 s from rest to rest: with one leg it must hop (a flight phase) or drag its foot (mu 0.8).
name: hopper_hop
description: A one-legged hopper travels 0.3 m forward.

robot:
  urdf: ../../robots/hopper.urdf
  actuators:
    - {joint: hip, effort: 40.0}
    - {joint: knee, effort: 40.0}

environment:
  gravity: [0.0, 0.0, -9.81]
  surfaces:
    - {name: ground, kind: plane, point: [0, 0, 0], normal: [0, 0, 1]}

contacts:
  - {name: foot, link: foot, surface: ground, friction: 0.8}

friction: {model: planar}

horizon:
  steps: 30
  time_step: {kind: fixed, h: 0.03}

initial:                               # standing, the foot under the hip (hip 0.5, knee -1.0: 0.526549537134 m, the foot on the floor to 1e-12 m: it carries the weight at the fixed end, so λ φ must vanish there)
  q: {base_x: 0.0, base_z: 0.526549537134, hip: 0.5, knee: -1.0}
  v: {base_x: 0.0, base_z: 0.0, hip: 0.0, knee: 0.0}
final:
  q: {base_x: 0.3, base_z: 0.526549537134, hip: 0.5, knee: -1.0}
  v: {base_x: 0.0, base_z: 0.0, hip: 0.0, knee: 0.0}

costs:
  - {kind: effort, weight: 1.0}
