"""Reader for the ZTK robot description format of the RoKi library.

The paper's robot, "mighty", is published as a ZTK file (RoKi's example models, LGPL-3.0-or-later).
This module turns such a file into plain dataclasses; `model_generator` writes the SDF from them.

Only what the mighty model uses is read: ``[chain]``, ``[optic]``, ``[shape]`` (polyhedra),
``[motor]`` (DC motors), ``[link]`` and ``[init]``. Conventions (checked against the published
facts of the model in the tests):

- ``frame`` is a 3x4 matrix ``[R | p]``: the pose of a link frame in its parent's link frame at
  zero joint angles.
- A revolute joint turns its link about the z axis of the link's own frame.
- ``COM`` [m] is in the link frame; ``inertia`` [kg m^2] is about the COM, in link-frame axes.
- ``min``/``max`` are joint limits in degrees.
- Shape vertices are in the owning link's frame [m].
"""

from __future__ import annotations

import dataclasses as dc
import re
from pathlib import Path

import numpy as np


class ZtkError(ValueError):
    """A ZTK file is missing, malformed, or inconsistent."""


@dc.dataclass
class Optic:
    name: str
    # RGB in [0, 1].
    ambient: tuple[float, float, float] = (0.5, 0.5, 0.5)
    diffuse: tuple[float, float, float] = (0.5, 0.5, 0.5)
    alpha: float = 1.0


@dc.dataclass
class Polyhedron:
    name: str
    optic: str
    # (N, 3) vertex positions in the owning link frame [m].
    vertices: np.ndarray
    # (M, 3) vertex indices of triangular faces.
    faces: np.ndarray


@dc.dataclass
class Motor:
    name: str
    # Torque constant k [N m / A].
    motor_constant: float
    # Admittance 1/R [1/Ohm].
    admittance: float
    # Supply voltage bound [V].
    max_voltage: float
    # Gear ratio G (output turns slower by G).
    gear_ratio: float
    # Rotor and gear inertia on the motor side [kg m^2].
    rotor_inertia: float
    gear_inertia: float

    @property
    def stall_torque(self) -> float:
        """Output torque at zero speed and full voltage, G k V / R [N m]."""
        return self.gear_ratio * self.motor_constant * self.max_voltage * self.admittance

    @property
    def no_load_speed(self) -> float:
        """Output speed at which back-EMF equals the supply, V / (G k) [rad/s]."""
        return self.max_voltage / (self.gear_ratio * self.motor_constant)


@dc.dataclass
class Link:
    name: str
    # "float" (the 6-DOF root), "revolute" or "fixed".
    joint_type: str
    parent: str | None
    # 4x4 pose of this link frame in the parent link frame at zero joint angle.
    X_PL: np.ndarray
    mass: float = 0.0
    com: np.ndarray = dc.field(default_factory=lambda: np.zeros(3))
    inertia: np.ndarray = dc.field(default_factory=lambda: np.zeros((3, 3)))
    # Joint limits [deg]; None for non-revolute joints.
    lower_deg: float | None = None
    upper_deg: float | None = None
    motor: str | None = None
    shapes: list[str] = dc.field(default_factory=list)


@dc.dataclass
class ZtkModel:
    name: str
    optics: dict[str, Optic]
    shapes: dict[str, Polyhedron]
    motors: dict[str, Motor]
    # In file order; a parent always precedes its children in the mighty file (checked).
    links: list[Link]
    # Initial position of the root [m] (from ``[init]``).
    root_position: np.ndarray

    def link(self, name: str) -> Link:
        for link in self.links:
            if link.name == name:
                return link
        raise KeyError(name)

    def world_poses(self) -> dict[str, np.ndarray]:
        """4x4 world poses of every link frame at zero joint angles, root at ``[init]``."""
        poses: dict[str, np.ndarray] = {}
        for link in self.links:
            if link.parent is None:
                X = link.X_PL.copy()
                X[:3, 3] += self.root_position
            else:
                X = poses[link.parent] @ link.X_PL
            poses[link.name] = X
        return poses


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _floats(text: str, count: int | None, where: str) -> list[float]:
    values = [float(v) for v in re.findall(_NUM, text)]
    if count is not None and len(values) != count:
        raise ZtkError(f"{where}: expected {count} numbers, found {len(values)} in {text!r}")
    return values


def _sections(lines: list[str]) -> list[tuple[str, int, list[tuple[int, str, str]]]]:
    """Splits the file into (tag, line number, [(line number, key, value)]) sections.

    Multi-line values in braces (``frame: { ... }``) are joined into one value.
    """
    sections: list[tuple[str, int, list[tuple[int, str, str]]]] = []
    pending: tuple[int, str, str] | None = None
    for number, raw in enumerate(lines, start=1):
        line = raw.split("%", 1)[0].strip()
        if pending is not None:
            lineno, key, value = pending
            value += " " + line
            if "}" in line:
                sections[-1][2].append((lineno, key, value))
                pending = None
            else:
                pending = (lineno, key, value)
            continue
        if not line:
            continue
        if line.startswith("[") and line.endswith("]"):
            sections.append((line[1:-1].strip(), number, []))
            continue
        if ":" not in line:
            raise ZtkError(f"line {number}: expected 'key: value', found {line!r}")
        if not sections:
            raise ZtkError(f"line {number}: {line!r} appears before any [section]")
        key, value = (s.strip() for s in line.split(":", 1))
        if "{" in value and "}" not in value:
            pending = (number, key, value)
        else:
            sections[-1][2].append((number, key, value))
    if pending is not None:
        raise ZtkError(f"line {pending[0]}: '{{' of {pending[1]!r} is never closed")
    return sections


