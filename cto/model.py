"""The physics of a problem, without the transcription: robot, contacts and their numeric
geometry, friction model, contact condition, integrator, joint limits and passive elements.

This is what verification, the energy audit, grasp measures and replay read (:mod:`cto.verify`,
:mod:`cto.energy`, :mod:`cto.grasp`, :mod:`cto.sim`); building it imports no CasADi (geometry
modules import it inside their symbolic functions only), so checking or replaying a result
does not load the NLP side. :class:`cto.problem.Problem` extends it with the kinds, the grid and
the solver's options.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from cto.compose import UrdfObject, add_object
from cto.contacts import GEOMETRIES, Geometry, SurfaceParams
from cto.contacts.conditions import CONDITIONS, Condition
from cto.errors import RobotError
from cto.friction import FrictionModel, model_of
from cto.integrators import INTEGRATORS, Integrator
from cto.kinds import Context, check_joints
from cto.passive.compile import compile_passive
from cto.passive.element import Element
from cto.registry import not_one_of_message, unknown_name_message
from cto.robot import Robot, read_urdf
from cto.spec import ProblemFile, Where, parse_dataclass
from cto.spec.model import Actuator, BodyPair, ContactSpec, FrictionSpec, PackageFile, RobotSpec
from cto.urdf_checks import check_urdf


@dataclass(frozen=True)
class Contact:
    """A resolved contact. ``chain`` (nv,) of 0/1: the joints that move its link or its surface."""

    spec: ContactSpec
    surface: SurfaceParams
    geometry: Geometry
    chain: np.ndarray


@dataclass(frozen=True)
class Surface:
    """A surface of the environment: its parameters and numeric geometry."""

    params: SurfaceParams
    geometry: Geometry


@dataclass(frozen=True)
class JointLimit:
    joint: str
    lower: float
    upper: float


@dataclass(frozen=True, kw_only=True)
class Model:
    """A problem's physics. ``gravity`` (3,) m/s²; ``max_sliding_speed`` m/s bounds slip speeds."""

    file: ProblemFile
    robot: Robot
    gravity: np.ndarray
    actuators: tuple[Actuator, ...]
    contacts: tuple[Contact, ...]
    friction: FrictionModel
    condition: Condition
    integrator: Integrator
    max_sliding_speed: float
    limits: tuple[JointLimit, ...]
    passive: tuple[Element, ...] = ()  # springs, dampers, tendons (cto/passive/)
    # (element, predecessor): the element's state before knot 0 is the predecessor's over interval
    # N, a half gait closed on its mirror (the symmetric constraint's passive_pairs); else initial()
    wrap: tuple[tuple[str, str], ...] = ()
    # every surface of the environment (a contact's among them), for the body check (cto.bodies)
    surfaces: tuple[Surface, ...] = ()
    # (link, surface or None for every surface): what environment.bodies.ignore lets through
    body_ignore: tuple[tuple[str, str | None], ...] = ()

    @property
    def name(self) -> str:
        return self.file.spec.name

    @property
    def actuator_names(self) -> list[str]:
        return [a.joint for a in self.actuators]

    @property
    def contact_names(self) -> list[str]:
        return [c.spec.name for c in self.contacts]

    def predecessor(self, element: Element) -> Element | None:
        """The element whose variables over interval N precede ``element``'s interval 1 across the
        wrap of a mirrored half gait (:attr:`wrap`), or None."""
        name = dict(self.wrap).get(element.name)
        return None if name is None else next(e for e in self.passive if e.name == name)

    def context(self, steps: int) -> Context:
        """What a kind is validated against, on a grid of ``steps`` intervals."""
        return Context(
            self.robot, self.actuator_names, self.contact_names, steps, self.file.spec.environment.gravity, self.passive,
            tuple(s.params.name for s in self.surfaces),
        )


