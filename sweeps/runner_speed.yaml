# The runner of problems/runner.yaml (seed section 4.4) at least speeds of 3, 5, 7 and 9 m/s, each
# variant warm-started from the result of the next slower one (continuation: 3 -> 5 -> 7 -> 9; a
# variant that does not converge is no seed). Measured (README, "A FastRunner-like runner"):
# 3 m/s 628 iterations, 5 m/s 336, both solved and physical; 7 and 9 m/s (both seeded by 5) do
# not converge (1876, 2276 iterations). These runs had the first build's toe springs (toes up);
# with the shipped toes 3 m/s is runner.yaml's 764 iterations and 5 m/s from it 341, both solved
# (7 and 9 m/s not re-run). `cto batch sweeps/runner_speed.yaml -j 1` writes sweeps/runner_speed/.
name: runner_speed
description: The runner's least mean speed at 3, 5, 7 and 9 m/s, each variant warm-started from the next slower one.
problem: ../problems/runner.yaml

grid:
  "constraints[2].min": [3.0, 5.0, 7.0, 9.0]    # com_velocity: the mean CoM speed over the half gait

warm_start: true
