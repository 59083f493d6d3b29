"""URDF physics checked at load (cto.urdf_checks): one rule per test, real robots pass, and the
lumped body inertias agree with pinocchio's."""

from __future__ import annotations

import importlib.metadata
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from cto.errors import RobotError
from cto.urdf_checks import _inertial, _lumped_inertia, _Tree, check_urdf, problems

ROBOTS = sorted((Path(__file__).resolve().parents[1] / "robots").glob("*.urdf"))
_ERD = importlib.metadata.distribution("example-robot-data")
EXAMPLE_ROBOTS = sorted(
    (Path(str(_ERD.locate_file(f))) for f in _ERD.files or () if str(f).endswith(".urdf")), key=lambda p: p.name
)
# example-robot-data's URDFs that cto refuses, and why: psyonic hands' mimic joints follow
# joints the file does not have (index_q1 for Left_index_q1), and romeo's finger links and
# grippers move on joints and carry no mass. The other mimic joints (panda's, talos's, pr2's,
# baxter's, tiago_pro's grippers) are couplings (cto.passive.mimic).
REFUSED = {
    "alex_psyonic_hands.urdf": (
        "joint 'Left_index_q2': <mimic joint> 'index_q1' is not a joint of the file (did you mean 'Left_index_q1'?"
    ),
    "romeo.urdf": "link 'LFinger13Link': mass must be > 0 and finite, got 0",
    "romeo_laas_small.urdf": "link 'l_gripper' has no <inertial>; a moving link needs mass > 0",
}
# the files whose non-fixed joints have a <mimic>, and how many
MIMICS = {"baxter.urdf": 2, "panda.urdf": 1, "panda_collision.urdf": 1, "pr2.urdf": 10, "talos_full_v2.urdf": 12,
          "talos_full_v2_box.urdf": 12, "tiago_pro.urdf": 10}


def _inertial_xml(mass: str = "1", inertia: str = "0.01 0 0 0.02 0 0.02", origin: str = "0 0 0") -> str:
    xx, xy, xz, yy, yz, zz = inertia.split()
    return (
        f'<inertial><origin xyz="{origin}"/><mass value="{mass}"/>'
        f'<inertia ixx="{xx}" ixy="{xy}" ixz="{xz}" iyy="{yy}" iyz="{yz}" izz="{zz}"/></inertial>'
    )


def _arm(
    arm: str = _inertial_xml(), joint: str = "", kind: str = "revolute", axis: str = "0 1 0", extra: str = ""
) -> str:
    """A base fixed in the world and link 'arm' on joint 'hinge'."""
    return f"""<robot name="arm">
      <link name="base"/>
      <link name="arm">{arm}</link>
      <joint name="hinge" type="{kind}">
        <parent link="base"/><child link="arm"/><axis xyz="{axis}"/>
        <limit lower="-1" upper="1" effort="10" velocity="1"/>{joint}
      </joint>{extra}
    </robot>"""


def _problems(text: str, floating_base: bool = False) -> list[str]:
    return problems(ET.fromstring(text), floating_base)


def test_a_good_arm_passes() -> None:
    assert _problems(_arm()) == []


@pytest.mark.parametrize("mass", ["0", "-1", "nan", "inf", "-inf"])
def test_a_moving_link_needs_a_finite_positive_mass(mass: str) -> None:
    got = _problems(_arm(_inertial_xml(mass)))
    assert got == [f"link 'arm': mass must be > 0 and finite, got {float(mass):.6g}"]


def test_a_moving_link_without_inertial_is_refused() -> None:
    assert _problems(_arm("")) == ["link 'arm' has no <inertial>; a moving link needs mass > 0"]


def test_a_massless_link_welded_to_a_massive_one_is_accepted() -> None:
    """pinocchio lumps a fixed joint's child into its parent: the body has the tool's mass."""
    welded = """<link name="tool">""" + _inertial_xml("0.5", origin="0.3 0 0") + """</link>
      <joint name="weld" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="1 0 0"/></joint>"""
    assert _problems(_arm("", extra=welded)) == []
    assert _problems(_arm(_inertial_xml("0"), extra=welded)) == []