def build_model(pf: ProblemFile) -> Model:
    """The physics of a problem file, every name in it checked (the first checks of ``cto check``)."""
    spec, root = pf.spec, pf.where()
    robot = _robot(spec.robot, root.key("robot"))
    if not robot.joints:
        raise (
            root.key("robot")
            .key("urdf")
            .error(
                f"{robot.urdf.name}: no joint moves the robot; a single rigid body moves on a floating base "
                "(robot.floating_base: true)"
            )
        )
    joints = robot.joint_names

    actuators = spec.robot.actuators
    at = root.key("robot").key("actuators")
    for i, a in enumerate(actuators):
        if a.joint not in joints:
            raise at.index(i).key("joint").error(not_one_of_message(a.joint, "joint", joints, robot.name))
        _one_dof(robot, a.joint, at.index(i).key("joint"), "an actuator drives")
    unique([a.joint for a in actuators], at, "actuated joint")

    surfaces = _surfaces(spec.environment.surfaces, robot, root.key("environment").key("surfaces"))
    contacts = []
    cw = root.key("contacts")
    unique([c.name for c in spec.contacts], cw, "contact name")
    for i, c in enumerate(spec.contacts):
        if c.link not in robot.link_index:
            raise cw.index(i).key("link").error(not_one_of_message(c.link, "link", robot.link_names, robot.name))
        if c.surface not in surfaces:
            raise cw.index(i).key("surface").error(unknown_name_message("surface", c.surface, sorted(surfaces)))
        params, geometry = surfaces[c.surface]
        if params.link == c.link:
            raise (
                cw.index(i)
                .key("surface")
                .error(f"surface {c.surface!r} is carried by the contact's own link {c.link!r}")
            )
        for one in _link_contacts(c, robot, cw.index(i)) if c.geometry == "link" else (c,):
            contacts.append(Contact(one, params, geometry, robot.chain_mask([c.link, params.link])))
    unique([c.spec.name for c in contacts], cw, "contact name")

    friction = _friction_model(spec.friction, root.key("friction"))

    dyn = root.key("dynamics")
    try:
        condition = CONDITIONS.get(spec.dynamics.contact_condition)
    except KeyError as e:
        raise dyn.key("contact_condition").error(e.args[0]) from None
    try:
        integrator = INTEGRATORS.get(spec.dynamics.integrator)
    except KeyError as e:
        raise dyn.key("integrator").error(e.args[0]) from None

    names = ([a.joint for a in actuators], [c.spec.name for c in contacts])
    ctx = Context(robot, *names, spec.horizon.steps, spec.environment.gravity)  # as Model.context
    limits = _limits(spec, robot, ctx, root.key("joint_limits"))
    passive = compile_passive(spec.passive, ctx, root)
    body_ignore = _body_ignore(spec.environment.bodies.ignore, robot, surfaces, root.key("environment").key("bodies"))
    return Model(
        file=pf,
        robot=robot,
        gravity=np.asarray(spec.environment.gravity, dtype=float),
        actuators=actuators,
        contacts=tuple(contacts),
        friction=friction,
        condition=condition,
        integrator=integrator,
        max_sliding_speed=spec.friction.max_sliding_speed,
        limits=limits,
        passive=passive,
        surfaces=tuple(Surface(params, geometry) for params, geometry in surfaces.values()),
        body_ignore=body_ignore,
    )


def _body_ignore(
    entries: tuple[str | BodyPair, ...], robot: Robot, surfaces: dict[str, Any], where: Where
) -> tuple[tuple[str, str | None], ...]:
    """``environment.bodies.ignore`` as (link, surface or None), every name checked."""
    out = []
    for i, entry in enumerate(entries):
        at = where.key("ignore").index(i)
        link, surface = (entry, None) if isinstance(entry, str) else (entry.link, entry.surface)
        if link not in robot.link_index:
            at = at if isinstance(entry, str) else at.key("link")
            raise at.error(not_one_of_message(link, "link", robot.link_names, robot.name))
        if surface is not None and surface not in surfaces:
            raise at.key("surface").error(unknown_name_message("surface", surface, sorted(surfaces)))
        out.append((link, surface))
    return tuple(out)


MOST_LINK_CONTACTS = 32  # a contact with geometry: link is at most this many sample contacts


def _link_contacts(spec: ContactSpec, robot: Robot, where: Where) -> list[ContactSpec]:
    """The contacts of ``geometry: link``: one per sample of the link's URDF geometry (a sphere
    its centre and radius, a rod the spheres of the capsule inscribed in it, a box its corners, a
    mesh its points; :func:`cto.geometry_samples.link_samples` with ``contact``),
    named ``<name>.<i>``, each with its point and radius and ``geometry: link`` still (the body
    check leaves the whole link to them, :func:`cto.bodies.own_contact_samples`)."""
    from cto.geometry_samples import link_samples  # reads meshes (trimesh) only when a file asks

    default = ContactSpec(name=spec.name, link=spec.link, surface=spec.surface, friction=spec.friction)
    for key in ("point", "radius"):
        if getattr(spec, key) != getattr(default, key):
            raise where.key(key).error("not with geometry: link (the link's geometry gives the points and radii)")
    samples = link_samples(robot.urdf_text, str(robot.urdf.parent), contact=True)[0].get(spec.link)
    if samples is None:
        raise where.key("geometry").error(f"link {spec.link!r} has no URDF geometry (collision or visual) to touch with")
    if len(samples.points) > MOST_LINK_CONTACTS:
        raise where.key("geometry").error(
            f"link {spec.link!r}'s geometry is {len(samples.points)} sample points, more than {MOST_LINK_CONTACTS}: "
            "give its contacts as points (point, radius) instead"
        )
    return [
        ContactSpec(name=f"{spec.name}.{i}", link=spec.link, point=tuple(float(x) for x in p), radius=float(r),
                    geometry="link", surface=spec.surface, friction=spec.friction)
        for i, (p, r) in enumerate(zip(samples.points, samples.radii, strict=True))
    ]


