# problems/runner_fast.yaml (the toe-less runner, N = 50, h <= 8 ms) continued to 8 and 9 m/s, each
# variant warm-started from its nearest solved neighbour (7 -> 8 -> 9 m/s: the distances in override
# space put 8 m/s nearest to 7 and 9 m/s nearest to 8). The hip torque is the limit past 7 m/s:
# with runner_fast's 150 N m, 7.5, 8 and 9 m/s are infeasible in every stage from the 7 m/s gait,
# so the faster variants change the robot's hips (150 -> 300 -> 450 N m; nothing published gives
# FastRunner's hip torque, so these are what the gait needed, not the machine's numbers). The 8 m/s
# variant keeps h >= 7 ms: with h >= 4 ms it shortens to a 0.238 s sliding gait from which 9 m/s
# is infeasible. Measured (README, runner section, "Faster, toe-less"): all three solved and
# physical; the 9 m/s gait's swinging foot drags through the other's stance.
# `cto batch sweeps/runner_fast_speed.yaml -j 1` writes sweeps/runner_fast_speed/.
name: runner_fast_speed
description: The toe-less runner at 7, 8 and 9 m/s (hips 150, 300, 450 N m), each warm-started from the next slower one.
problem: ../problems/runner_fast.yaml

variants:
  - {"constraints[2].min": 7.0, "robot.actuators[*].effort": 150.0, "horizon.time_step.h_min": 0.004}
  - {"constraints[2].min": 8.0, "robot.actuators[*].effort": 300.0, "horizon.time_step.h_min": 0.007}
  - {"constraints[2].min": 9.0, "robot.actuators[*].effort": 450.0, "horizon.time_step.h_min": 0.004}

warm_start: true
