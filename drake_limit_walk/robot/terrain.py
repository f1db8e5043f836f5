"""Terrain (ours, beyond the paper's flat floor): boxes and a seeded rough floor of boards.

A scenario's ``terrain:`` lists boxes (centre, size, yaw, and pitch/roll for a slope) and an
optional ``rough`` floor: a grid of square boards whose tops are drawn uniformly in
[-height_range, +height_range] from ``seed``. This module is Drake-free: it validates the
config, turns it into the boxes the plant registers (`terrain_boxes`) and answers the height of
the ground at points (`TerrainMap.heights_at`, `height_at`), e.g. for the metrics and the tests.
`robot.plant.AddRobotPlant` registers the boxes as collision and visual geometry, so Meshcat
and the replay draw them.

The floor is the top face of a 20 m ground box, at ``ground_z`` (0 by default; lower for a
robot that starts on a platform, a box with its top at z = 0, and steps down from it). A rough
floor replaces the ground inside its rectangle: the ground is then four boxes around it, and
each board reaches down to the ground box's bottom, so a board lower than the ground is a hole.

The walking controller is not told the terrain (``known: false``, the default): it finds the
ground with its feet (``walking.controller.touchdown: contact``, the contact flags from the
corners' forces, ``robot.contact_sensing: force``) and takes its COM height reference from the
soles it stands on (``walking.controller.com_height_reference: feet``). With ``known: true``
the stepping plans each landing at the terrain's height under the landing sole and moves a
landing target off an edge (`walking.stepping`).

The robot starts standing at the origin at z = 0: the ground under the start square
(`START_HALF_SIZE`) must be at z = 0 (the floor, or a platform).
"""

import dataclasses as dc
import math

import numpy as np

from drake_limit_walk.math.rotation import rpy_matrix

# Ground box: side and thickness [m]; its top face is z = 0.
GROUND_SIZE = 20.0
GROUND_THICKNESS = 1.0
# Half side of the square around the origin the robot starts in, kept free of terrain [m].
START_HALF_SIZE = 0.12
# Largest tilt of a terrain box (pitch, roll) [rad] and largest number of rough boards.
MAX_TILT = math.radians(20.0)
MAX_BOARDS = 2000


@dc.dataclass
class TerrainBox:
    """A box on the floor (world frame)."""

    # Centre of the box [m].
    centre: list[float] = dc.field(default_factory=lambda: [0.4, 0.0, 0.01])
    # Full side lengths along the box's own x, y, z [m].
    size: list[float] = dc.field(default_factory=lambda: [0.2, 0.6, 0.02])
    # Orientation, roll-pitch-yaw about the box centre [rad]; a pitch makes a slope (a negative
    # pitch rises towards +x).
    yaw: float = 0.0
    pitch: float = 0.0
    roll: float = 0.0


@dc.dataclass
class RoughFloor:
    """A seeded floor of square boards; ``board_size`` 0 (the default) means none."""

    # Side of each square board [m]; 0: no rough floor.
    board_size: float = 0.0
    # The boards' top heights are uniform in [-height_range, +height_range] [m].
    height_range: float = 0.01
    # Seed of the heights (numpy's default_rng).
    seed: int = 0
    # The rectangle the boards cover: x from start_x over length, y centred on 0 over width [m].
    start_x: float = 0.15
    length: float = 2.0
    width: float = 0.6


