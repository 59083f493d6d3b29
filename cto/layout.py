"""Foxglove layouts for result files, in the format Foxglove Studio 1.48 and Lichtblick import
(``configById`` + a mosaic ``layout``; not the current Foxglove app's ``foxglove.layouts``).

Four panels: 3D (the scene topics of :mod:`cto.io.scene`, camera on the trajectory, frame axes
hidden), a Plot of every joint position (``/state.q.<joint>``), State Transitions with a row
per contact mode (``/modes/contacts/<contact>.mode``) and per joint-limit mode, and Raw
Messages of ``/state``. Without a record the layout is generic: the same panels, no plot or
state rows, a camera for a metre-sized scene around the origin.
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np

from cto.io.passive_scene import PASSIVE_TOPIC
from cto.io.record import CONTACT_MODE_PREFIX, LIMIT_MODE_PREFIX, STATE_TOPIC, RunRecord
from cto.io.recorded import recorded_model
from cto.io.scene import CONTACTS_TOPIC, ENVIRONMENT_TOPIC, ROBOT_DESCRIPTION_TOPIC, ROBOT_TOPIC, WORLD, link_poses

THREE_D, PLOT, STATES, RAW = "3D!cto", "Plot!cto", "StateTransitions!cto", "RawMessages!cto"
_MARGIN = 0.1  # m around the links and contact points when framing the camera


def layout(record: RunRecord | None = None) -> dict[str, Any]:
    """The layout JSON (as data) for ``record``, or the generic one."""
    paths = [] if record is None else [f"{STATE_TOPIC}.q.{_field(j)}" for j in record.result.joint_names]
    rows = [] if record is None else [
        *(f"{CONTACT_MODE_PREFIX}{c}.mode" for c in record.timeline.contacts),
        *(f"{LIMIT_MODE_PREFIX}{j}.mode" for j in record.timeline.limits),
    ]
    return {
        "configById": {
            THREE_D: _three_d(record),
            PLOT: {
                "foxglovePanelTitle": "Joint positions (rad or m)",
                "paths": [{"value": p, "enabled": True, "timestampMethod": "receiveTime"} for p in paths],
                "showLegend": True,
                "legendDisplay": "floating",
                "isSynced": True,
                "xAxisVal": "timestamp",
            },
            STATES: {
                "foxglovePanelTitle": "Modes",
                "paths": [{"value": p, "timestampMethod": "receiveTime"} for p in rows],
                "isSynced": True,
            },
            RAW: {"topicPath": STATE_TOPIC, "diffEnabled": False, "expansion": "all"},
        },
        "globalVariables": {},
        "userNodes": {},
        "playbackConfig": {"speed": 1.0},
        "layout": {
            "direction": "row",
            "splitPercentage": 55,
            "first": THREE_D,
            "second": {
                "direction": "column",
                "splitPercentage": 40,
                "first": PLOT,
                "second": {"direction": "column", "splitPercentage": 50, "first": STATES, "second": RAW},
            },
        },
    }


def _field(name: str) -> str:
    """A field name in a Foxglove message path: as it is when it is an id, else quoted (a free
    flyer's ``root_joint.x`` would otherwise read as field ``x`` of ``root_joint``)."""
    return name if re.fullmatch(r"[A-Za-z0-9_]+", name) else f'"{name}"'


def _three_d(record: RunRecord | None) -> dict[str, Any]:
    """3D panel: scene topics visible (the URDF layer off: /scene/robot draws the links), world fixed."""
    target, distance, frames, passive = np.zeros(3), 2.0, {}, False
    if record is not None:
        model = recorded_model(record)
        poses, passive = link_poses(model.robot, record.result), bool(model.passive)
        points = [p.translation for ps in poses.values() for p in ps]
        points += list(record.result.contact_point.transpose(0, 2, 1).reshape(-1, 3))
        if points:
            lo, hi = np.min(points, axis=0), np.max(points, axis=0)
            target, distance = (lo + hi) / 2, 2.0 * (float(np.max(hi - lo)) + 2 * _MARGIN)
        frames = {f"frame:{name}": {"visible": False} for name in [WORLD, *poses]}
    return {
        "followTf": WORLD,
        "followMode": "follow-pose",
        "scene": {"transforms": {"showLabel": False, "axisScale": 0.3}, "meshUpAxis": "z_up"},
        "transforms": frames,
        "topics": {
            ROBOT_TOPIC: {"visible": True},
            ENVIRONMENT_TOPIC: {"visible": True},
            CONTACTS_TOPIC: {"visible": True},
            ROBOT_DESCRIPTION_TOPIC: {"visible": False},
            **({PASSIVE_TOPIC: {"visible": True}} if passive else {}),
        },
        "layers": {
            "grid": {"layerId": "foxglove.Grid", "visible": True, "frameId": WORLD, "size": 2, "divisions": 20,
                     "color": "#ffffff40"},
        },
        "cameraState": {
            "perspective": True,
            "distance": round(distance, 3),
            "phi": 80.0,  # from +z; 90 is level
            "thetaOffset": 15.0,  # 0 looks along +y at the x–z plane, x to the right
            "target": [0.0, 0.0, 0.0],
            "targetOffset": [round(float(c), 3) for c in target],
            "targetOrientation": [0.0, 0.0, 0.0, 1.0],
            "fovy": 45.0,
            "near": 0.01,
            "far": 100.0,
        },
    }
