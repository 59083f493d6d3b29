"""End to end in a real viewer: the solved finger opens in the Foxglove Studio 1.48 web build
(npm @foxglove/studio-base, headless Debian chromium) with cto's layout; the viewer reports no
problem for any topic and the 3D panel draws the finger, the ellipse and the contact force.

Needs tests/viewer/setup.sh (chromium, node, the npm packages in ``$CTO_VIEWER_CACHE``, default
``~/.cache/cto-viewer``). Run with ``pytest -m viewer``; ``CTO_VIEWER_SCREENSHOTS=docs`` keeps
the screenshots of the 3D panel (``finger.png``, ``walker_step.png``, ``box_push.png``, ``solo_trot.png``,
``finger_push.png``, ``runner.png``).
"""

from __future__ import annotations

import functools
import http.server
import json
import os
import re
import shutil
import subprocess
import threading
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

from cto.io import write_record
from cto.layout import layout
from cto.pipeline import plan

pytestmark = pytest.mark.viewer

ROOT = Path(__file__).resolve().parent.parent
VIEWER = ROOT / "tests/viewer"
CACHE = Path(os.environ.get("CTO_VIEWER_CACHE", Path.home() / ".cache/cto-viewer"))
CHROMIUM, NODE = shutil.which("chromium"), shutil.which("node")
NEEDS = {
    "chromium": CHROMIUM is not None,
    "node": NODE is not None,
    f"{CACHE}/node_modules/@foxglove/studio-base": (CACHE / "node_modules/@foxglove/studio-base/assets").is_dir(),
    f"{CACHE}/node_modules/puppeteer-core": (CACHE / "node_modules/puppeteer-core").is_dir(),
}
if not all(NEEDS.values()):
    missing = f"run tests/viewer/setup.sh first (missing: {', '.join(k for k, ok in NEEDS.items() if not ok)})"
    if os.environ.get("CTO_VIEWER_REQUIRED"):  # CI: a missing viewer is a failure, not a skip
        raise RuntimeError(missing)
    pytest.skip(missing, allow_module_level=True)
SEEK = {"finger": 1, "walker_step": 6, "box_push": 10, "solo_trot": 20, "finger_push": 4, "runner": 8}  # knots: the finger's
# largest push; the walker's legs apart; the box mid-slide; solo12 on one diagonal pair, the other swinging; the TriFinger
# finger mid-push, the cube turned; the runner in stance, its springs and straps drawn


class _RangeHandler(http.server.SimpleHTTPRequestHandler):
    """Static files with HTTP Range requests (the viewer's remote-file source needs them)."""

    def log_message(self, format: str, *args: object) -> None:
        pass

    def end_headers(self) -> None:
        self.send_header("Accept-Ranges", "bytes")
        super().end_headers()

    def do_GET(self) -> None:
        match = re.match(r"bytes=(\d+)-(\d*)", self.headers.get("Range", ""))
        path = self.translate_path(self.path)
        if not match or not os.path.isfile(path):
            return super().do_GET()
        size = os.path.getsize(path)
        start, end = int(match[1]), min(int(match[2] or size - 1), size - 1)
        with open(path, "rb") as f:
            f.seek(start)
            data = f.read(end - start + 1)
        self.send_response(206)
        self.send_header("Content-Range", f"bytes {start}-{end}/{size}")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)


@pytest.fixture(params=["finger.toml", "walker_step.yaml", "box_push.yaml", "solo_trot.yaml", "finger_push.yaml", "runner.yaml"],
                ids=["finger", "walker_step", "box_push", "solo_trot", "finger_push", "runner"])
def site(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[tuple[str, str, float]]:
    """The host page, the npm packages, an example's result and its layout on a loopback server:
    (example name, base URL, seek time in s)."""
    name = Path(request.param).stem
    planned = plan(ROOT / "problems" / request.param)
    record = planned.record()
    folder = tmp_path / "site"
    folder.mkdir()
    shutil.copy(VIEWER / "index.html", folder / "index.html")
    (folder / "node_modules").symlink_to(CACHE / "node_modules")
    write_record(folder / "result.mcap", record, mesh_dir=planned.problem.robot.urdf.parent)
    (folder / "layout.json").write_text(json.dumps(layout(record)))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_RangeHandler, directory=folder))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield name, f"http://127.0.0.1:{server.server_address[1]}", float(record.result.t[SEEK[name]])
    finally:
        server.shutdown()
        thread.join()