def _robot(spec: RobotSpec, where: Where) -> Robot:
    """The robot of ``robot.urdf``, composed with ``robot.objects`` (:mod:`cto.compose`)."""
    urdf = _urdf_path(spec.urdf, where.key("urdf"))
    # The physics of each file is checked on its own (:mod:`cto.urdf_checks`), so a refusal names
    # the file it is in; an object rides a floating joint, so its root link moves.
    try:
        text = read_urdf(urdf)
        check_urdf(text, urdf.name, spec.floating_base)
    except RobotError as e:
        raise where.key("urdf").error(str(e)) from None
    if not spec.objects:
        text = None  # the robot reads its own file
    else:
        ow = where.key("objects")
        if spec.floating_base:
            raise ow.error(
                "objects are added to a fixed-base robot (their poses are in its root link's frame); use floating_base: false"
            )
        unique([o.name for o in spec.objects], ow, "object name")
        for i, o in enumerate(spec.objects):
            path = _urdf_path(o.urdf, ow.index(i).key("urdf"))
            try:
                obj = read_urdf(path)
                check_urdf(obj, path.name, floating_base=True)
            except RobotError as e:
                raise ow.index(i).key("urdf").error(str(e)) from None
            try:
                text = add_object(text, urdf.name, UrdfObject(o.name, path.name, obj))
            except RobotError as e:
                raise ow.index(i).error(str(e)) from None
    try:
        return Robot(urdf, spec.floating_base, text=text)
    except RobotError as e:
        raise where.key("urdf").error(str(e)) from None


def _urdf_path(urdf: Path | PackageFile, where: Where) -> Path:
    """The URDF file: given, or found in an installed package."""
    if isinstance(urdf, Path):
        return urdf
    from cto.packages import PackageFileError, package_file

    try:
        return package_file(urdf.package, urdf.path)
    except PackageFileError as e:
        raise where.error(str(e)) from None


def _friction_model(spec: FrictionSpec, where: Where) -> FrictionModel:
    try:
        return model_of(spec.model, spec.directions)
    except KeyError as e:
        raise where.key("model").error(e.args[0]) from None
    except ValueError as e:
        raise where.key("directions").error(str(e)) from None


def unique(names: list[str], where: Where, what: str, hint: str = "") -> None:
    seen = set()
    for i, n in enumerate(names):
        if n in seen:
            raise where.index(i).error(f"duplicate {what} {n!r}{hint}")
        seen.add(n)


def _surfaces(raws: tuple, robot: Robot, where: Where) -> dict[str, tuple[SurfaceParams, Geometry]]:
    out: dict[str, tuple[SurfaceParams, Geometry]] = {}
    for i, raw in enumerate(raws):
        try:
            geometry = GEOMETRIES.get(raw.kind)
        except KeyError as e:
            raise raw.where.key("kind").error(e.args[0]) from None
        params = parse_dataclass(geometry.params, raw.params, raw.where)
        if params.link is not None and params.link not in robot.link_index:
            raise raw.where.key("link").error(not_one_of_message(params.link, "link", robot.link_names, robot.name))
        if params.name in out:
            raise where.index(i).key("name").error(f"duplicate surface name {params.name!r}")
        out[params.name] = (params, geometry)
    return out


def _limits(spec: Any, robot: Robot, ctx: Context, where: Where) -> tuple[JointLimit, ...]:
    js = spec.joint_limits
    check_joints(js.override, robot.joint_names, where.key("override"))
    if js.source == "off":
        if js.override or js.joints:
            raise where.error("'source: off' enforces no limits; remove 'joints' and 'override' or use 'source: urdf'")
        return ()
    names = list(js.joints) if js.joints is not None else ctx.actuators
    if js.joints is not None:
        check_joints(js.joints, robot.joint_names, where.key("joints"))
    names += [j for j in js.override if j not in names]
    limits = []
    for name in names:
        j = robot.joints[robot.joint_index[name]]
        lo, hi = js.override.get(name, (j.lower, j.upper))
        at = where.key("override").key(name) if name in js.override else where.key("joints")
        _one_dof(robot, name, at, "a joint limit bounds")
        if not (np.isfinite(lo) and np.isfinite(hi)):
            raise at.error(f"joint {name!r} has no finite limits in the URDF; give them under joint_limits.override")
        if lo >= hi:
            raise at.error(f"impossible bounds for {name!r}: lower {lo:g} ≥ upper {hi:g}")
        limits.append(JointLimit(name, float(lo), float(hi)))
    return tuple(limits)


def _one_dof(robot: Robot, name: str, where: Where, what: str) -> None:
    """``name`` (a joint of ``robot``) is a one-DOF joint, the only kind ``what``."""
    j = robot.joints[robot.joint_index[name]]
    if not j.one_dof:
        raise where.error(f"{name!r} is a {j.kind} joint ({j.nv} velocities); {what} one-DOF joints only")
