"""A problem given as data: the brick on ice (friction 0.1), saved, read back and exported.

``cto.load`` of a mapping resolves its relative paths (here the URDF) against ``base_dir``.
Writes brick_ice.mcap (open it in Foxglove) and brick_ice.csv into the current folder.
"""

from pathlib import Path

import yaml

import cto

PROBLEMS = Path(__file__).resolve().parent.parent / "problems"

data = yaml.safe_load((PROBLEMS / "brick.yaml").read_text())
data["name"] = "brick_ice"
for contact in data["contacts"]:
    contact["friction"] = 0.1

run = cto.solve(cto.load(data, base_dir=PROBLEMS))
run.save("brick_ice.mcap")
back = cto.read("brick_ice.mcap")
print(back.status, "peak push:", f"{abs(back.u).max():.3f} N", "modes of bottom_left:", back.timeline.sequence("bottom_left"))
print("written", back.to_csv("."))
