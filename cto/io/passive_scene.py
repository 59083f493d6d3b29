"""``/scene/passive``: the passive elements of a result drawn as lines (the seed's Fig. 7 draws
FastRunner's springs and tendons as thin lines).

One entity per element (id its name, in ``world``) at every knot: a line between its two
anchors (:meth:`cto.passive.element.Drawing.anchors`): a joint spring's between the centres of mass
of the two bodies its joint connects (the joint's origin where one is the world), a spring's, a
tendon's or a loop closure's between its two points (a closed loop's line has length ~0), in the
element's ``colour``; an element with unilateral force variables (a tendon) is drawn grey while they are all
zero (≤ 1e-6 of their largest value) over the step ending at the knot (slack; knot 0 shows step
1), and an element with a mode row (a clutch) while its mode is ``free`` over that step (its
spring disconnected). Metadata: ``kind``, ``length`` (m, the distance between the anchors) and,
for an element with a mode row, ``mode`` (engaged or free).

The elements are the model's (:attr:`cto.model.Model.passive`, the URDF's ``<mimic>`` couplings
first), the anchors come from the link poses the scene already has.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pinocchio as pin
from foxglove import Context
from foxglove.channels import SceneUpdateChannel
from foxglove.messages import (
    Color,
    KeyValuePair,
    LinePrimitive,
    LinePrimitiveLineType,
    Point3,
    SceneEntity,
    SceneUpdate,
    Timestamp,
)

from cto.io.record import RunRecord
from cto.passive.base import block_name, values_of
from cto.passive.element import Element, PointSpec

PASSIVE_TOPIC = "/scene/passive"
LINE_THICKNESS = 0.008  # m
SLACK = 1e-6  # a force variable at most this fraction of its largest value is slack (the solver's zero is ~1e-11)
_SLACK_COLOR = (0.6, 0.6, 0.6, 1.0)


def passive_messages(
    ctx: Context, record: RunRecord, elements: Sequence[Element], poses: dict[str, list[pin.SE3]], times: list[int]
) -> list[Any]:
    """Every ``/scene/passive`` message of ``elements`` (none without elements)."""
    if not elements:
        return []
    channel = SceneUpdateChannel(PASSIVE_TOPIC, context=ctx)
    extras = record.result.extras
    out = []
    for k, ns in enumerate(times):
        at = _Posed(poses, k)
        entities = []
        for e in elements:
            a, b = (np.asarray(p, dtype=float) for p in e.anchors(at))
            forces = [extras[block_name(e, var)] for var in e.variables
                      if var.is_force and var.lower == 0 and block_name(e, var) in extras]
            slack = bool(forces) and all(np.all(f[:, max(k - 1, 0)] <= SLACK * np.max(f, initial=0.0)) for f in forces)
            held = all(block_name(e, var) in extras for var in e.variables)
            mode = e.mode(values_of(e, extras, max(k - 1, 0))) if held else None
            rgba = _SLACK_COLOR if slack or mode == "free" else e.colour
            line = LinePrimitive(type=LinePrimitiveLineType.LineStrip, thickness=LINE_THICKNESS, scale_invariant=False,
                                 points=[_point(a), _point(b)], color=Color(r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3]))
            entities.append(SceneEntity(
                timestamp=Timestamp(sec=ns // 10**9, nsec=ns % 10**9), frame_id="world", id=e.name, lines=[line],
                metadata=[KeyValuePair(key="kind", value=e.kind),
                          KeyValuePair(key="length", value=f"{float(np.linalg.norm(a - b)):.6g}"),
                          *([KeyValuePair(key="mode", value=mode)] if mode is not None else [])],
            ))
        out.append((ns, channel, SceneUpdate(entities=entities)))
    return out


class _Posed:
    """Positions of body points at knot k from the scene's link poses (all an anchor needs)."""

    def __init__(self, poses: dict[str, list[pin.SE3]], k: int) -> None:
        self.poses, self.k = poses, k

    def position(self, p: PointSpec) -> np.ndarray:
        point = np.asarray(p.point, dtype=float)
        return point if p.link is None or p.link not in self.poses else self.poses[p.link][self.k].act(point)


def _point(p: np.ndarray) -> Point3:
    return Point3(x=float(p[0]), y=float(p[1]), z=float(p[2]))