def test_a_massless_moving_link_with_massless_welded_links_is_named_with_them() -> None:
    welded = """<link name="tool"/>
      <joint name="weld" type="fixed"><parent link="arm"/><child link="tool"/></joint>"""
    assert _problems(_arm("", extra=welded)) == [
        "link 'arm' has no <inertial>; a moving link needs mass > 0 (nor do the links it carries: tool)"
    ]


def test_a_massless_slider_carrying_a_massive_link_is_accepted_and_the_lowest_massless_one_is_named() -> None:
    """The planar base of robots/: slider_x (no inertial) carries the body on the next joint."""
    text = """<robot name="r">
      <link name="world"/><link name="slider"/><link name="body">BODY</link>
      <joint name="x" type="prismatic"><parent link="world"/><child link="slider"/><axis xyz="1 0 0"/></joint>
      <joint name="theta" type="continuous"><parent link="slider"/><child link="body"/><axis xyz="0 1 0"/></joint>
    </robot>"""
    assert _problems(text.replace("BODY", _inertial_xml())) == []
    assert _problems(text.replace("BODY", "")) == ["link 'body' has no <inertial>; a moving link needs mass > 0"]


def test_a_root_fixed_in_the_world_needs_no_mass_but_a_floating_one_does() -> None:
    assert _problems('<robot name="r"><link name="base"/></robot>') == []
    assert _problems('<robot name="r"><link name="base"/></robot>', floating_base=True) == [
        "link 'base' has no <inertial>; a moving link needs mass > 0"
    ]


def test_a_negative_moment_of_inertia_is_refused() -> None:
    got = _problems(_arm(_inertial_xml(inertia="-0.01 0 0 0.02 0 0.02")))
    assert got == [
        "link 'arm': the inertia about the CoM must be positive semi-definite, "
        "its principal moments are [-0.01, 0.02, 0.02]"
    ]


def test_an_indefinite_inertia_from_products_is_refused() -> None:
    """Diagonal entries all positive, yet eigenvalues 0.01 ± 0.02: indefinite."""
    got = _problems(_arm(_inertial_xml(inertia="0.01 0.02 0 0.01 0 0.01")))
    assert len(got) == 1 and "positive semi-definite" in got[0] and "[-0.01, 0.01, 0.03]" in got[0]


def test_a_point_mass_and_a_thin_rod_are_accepted() -> None:
    assert _problems(_arm(_inertial_xml(inertia="0 0 0 0 0 0", origin="1 0 0"))) == []
    rod = 1.0 / 12.0
    assert _problems(_arm(_inertial_xml(inertia=f"0 0 0 {rod} 0 {rod}")), floating_base=True) == []


def test_round_off_below_the_tolerance_is_accepted() -> None:
    assert _problems(_arm(_inertial_xml(inertia="-1e-12 0 0 0.02 0 0.02"))) == []


def test_non_finite_inertia_is_refused() -> None:
    got = _problems(_arm(_inertial_xml(inertia="nan 0 0 0.02 0 0.02")))
    assert got == ["link 'arm': the inertia must be finite, got [nan, 0, 0, 0.02, 0, 0.02] (ixx ixy ixz iyy iyz izz)"]


def test_a_free_body_must_obey_the_triangle_inequality() -> None:
    box = '<robot name="b"><link name="box">' + _inertial_xml(inertia="1e-3 0 0 1e-3 0 1e-2") + "</link></robot>"
    assert _problems(box) == []  # fixed in the world: its inertia does nothing
    got = _problems(box, floating_base=True)
    assert len(got) == 1 and got[0].startswith(
        "link 'box': the principal moments of inertia [0.001, 0.001, 0.01] break the triangle inequality"
    )


def test_a_flat_plate_written_to_five_digits_passes_the_triangle_inequality() -> None:
    """robots/brick.urdf's moments: 8.3333e-4 + 3.3333e-3 = 4.16663e-3 < 4.16667e-3."""
    moments = "8.3333e-4 0 0 4.16666666667e-3 0 3.3333e-3"
    plate = '<robot name="b"><link name="p">' + _inertial_xml(inertia=moments) + "</link></robot>"
    assert _problems(plate, floating_base=True) == []


