"""The passive elements of a problem file: the URDF's ``<mimic>`` couplings, then every entry
under ``passive``, each parsed by its registered kind (importing :mod:`cto.passive` registers
them all) and checked against the robot."""

from __future__ import annotations

from collections.abc import Sequence

from cto.kinds import Context, parse_kind
from cto.passive.base import PASSIVE, entry_name
from cto.passive.element import Element
from cto.passive.mimic import check_couplings, urdf_elements
from cto.passive.urdf_dynamics import require_entry
from cto.spec.parse import Raw, Where


def compile_passive(raws: Sequence[Raw], ctx: Context, where: Where) -> tuple[Element, ...]:
    """The elements of the URDF's ``<mimic>`` joints (:func:`cto.passive.mimic.urdf_elements`),
    then of the file's ``passive`` entries (``where``: the file's root), names unique, each joint
    following one leader at most; a URDF with ``<dynamics>`` values needs an ``urdf_dynamics`` entry."""
    urdf = where.key("robot").key("urdf")
    require_entry(ctx.robot, raws, urdf)
    elements: list[Element] = list(urdf_elements(ctx.robot))
    places: dict[str, Where] = {e.name: urdf for e in elements}
    seen: dict[str, str] = {e.name: "the URDF's <mimic>" for e in elements}
    kinds_seen: set[str] = set()
    for i, raw in enumerate(raws):
        kind, params = parse_kind(PASSIVE, raw, ctx)
        if raw.kind == "urdf_dynamics" and raw.kind in kinds_seen:
            raise raw.where.key("kind").error("give urdf_dynamics once: it says what to do with the whole URDF")
        kinds_seen.add(raw.kind)
        for element in kind.build(params, ctx.robot, entry_name(params, raw.kind, i)):
            if element.name in seen:
                raise raw.where.error(f"duplicate passive element name {element.name!r} (first: {seen[element.name]})")
            seen[element.name], places[element.name] = f"passive[{i}]", raw.where
            elements.append(element)
    check_couplings(elements, places)
    return tuple(elements)