@dc.dataclass
class TerrainConfig:
    """The ground the robot walks on: flat (the default), boxes, a rough floor."""

    # Height of the ground box's top face [m]: 0 (the default) or lower, e.g. under a start
    # platform (a box whose top is z = 0) to step down from.
    ground_z: float = 0.0
    boxes: list[TerrainBox] = dc.field(default_factory=list)
    rough: RoughFloor = dc.field(default_factory=RoughFloor)
    # Whether the walking controller is told the terrain (plans its landings on it) [ours].
    known: bool = False

    @property
    def flat(self) -> bool:
        return not self.boxes and self.rough.board_size == 0.0 and self.ground_z == 0.0

    def validate(self) -> None:
        """Raises ValueError naming the field, the value and what is allowed."""
        if not (math.isfinite(self.ground_z) and -0.2 <= self.ground_z <= 0.0):
            raise ValueError(f"terrain.ground_z={self.ground_z!r} must be in [-0.2, 0] m")
        for i, box in enumerate(self.boxes):
            where = f"terrain.boxes[{i}]"
            for name, n in (("centre", 3), ("size", 3)):
                value = getattr(box, name)
                if len(value) != n or not all(math.isfinite(v) for v in value):
                    raise ValueError(f"{where}.{name}={value!r} must be {n} finite numbers [m]")
            if min(box.size) <= 0:
                raise ValueError(f"{where}.size={box.size!r} must be positive side lengths [m]")
            if max(box.size) > GROUND_SIZE:
                raise ValueError(f"{where}.size={box.size!r}: no side may exceed the ground's {GROUND_SIZE} m")
            for name in ("yaw", "pitch", "roll"):
                value = getattr(box, name)
                if not math.isfinite(value):
                    raise ValueError(f"{where}.{name}={value!r} must be a finite angle [rad]")
            for name in ("pitch", "roll"):
                if abs(getattr(box, name)) > MAX_TILT:
                    raise ValueError(f"{where}.{name}={getattr(box, name)!r} must be within "
                                     f"+/-{MAX_TILT:.3f} rad (20 deg)")
        r = self.rough
        if not (math.isfinite(r.board_size) and (r.board_size == 0.0 or 0.02 <= r.board_size <= 0.5)):
            raise ValueError(f"terrain.rough.board_size={r.board_size!r} must be 0 (none) or in [0.02, 0.5] m")
        if r.board_size:
            if not (math.isfinite(r.height_range) and 0.0 <= r.height_range <= 0.05):
                raise ValueError(f"terrain.rough.height_range={r.height_range!r} must be in [0, 0.05] m")
            for name in ("length", "width"):
                value = getattr(r, name)
                if not (math.isfinite(value) and r.board_size <= value <= 0.5 * GROUND_SIZE):
                    raise ValueError(f"terrain.rough.{name}={value!r} must be in "
                                     f"[board_size, {0.5 * GROUND_SIZE}] m")
            if not (math.isfinite(r.start_x) and abs(r.start_x) + r.length < 0.5 * GROUND_SIZE):
                raise ValueError(f"terrain.rough.start_x={r.start_x!r} with length {r.length!r} must "
                                 f"stay inside the ground (|x| < {0.5 * GROUND_SIZE} m)")
            count = _board_counts(r)
            if count[0] * count[1] > MAX_BOARDS:
                raise ValueError(f"terrain.rough: {count[0]} x {count[1]} boards; at most {MAX_BOARDS} "
                                 "(larger board_size or a smaller length x width)")
        terrain = TerrainMap(self)
        for corner in ((1, 1), (1, -1), (-1, 1), (-1, -1), (0, 0)):
            x, y = (START_HALF_SIZE * c for c in corner)
            if abs(terrain.height_at(x, y)) > 1e-9:
                raise ValueError(
                    f"the ground under the robot's start (|x|, |y| <= {START_HALF_SIZE} m around the origin) "
                    f"is at z = {terrain.height_at(x, y):.4f} m at ({x:.2f}, {y:.2f}); the robot starts "
                    "standing at z = 0: move the box, the rough floor's start_x, or add a start platform "
                    "with its top at z = 0")


@dc.dataclass(frozen=True)
class BoxSpec:
    """One box to register: name, centre [m], roll-pitch-yaw [rad], full size [m]."""

    name: str
    centre: tuple[float, float, float]
    rpy: tuple[float, float, float]
    size: tuple[float, float, float]


def _board_counts(r: RoughFloor) -> tuple[int, int]:
    return max(1, round(r.length / r.board_size)), max(1, round(r.width / r.board_size))


def rough_board_heights(r: RoughFloor) -> np.ndarray:
    """The boards' top heights, (nx, ny) [m], from the seed."""
    nx, ny = _board_counts(r)
    return np.random.default_rng(r.seed).uniform(-r.height_range, r.height_range, size=(nx, ny))


def _rough_rectangle(r: RoughFloor) -> tuple[float, float, float, float]:
    nx, ny = _board_counts(r)
    x0, y0 = r.start_x, -0.5 * ny * r.board_size
    return x0, x0 + nx * r.board_size, y0, -y0


def terrain_boxes(config: TerrainConfig) -> list[BoxSpec]:
    """Every box of the ground and the terrain: the ground (one box, or four around a rough
    floor), the rough floor's boards and the scenario's boxes."""
    half, bottom = 0.5 * GROUND_SIZE, config.ground_z - GROUND_THICKNESS
    out = []
    r = config.rough
    if not r.board_size:
        out.append(BoxSpec("ground", (0.0, 0.0, config.ground_z - 0.5 * GROUND_THICKNESS), (0.0, 0.0, 0.0),
                           (GROUND_SIZE, GROUND_SIZE, GROUND_THICKNESS)))
    else:
        x0, x1, y0, y1 = _rough_rectangle(r)
        # Back and front strips over the whole width; left and right strips beside the boards.
        for name, (xa, xb, ya, yb) in (("ground_back", (-half, x0, -half, half)),
                                       ("ground_front", (x1, half, -half, half)),
                                       ("ground_left", (x0, x1, y1, half)),
                                       ("ground_right", (x0, x1, -half, y0))):
            out.append(BoxSpec(name, (0.5 * (xa + xb), 0.5 * (ya + yb), config.ground_z - 0.5 * GROUND_THICKNESS),
                               (0.0, 0.0, 0.0),
                               (xb - xa, yb - ya, GROUND_THICKNESS)))
        heights = rough_board_heights(r)
        s = r.board_size
        for i in range(heights.shape[0]):
            for j in range(heights.shape[1]):
                top = float(heights[i, j])
                out.append(BoxSpec(f"rough_board_{i}_{j}",
                                   (x0 + (i + 0.5) * s, y0 + (j + 0.5) * s, 0.5 * (top + bottom)),
                                   (0.0, 0.0, 0.0), (s, s, top - bottom)))
    for i, box in enumerate(config.boxes):
        out.append(BoxSpec(f"terrain_box_{i}", tuple(map(float, box.centre)),
                           (float(box.roll), float(box.pitch), float(box.yaw)), tuple(map(float, box.size))))
    return out