def colour_share(image: np.ndarray, test: np.ndarray) -> float:
    return float(np.count_nonzero(test)) / (image.shape[0] * image.shape[1])


def test_a_result_opens_without_problems_and_shows_the_robot(site: tuple[str, str, float], tmp_path: Path) -> None:
    name, base, seek = site
    ns = round(seek * 1e9)
    url = f"{base}/?layoutId=cto&ds=remote-file&ds.url={base}/result.mcap&time=1970-01-01T00:00:00.{ns:09d}Z"
    screenshot = tmp_path / "3d.png"
    run = subprocess.run(
        [NODE, VIEWER / "view.mjs", url, screenshot], capture_output=True, text=True, timeout=240, check=False,
        env={**os.environ, "CHROMIUM": CHROMIUM, "CTO_VIEWER_CACHE": str(CACHE)},
    )
    assert run.returncode == 0, run.stderr
    report = json.loads(run.stdout.strip().splitlines()[-1])
    assert "No problems found" in report["problems"], report["problems"]
    assert report["playerProblems"] == [] and report["errors"] == []
    assert [e for e in report["settingsErrors"] if e.startswith("[topics")] == []
    if os.environ.get("CTO_VIEWER_SCREENSHOTS"):
        shutil.copy(screenshot, Path(os.environ["CTO_VIEWER_SCREENSHOTS"]) / f"{name}.png")

    rgb = imread(screenshot)[..., :3]
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    if name == "walker_step":  # the grey torso, the orange left leg and the blue right leg
        assert colour_share(rgb, (r > 0.35) & (abs(r - g) < 0.06) & (abs(b - r) < 0.1)) > 0.01
        assert colour_share(rgb, (r > 0.6) & (g > 0.3) & (g < 0.6) & (b < 0.3)) > 0.002
        assert colour_share(rgb, (b > 0.5) & (b > r + 0.25)) > 0.002
        return
    if name == "solo_trot":  # the light grey solo12 meshes, green standing feet, a red force arrow
        assert colour_share(rgb, (r > 0.55) & (abs(r - g) < 0.04) & (abs(b - r) < 0.04)) > 0.02
        assert colour_share(rgb, (g > 0.5) & (g > r + 0.25) & (g > b + 0.2)) > 0.00005
        assert colour_share(rgb, (r > 0.5) & (g < 0.25) & (b < 0.25)) > 0.00005
        return
    if name == "runner":  # the teal spring lines of /scene/passive (cto.passive.spring.Spring.colour) and the links
        assert colour_share(rgb, (g > 0.5) & (g > r + 0.3) & (b > 0.4) & (b < g)) > 0.0002
        assert colour_share(rgb, (r > 0.35) & (abs(r - g) < 0.06) & (abs(b - r) < 0.1)) > 0.005
        return
    if name == "finger_push":  # the orange cube, the grey finger_edu meshes, a red force arrow
        assert colour_share(rgb, (r > 0.7) & (g > 0.4) & (g < 0.7) & (b < 0.3)) > 0.001
        assert colour_share(rgb, (r > 0.3) & (r < 0.7) & (abs(r - g) < 0.04) & (abs(b - r) < 0.04)) > 0.03
        assert colour_share(rgb, (r > 0.5) & (g < 0.25) & (b < 0.25)) > 0.0005
        return
    if name == "box_push":  # the blue box, the red force arrows, the orange sliding corners and their slip arrows
        assert colour_share(rgb, (b > 0.5) & (b > r + 0.3) & (g < b - 0.1)) > 0.01
        assert colour_share(rgb, (r > 0.5) & (g < 0.25) & (b < 0.25)) > 0.0005
        assert colour_share(rgb, (r > 0.7) & (g > 0.3) & (g < 0.7) & (b < 0.3)) > 0.0001
        return
    assert colour_share(rgb, (b > 0.5) & (b > r + 0.25)) > 0.02  # the blue ellipse
    assert colour_share(rgb, (r > 0.35) & (abs(r - g) < 0.04) & (b > r) & (b < r + 0.1)) > 0.002  # the grey links
    assert colour_share(rgb, (r > 0.5) & (g < 0.25) & (b < 0.25)) > 0.0005  # the red force arrow
