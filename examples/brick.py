"""Push the brick 0.5 m (problems/brick.yaml), print how it ended and export its arrays.

Run from anywhere: ``python examples/brick.py``; writes brick.npz into the current folder.
"""

from pathlib import Path

import cto

PROBLEM = Path(__file__).resolve().parent.parent / "problems" / "brick.yaml"

run = cto.solve(cto.load(PROBLEM))
print(run.status, "final position:", ", ".join(f"{n} = {x:.4f}" for n, x in zip(run.result.joint_names, run.q[:, -1])))
print("written", run.to_npz("brick.npz"))