def test_the_triangle_inequality_holds_for_the_lumped_body_not_each_link() -> None:
    """A free body of a massive link and a welded one of nonsense moments but no mass (go1's
    'base' dummy link): the body pinocchio builds is physical."""
    text = """<robot name="r">
      <link name="trunk">""" + _inertial_xml("10", "0.1 0 0 0.2 0 0.25") + """</link>
      <link name="dummy">""" + _inertial_xml("0", "1e-9 0 0 1e-9 0 1e-6") + """</link>
      <joint name="weld" type="fixed"><parent link="trunk"/><child link="dummy"/></joint>
    </robot>"""
    assert _problems(text, floating_base=True) == []


@pytest.mark.parametrize(
    ("kind", "axis"), [("revolute", "0 0 0"), ("continuous", "0 0 0"), ("prismatic", "0 0 0"), ("revolute", "nan 0 1")]
)
def test_a_joint_axis_must_be_a_finite_nonzero_direction(kind: str, axis: str) -> None:
    got = _problems(_arm(kind=kind, axis=axis))
    listed = axis.replace(" ", ", ")
    assert got == [f"joint 'hinge': a {kind} joint's axis must be a finite nonzero direction, got [{listed}]"]


def test_a_mimic_joint_that_follows_a_one_dof_joint_of_its_file_passes() -> None:
    extra = """<link name="tip">""" + _inertial_xml() + """</link>
      <joint name="tip_joint" type="prismatic"><parent link="arm"/><child link="tip"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="hinge" multiplier="-0.5" offset="0.1"/>
      </joint>"""
    assert _problems(_arm(extra=extra)) == []


@pytest.mark.parametrize(
    ("mimic", "kind", "line"),
    [
        ('<mimic joint="elbow"/>', "revolute",
         "joint 'hinge': <mimic joint> 'elbow' is not a joint of the file, which has no other joint"),
        ("<mimic/>", "revolute",
         "joint 'hinge': <mimic joint> '' is not a joint of the file, which has no other joint"),
        ('<mimic joint="hinge"/>', "revolute", "joint 'hinge' mimics itself; <mimic joint> names the joint it follows"),
        ('<mimic joint="x" multiplier="nan"/>', "floating",
         "joint 'hinge': a floating joint cannot mimic another; a mimic joint is revolute, continuous or prismatic"),
    ],
)
def test_a_bad_mimic_is_refused_in_one_line(mimic: str, kind: str, line: str) -> None:
    assert _problems(_arm(joint=mimic, kind=kind)) == [line]


@pytest.mark.parametrize("key", ["multiplier", "offset"])
def test_a_mimic_needs_finite_numbers(key: str) -> None:
    extra = """<link name="tip">""" + _inertial_xml() + f"""</link>
      <joint name="tip_joint" type="revolute"><parent link="arm"/><child link="tip"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="hinge" {key}="inf"/>
      </joint>"""
    assert _problems(_arm(extra=extra)) == [f"joint 'tip_joint': <mimic {key}> must be finite, got inf"]


def test_a_mimic_of_a_fixed_joint_and_a_fixed_leader() -> None:
    """A fixed follower has no coordinate: its <mimic> says nothing (talos_reduced's grippers). A
    fixed leader would pin its follower at the offset: refused."""
    fixed = """<link name="tip">""" + _inertial_xml() + """</link>
      <joint name="tip_joint" type="fixed"><parent link="arm"/><child link="tip"/><mimic joint="nowhere"/></joint>"""
    assert _problems(_arm(extra=fixed)) == []
    follower = """<link name="pad"/><link name="tip">""" + _inertial_xml() + """</link>
      <joint name="pad_joint" type="fixed"><parent link="arm"/><child link="pad"/></joint>
      <joint name="tip_joint" type="revolute"><parent link="pad"/><child link="tip"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="pad_joint"/></joint>"""
    assert _problems(_arm(extra=follower)) == [
        "joint 'tip_joint' mimics 'pad_joint', a fixed joint; the leader is revolute, continuous or prismatic"
    ]