def box_tops(c: np.ndarray, R: np.ndarray, h: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """The height of a box's top face over each point of ``xy`` (k x 2) [m] (centre c, rotation R,
    half sizes h): NaN where the point is not under it, everywhere when the box has no top face
    (tilted past vertical)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    n = R[:, 2]  # the top face's normal
    if n[2] <= 1e-6:
        return np.full(len(xy), np.nan)
    top = c + h[2] * n
    z = top[2] - (n[0] * (xy[:, 0] - top[0]) + n[1] * (xy[:, 1] - top[1])) / n[2]
    local = (np.column_stack([xy, z]) - c) @ R  # (row-wise R.T @ (p - c))
    inside = (np.abs(local[:, 0]) <= h[0] + 1e-12) & (np.abs(local[:, 1]) <= h[1] + 1e-12)
    return np.where(inside, z, np.nan)


def box_top(c: np.ndarray, R: np.ndarray, h: np.ndarray, x: float, y: float) -> float | None:
    """The height of a box's top face over (x, y) [m], or None when the point is not under it
    (`box_tops` for one point)."""
    z = float(box_tops(c, R, h, np.array([[x, y]]))[0])
    return None if math.isnan(z) else z


# The height map's index: its cell [m] and the most cells a box is listed in (`TerrainMap`).
INDEX_CELL = 0.05
INDEX_MAX_CELLS = 400


class TerrainMap:
    """The height of the ground under a point: the highest top face over it, the ground box's top
    elsewhere (a top face, not a side: a box tilted past vertical has none)."""

    def __init__(self, config: TerrainConfig):
        self._ground_z = float(config.ground_z)
        self._boxes = []
        for spec in terrain_boxes(config):
            R = rpy_matrix(spec.rpy)
            self._boxes.append((np.array(spec.centre), R, 0.5 * np.array(spec.size)))
        # A grid of INDEX_CELL cells over the boxes' xy extents, so that a query reads the few
        # boxes over its cell (a rough floor has hundreds of boards); boxes over more than
        # INDEX_MAX_CELLS cells (the ground) are read by every query.
        signs = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)], float)
        self._big, self._cells = [], {}
        for k, (c, R, h) in enumerate(self._boxes):
            xy = (c + (signs * h) @ R.T)[:, :2]
            (i0, j0), (i1, j1) = np.floor(xy.min(axis=0) / INDEX_CELL), np.floor(xy.max(axis=0) / INDEX_CELL)
            if (i1 - i0 + 1) * (j1 - j0 + 1) > INDEX_MAX_CELLS:
                self._big.append(k)
                continue
            for i in range(int(i0), int(i1) + 1):
                for j in range(int(j0), int(j1) + 1):
                    self._cells.setdefault((i, j), []).append(k)

    def heights_at(self, xy: np.ndarray) -> np.ndarray:
        """The ground's height at each point of ``xy`` (k x 2) [m]: the highest top face over it
        (the boxes listed in its index cell and the big ones), the ground box's top elsewhere."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        best = np.full(len(xy), np.nan)

        def over(rows: np.ndarray, boxes) -> None:
            for k in boxes:
                z = box_tops(*self._boxes[k], xy[rows])
                best[rows] = np.fmax(best[rows], z)  # (NaN: not under this box)

        everything = np.arange(len(xy))
        over(everything, self._big)
        if self._cells:
            cells = np.floor(xy / INDEX_CELL).astype(np.int64)
            # (One integer per cell, for a fast 1-D unique: cells within +/-2^20 of the origin.)
            _, first, which = np.unique(cells[:, 0] * (1 << 21) + cells[:, 1], return_index=True,
                                        return_inverse=True)
            for key, row in enumerate(first):
                boxes = self._cells.get((int(cells[row, 0]), int(cells[row, 1])))
                if boxes:
                    over(everything[which.reshape(-1) == key], boxes)
        return np.where(np.isnan(best), self._ground_z, best)

    def height_at(self, x: float, y: float) -> float:
        """The ground's height at (x, y) [m] (`heights_at` for one point)."""
        return float(self.heights_at(np.array([[x, y]]))[0])

    def landing_height(self, corners_xy: np.ndarray) -> float:
        """The height a sole lands at with its corners over ``corners_xy`` (k x 2): the highest
        ground under any of them [m]."""
        return float(self.heights_at(corners_xy).max())
