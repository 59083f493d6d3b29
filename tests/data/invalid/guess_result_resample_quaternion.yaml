# resample interpolates coordinates as numbers: refused for a free-flying box (a quaternion in q)
name: box_drop
description: A tilted box dropped on the floor on a free-flyer base (3D polyhedral
  cone, d = 4).
robot:
  urdf: ../../../robots/free_box.urdf
  floating_base: true
environment:
  gravity:
  - 0.0
  - 0.0
  - -9.81
  surfaces:
  - name: ground
    kind: plane
    point:
    - 0
    - 0
    - 0
    normal:
    - 0
    - 0
    - 1
contacts:
- name: bottom_1
  link: box
  point:
  - 0.15
  - 0.1
  - -0.05
  surface: ground
  friction: 0.5
- name: bottom_2
  link: box
  point:
  - -0.15
  - 0.1
  - -0.05
  surface: ground
  friction: 0.5
- name: bottom_3
  link: box
  point:
  - -0.15
  - -0.1
  - -0.05
  surface: ground
  friction: 0.5
- name: bottom_4
  link: box
  point:
  - 0.15
  - -0.1
  - -0.05
  surface: ground
  friction: 0.5
- name: top_1
  link: box
  point:
  - 0.15
  - 0.1
  - 0.05
  surface: ground
  friction: 0.5
- name: top_2
  link: box
  point:
  - -0.15
  - 0.1
  - 0.05
  surface: ground
  friction: 0.5
- name: top_3
  link: box
  point:
  - -0.15
  - -0.1
  - 0.05
  surface: ground
  friction: 0.5
- name: top_4
  link: box
  point:
  - 0.15
  - -0.1
  - 0.05
  surface: ground
  friction: 0.5
friction:
  model: polyhedral
  directions: 4
  max_sliding_speed: 10.0
joint_limits:
  source: 'off'
dynamics:
  integrator: backward_euler
  contact_condition: discrete_gradient
horizon:
  steps: 30
  time_step:
    kind: fixed
    h: 0.02
initial:
  q:
    root_joint:
      position:
      - 0.0
      - 0.0
      - 0.2
      rpy:
      - 0.2
      - -0.1
      - 0.3
  v:
    root_joint:
      linear:
      - 0.0
      - 0.0
      - 0.0
      angular:
      - 0.0
      - 0.0
      - 0.0
initial_guess:
  kind: result
  file: ../../../problems/guesses/runner_point.mcap
  resample: true
complementarity:
  form: relaxed
  schedule:
  - 0.01
  - 0.001
  - 0.0