@pytest.mark.parametrize("key", ["lower", "upper", "effort", "velocity"])
def test_a_non_finite_limit_is_refused(key: str) -> None:
    text = _arm().replace(f'{key}="', f'{key}="nan" old_{key}="')
    assert _problems(text) == [f"joint 'hinge': <limit {key}> must be finite, got nan"]


def test_non_finite_origins_are_refused() -> None:
    joint_origin = _arm(joint='<origin xyz="0 inf 0"/>')
    assert _problems(joint_origin) == ["joint 'hinge': <origin xyz> must be finite, got [0, inf, 0]"]
    inertial_origin = _arm(_inertial_xml(origin="nan 0 0"))
    assert _problems(inertial_origin) == ["link 'arm': <inertial> <origin xyz> must be finite, got [nan, 0, 0]"]


def test_check_urdf_raises_one_line_naming_the_file() -> None:
    with pytest.raises(RobotError, match=r"^bad\.urdf: link 'arm': mass must be > 0 and finite, got 0$"):
        check_urdf(_arm(_inertial_xml("0")), "bad.urdf", floating_base=False)


@pytest.mark.parametrize("path", ROBOTS, ids=lambda p: p.name)
@pytest.mark.parametrize("floating_base", [False, True])
def test_every_shipped_robot_passes(path: Path, floating_base: bool) -> None:
    assert problems(ET.parse(path).getroot(), floating_base) == []


@pytest.mark.parametrize("path", EXAMPLE_ROBOTS, ids=lambda p: p.name)
def test_example_robot_data_passes_but_for_psyonic_and_romeo(path: Path) -> None:
    for floating_base in (False, True):
        found = problems(ET.parse(path).getroot(), floating_base)
        if path.name in REFUSED:
            assert found and REFUSED[path.name] in found[0]
        else:
            assert found == [], found[:3]


def test_the_must_load_robots_are_among_those_that_pass() -> None:
    passing = {p.stem for p in EXAMPLE_ROBOTS if p.name not in REFUSED}
    must = {"solo12", "go1", "anymal", "talos_reduced_corrected", "allegro_right_hand", "finger_edu", "double_pendulum",
            "panda", "talos_full_v2"}
    assert must <= passing
    assert len(EXAMPLE_ROBOTS) > 50


def test_example_robot_data_mimics_are_counted() -> None:
    """The files whose moving joints have a <mimic> (a fixed joint's is not counted)."""
    found = {}
    for path in EXAMPLE_ROBOTS:
        joints = ET.parse(path).getroot().findall("joint")
        n = sum(1 for j in joints if j.find("mimic") is not None and j.get("type") != "fixed")
        if n and path.name not in REFUSED:
            found[path.name] = n
    assert found == MIMICS


@pytest.mark.parametrize("name", ["solo12.urdf", "tiago.urdf", "talos_reduced_corrected.urdf", "anymal.urdf"])
def test_lumped_body_inertias_agree_with_pinocchio(name: str) -> None:
    """Each moving body's lumped inertia about its CoM equals pinocchio's (in the joint frame,
    which is the top link's frame) to 1e-9."""
    path = next(p for p in EXAMPLE_ROBOTS if p.name == name)
    root = ET.parse(path).getroot()
    links = {e.get("name", ""): e for e in root.findall("link")}
    inertials = {n: _inertial(e) for n, e in links.items()}
    tree = _Tree(root, list(links), floating_base=False)
    model = pin.buildModelFromUrdf(str(path))
    child = {j.get("name"): j.find("child").get("link") for j in root.findall("joint")}
    compared = 0
    for j in range(1, model.njoints):
        top = child[model.names[j]]
        mine = _lumped_inertia(tree.body(top), inertials, tree)
        theirs = model.inertias[j]
        if theirs.mass > 0:
            np.testing.assert_allclose(mine, theirs.inertia, atol=1e-9 * max(1.0, np.abs(theirs.inertia).max()))
            compared += 1
    assert compared >= 10