def _pose(values: list[float]) -> np.ndarray:
    M = np.array(values).reshape(3, 4)
    X = np.eye(4)
    X[:3, :] = M
    return X


def load_ztk(path: str | Path) -> ZtkModel:
    """Reads a ZTK file.

    Raises:
        ZtkError: the file is missing or a section is malformed (the message names the line).
    """
    path = Path(path)
    if not path.is_file():
        raise ZtkError(f"ZTK model file {str(path)!r} does not exist")
    lines = path.read_text(encoding="utf-8", errors="strict").splitlines()
    name = ""
    optics: dict[str, Optic] = {}
    shapes: dict[str, Polyhedron] = {}
    motors: dict[str, Motor] = {}
    links: list[Link] = []
    root_position = np.zeros(3)
    for tag, start, entries in _sections(lines):
        where = f"{path.name}:{start} [{tag}]"
        kv: dict[str, list[tuple[int, str]]] = {}
        for lineno, key, value in entries:
            kv.setdefault(key, []).append((lineno, value))

        def one(key: str, default: str | None = None) -> str:
            if key not in kv:
                if default is None:
                    raise ZtkError(f"{where}: missing '{key}'")
                return default
            return kv[key][0][1]

        if tag == "chain":
            name = one("name")
        elif tag == "optic":
            optic = Optic(
                name=one("name"),
                ambient=tuple(_floats(one("ambient", "0.5 0.5 0.5"), 3, where)),
                diffuse=tuple(_floats(one("diffuse", "0.5 0.5 0.5"), 3, where)),
                alpha=_floats(one("alpha", "1"), 1, where)[0],
            )
            optics[optic.name] = optic
        elif tag == "shape":
            if one("type") != "polyhedron":
                raise ZtkError(f"{where}: only polyhedron shapes are supported")
            verts: dict[int, list[float]] = {}
            for lineno, value in kv.get("vert", []):
                m = re.match(r"\s*(\d+)\s*\{(.*)\}\s*$", value)
                if not m:
                    raise ZtkError(f"{path.name}:{lineno}: malformed vertex {value!r}")
                verts[int(m.group(1))] = _floats(m.group(2), 3, f"{path.name}:{lineno}")
            if sorted(verts) != list(range(len(verts))) or not verts:
                raise ZtkError(f"{where}: vertex indices must be 0..N-1")
            faces = [
                [int(v) for v in _floats(value, 3, f"{path.name}:{lineno}")]
                for lineno, value in kv.get("face", [])
            ]
            F = np.array(faces, dtype=int).reshape(-1, 3)
            if F.size and (F.min() < 0 or F.max() >= len(verts)):
                raise ZtkError(f"{where}: a face refers to a missing vertex")
            shapes[one("name")] = Polyhedron(
                name=one("name"),
                optic=one("optic", ""),
                vertices=np.array([verts[i] for i in range(len(verts))]),
                faces=F,
            )
        elif tag == "motor":
            if one("type", "dc") != "dc":
                raise ZtkError(f"{where}: only dc motors are supported")

            def num(key: str, default: str | None = None) -> float:
                return _floats(one(key, default), 1, where)[0]

            motor = Motor(
                name=one("name"),
                motor_constant=num("motorconstant"),
                admittance=num("admittance"),
                max_voltage=num("maxvoltage"),
                gear_ratio=num("gearratio", "1"),
                rotor_inertia=num("rotorinertia", "0"),
                gear_inertia=num("gearinertia", "0"),
            )
            motors[motor.name] = motor
        elif tag == "link":
            jtype = one("jointtype", "fixed")
            if jtype not in ("float", "revolute", "fixed"):
                raise ZtkError(f"{where}: unsupported jointtype {jtype!r}")
            link = Link(
                name=one("name"),
                joint_type=jtype,
                parent=kv["parent"][0][1] if "parent" in kv else None,
                X_PL=_pose(_floats(one("frame", "{1 0 0 0 0 1 0 0 0 0 1 0}"), 12, where)),
                mass=_floats(one("mass", "0"), 1, where)[0],
                com=np.array(_floats(one("COM", "{0 0 0}"), 3, where)),
                inertia=np.array(_floats(one("inertia", "{0 0 0 0 0 0 0 0 0}"), 9, where)).reshape(3, 3),
                motor=kv["motor"][0][1] if "motor" in kv else None,
                shapes=[v for _, v in kv.get("shape", [])],
            )
            if jtype == "revolute":
                link.lower_deg = _floats(one("min"), 1, where)[0]
                link.upper_deg = _floats(one("max"), 1, where)[0]
                if link.lower_deg > link.upper_deg:
                    raise ZtkError(f"{where}: min {link.lower_deg} > max {link.upper_deg}")
            links.append(link)
        elif tag == "init":
            for _, value in kv.get("joint", []):
                parts = value.split()
                if parts and parts[0] == (links[0].name if links else parts[0]):
                    root_position = np.array([float(v) for v in parts[1:4]])
        # Other sections are not needed by this project and are ignored on purpose.
    if not links:
        raise ZtkError(f"{path}: no [link] section found")
    seen: set[str] = set()
    for link in links:
        if link.parent is not None and link.parent not in seen:
            raise ZtkError(f"link {link.name!r}: parent {link.parent!r} is not defined before it")
        for s in link.shapes:
            if s not in shapes:
                raise ZtkError(f"link {link.name!r}: unknown shape {s!r}")
        if link.motor is not None and link.motor not in motors:
            raise ZtkError(f"link {link.name!r}: unknown motor {link.motor!r}")
        seen.add(link.name)
    return ZtkModel(name, optics, shapes, motors, links, root_position)
