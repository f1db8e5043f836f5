"""The largest push the feet alone can hold, from the model: the capture-point bound.

A horizontal velocity change dv of the COM moves the capture point xi = p + v / omega by
dv / omega (omega = sqrt(g / z), the COM-ZMP model's at rest). With the ankles alone (no step),
the robot can hold it only while xi stays in the support polygon S, so along a direction u

    dv_max(u) = omega d(u),    J_max(u) = m omega d(u)

with d(u) the distance from the COM's ground projection to the edge of S along u. This is an
upper bound for the ankle strategy (the ZMP at the very edge, the foot not tipping; a push of
finite duration is not an instantaneous dv). Two supports: standing (both soles, the COM between
them) and single support (one sole, the COM over its centre), at the standing posture of a COM
height.

    python -m drake_limit_walk.experiments.push_limits [--com-height 0.29]   # prints the table
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from drake_limit_walk.ik.posture import SolveStandingPosture
from drake_limit_walk.math import com_zmp
from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig
from drake_limit_walk.systems.contact_monitor import corner_order

DIRECTIONS = {0.0: "forward", 90.0: "left", 180.0: "backward", 270.0: "right"}


def edge_distance(point: np.ndarray, hull: np.ndarray, direction: np.ndarray) -> float:
    """Distance from ``point`` (inside the convex polygon ``hull``, counter-clockwise vertices)
    to its boundary along the unit ``direction`` [m]."""
    best = math.inf
    for a, b in zip(hull, np.roll(hull, -1, axis=0)):
        edge = b - a
        denom = direction[0] * edge[1] - direction[1] * edge[0]
        if abs(denom) < 1e-15:
            continue
        rel = a - point
        t = (rel[0] * edge[1] - rel[1] * edge[0]) / denom  # along the ray
        s = (rel[0] * direction[1] - rel[1] * direction[0]) / denom  # along the edge
        if t >= 0 and -1e-12 <= s <= 1 + 1e-12:
            best = min(best, t)
    return best


def ankle_push_limits(com_height: float = 0.29, g: float = com_zmp.GRAVITY,
                      robot: RobotConfig | None = None) -> list[dict]:
    """Per support and direction: d [m], dv_max [m/s] and the impulse J_max [N s] (``robot``:
    default mighty)."""
    plant = MakeRobotPlant(robot)
    q = SolveStandingPosture(plant, com_height)
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    mass = plant.CalcTotalMass(context)
    com = plant.CalcCenterOfMassPositionInWorld(context)
    corners = np.array([plant.GetFrameByName(n).CalcPoseInWorld(context).translation() for n in corner_order(plant)])
    omega = math.sqrt(g / (com[2] - corners[:, 2].mean()))
    rows = []
    for support, pts, centre in (("both soles", corners[:, :2], com[:2]),
                                 ("one sole (left)", corners[:4, :2], corners[:4, :2].mean(axis=0))):
        hull = com_zmp.convex_hull(pts)
        for deg, name in DIRECTIONS.items():
            u = np.array([math.cos(math.radians(deg)), math.sin(math.radians(deg))])
            d = edge_distance(centre, hull, u)
            rows.append({"support": support, "direction": name, "d_m": d, "dv_mps": omega * d,
                         "impulse_ns": mass * omega * d, "omega": omega, "mass": mass})
    return rows


def markdown(rows: list[dict]) -> str:
    lines = ["| support | direction | d to the edge [m] | dv max [m/s] | impulse max [N s] |", "|---|---|---|---|---|"]
    lines += [f"| {r['support']} | {r['direction']} | {r['d_m']:.3f} | {r['dv_mps']:.2f} | {r['impulse_ns']:.2f} |"
              for r in rows]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--com-height", type=float, default=0.29, help="standing COM height [m] (default 0.29)")
    args = parser.parse_args(argv)
    rows = ankle_push_limits(args.com_height)
    print(f"omega = {rows[0]['omega']:.2f} 1/s, m = {rows[0]['mass']:.2f} kg, COM height {args.com_height} m\n")
    print(markdown(rows))


if __name__ == "__main__":
    main()
