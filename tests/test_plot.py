"""Pictures of a result file: which PNGs are written, that they are real pictures showing the
modes, and the ``cto plot`` command around them."""

from __future__ import annotations

import dataclasses
import hashlib
from pathlib import Path

import numpy as np
import pytest
from matplotlib.colors import to_rgb
from matplotlib.image import imread
from typer.testing import CliRunner

from cto.cli import app
from cto.io import RunRecord, write_record
from cto.modes import MODES, Timeline
from cto.plot import plot_record
from cto.result import Result, StageStats

N = 8
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
PROBLEM_TEXT = """name: walker
robot: {urdf: walker.urdf}
environment: {surfaces: [{name: ground, kind: plane}]}
horizon: {steps: 8, time_step: {kind: fixed, h: 0.1}}
"""
INERTIAL = '<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
URDF_TEXT = f"""<robot name="walker">
  <link name="world"/><link name="slider">{INERTIAL}</link><link name="body">{INERTIAL}</link>
  <joint name="x" type="prismatic"><parent link="world"/><child link="slider"/><axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="0" velocity="10"/></joint>
  <joint name="theta" type="revolute"><parent link="slider"/><child link="body"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="10"/></joint>
</robot>
"""
FOOT = ["stick"] * 3 + ["slide+"] * 3 + ["open"] * 2
TOE = ["open"] * 4 + ["slide-"] * 2 + ["stick"] * 2
THETA = ["free"] * 2 + ["lower"] * 2 + ["free"] * 2 + ["upper"] * 2

runner = CliRunner()


def make_result(com: bool = False, scale: float = 1.0) -> Result:
    """A two-joint, two-contact result with one joint limit; with the CoM in extras if ``com``."""
    t = np.linspace(0.0, 0.8, N + 1)
    q = np.vstack([0.5 * t * scale, np.sin(6 * t)])
    return Result(
        problem="walker",
        status="solved",
        joint_names=["x", "theta"],
        actuator_names=["x"],
        contact_names=["foot", "toe"],
        limit_names=["theta"],
        t=t,
        q=q,
        v=np.gradient(q, t, axis=1),
        u=np.cos(4 * t[1:])[None, :],
        normal_force=np.vstack([[5, 5, 5, 4, 4, 4, 0, 0], [0, 0, 0, 0, 3, 3, 6, 6]]).astype(float),
        tangent_force=np.vstack([[1, 1, 1, -2, -2, -2, 0, 0], [0, 0, 0, 0, 1.5, 1.5, 0.5, 0.5]]),
        force_world=np.zeros((2, 3, N)),
        contact_point=np.zeros((2, 3, N + 1)),
        gap=np.vstack([np.r_[np.zeros(7), 0.02, 0.03], np.r_[0.05, 0.04, 0.03, 0.02, 0.01, np.zeros(4)]]),
        slip=np.zeros((2, N + 1)),
        limit_lower=np.zeros((1, N)),
        limit_upper=np.zeros((1, N)),
        limit_bounds=np.array([[-1.0, 1.0]]),
        costs={"effort": 1.0},
        objective=1.0,
        stages=[StageStats(0.0, 10, "Solve_Succeeded", True, 0.1, 1.0, 0.0)],
        com=np.vstack([q[0], np.zeros(N + 1), 0.9 + 0.02 * scale * np.cos(8 * t)]) if com else np.zeros((3, 0)),
    )


def make_record(result: Result) -> RunRecord:
    return RunRecord(
        result=result,
        timeline=Timeline(t=result.t, contacts={"foot": FOOT, "toe": TOE}, limits={"theta": THETA}),
        problem_file="walker.yaml",
        problem_text=PROBLEM_TEXT,
        problem_sha256=hashlib.sha256(PROBLEM_TEXT.encode()).hexdigest(),
        urdf_name="walker.urdf",
        urdf_text=URDF_TEXT,
        solver_options={},
        iterations=[],
        versions={"cto": "0.1.0"},
    )


@pytest.fixture(scope="module")
def plots(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    return plot_record(make_record(make_result()), tmp_path_factory.mktemp("plots") / "pictures")


@pytest.fixture
def result_file(tmp_path: Path) -> Path:
    path = tmp_path / "walk.mcap"
    write_record(path, make_record(make_result()))
    return path


def assert_png(path: Path) -> None:
    """A real picture: a PNG of at least 600 × 300 pixels that is not one flat colour."""
    assert path.read_bytes()[:8] == PNG_MAGIC, path
    image = imread(path)
    height, width = image.shape[:2]
    assert width >= 600 and height >= 300, f"{path}: only {width} × {height} pixels"
    # the distinct colours of the 8-bit picture, each packed into one integer (np.unique(axis=0)
    # on the pixel rows counted the same at ~1.5 s a picture)
    rgb = np.rint(image[..., :3] * 255).astype(np.int64)
    colours = np.unique((rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2])
    assert len(colours) > 10, f"{path}: {len(colours)} colours"
    white = pixels_of(image, "white")
    assert 0.2 < white / (width * height) < 0.99, f"{path}: {white} of {width * height} pixels white"


def pixels_of(image: np.ndarray, color: str, tol: float = 0.01) -> int:
    """How many pixels of ``image`` have (nearly) the colour ``color``."""
    return int(np.all(np.abs(image[..., :3] - np.array(to_rgb(color))) < tol, axis=-1).sum())


@pytest.mark.slow
def test_writes_modes_joints_and_forces_but_no_com_without_com_data(plots: list[Path]) -> None:
    assert [p.name for p in plots] == ["modes.png", "joints.png", "forces.png"]
    for path in plots:
        assert_png(path)
    assert sorted(p.name for p in plots[0].parent.iterdir()) == sorted(p.name for p in plots)  # no temporary files left


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_modes_picture_shows_the_mode_colours(plots: list[Path]) -> None:
    image = imread(plots[0])
    for mode in ("stick", "slide+", "slide-", "open", "lower", "upper", "free"):
        assert pixels_of(image, MODES[mode].plot) > 200, mode


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_com_picture_with_the_guess(tmp_path: Path) -> None:
    result, guess = make_result(com=True), make_result(com=True, scale=3.0)
    result = dataclasses.replace(result, guess_com=guess.com, guess_t=guess.t)
    written = plot_record(make_record(result), tmp_path)
    assert [p.name for p in written] == ["modes.png", "joints.png", "forces.png", "com.png"]
    assert_png(written[-1])
    image = imread(written[-1])
    assert pixels_of(image, "C0") > 600 and pixels_of(image, "0.5") > 600  # optimum and dashed grey guess (text: ~120)


def test_without_contacts_there_is_no_forces_picture(tmp_path: Path) -> None:
    result = dataclasses.replace(make_result(), contact_names=[])
    record = make_record(result)
    record.timeline = Timeline(t=result.t, contacts={}, limits={"theta": THETA})
    assert [p.name for p in plot_record(record, tmp_path)] == ["modes.png", "joints.png"]


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_cli_plot_prints_every_written_file(result_file: Path, tmp_path: Path) -> None:
    target = tmp_path / "out" / "pictures"
    r = runner.invoke(app, ["plot", str(result_file), "-o", str(target)])
    assert r.exit_code == 0, r.output
    assert r.output.splitlines() == [str(target / n) for n in ("modes.png", "joints.png", "forces.png")]
    for name in ("modes.png", "joints.png", "forces.png"):
        assert_png(target / name)


@pytest.mark.slow  # 2-3 s of solving: CI's slow run (the fast loop beside a CPU hog stays under 3 min)
def test_cli_plot_defaults_to_a_folder_beside_the_result(
    result_file: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    r = runner.invoke(app, ["plot", str(result_file)])
    assert r.exit_code == 0, r.output
    assert_png(result_file.parent / "walk_plots" / "modes.png")
    assert list(elsewhere.iterdir()) == []  # nothing in the working directory


def test_cli_plot_of_a_missing_file_exits_2(tmp_path: Path) -> None:
    missing = tmp_path / "missing.mcap"
    r = runner.invoke(app, ["plot", str(missing), "-o", str(tmp_path / "never")])
    assert r.exit_code == 2
    assert r.output.strip() == f"error: {missing}: no such file"
    assert not (tmp_path / "never").exists()


def test_cli_plot_of_a_non_result_file_exits_2(tmp_path: Path) -> None:
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file")
    r = runner.invoke(app, ["plot", str(junk), "-o", str(tmp_path / "never")])
    assert r.exit_code == 2 and "junk.mcap: not an MCAP file" in r.output


def test_cli_plot_into_a_file_exits_2(result_file: Path) -> None:
    r = runner.invoke(app, ["plot", str(result_file), "-o", str(result_file)])
    assert r.exit_code == 2 and r.output == f"error: {result_file}: is a file, not a directory\n"


def test_cli_plot_has_help() -> None:
    r = runner.invoke(app, ["plot", "--help"])
    assert r.exit_code == 0 and "modes.png" in r.output and "Usage" in r.output
