"""The knee torques a run's ground forces ask for (ours; docs/robots.md).

    python docs/knee_torque.py RESULTS/log.npz [--robot jvrc1]

For every tenth logged tick and each leg whose sole carries load, the moment of its four corner
forces (vertical, from the log's ``corner_forces``) about its knee's axis, at the logged
posture: the torque the knee must give to hold that load, leaving out the shank's and the
foot's own weight and inertia (a few percent on JVRC-1). Prints the largest, the 95th
percentile and the share of the loaded samples above a limit (``--limit``, default the knee
actuator's effort limit in the model).
"""

import argparse

import numpy as np

from drake_limit_walk.robot.description import SIDES, robot_description
from drake_limit_walk.robot.plant import MakeRobotPlant, RobotConfig
from drake_limit_walk.systems.contact_monitor import corner_order


def knee_torques(log: dict, robot: str) -> np.ndarray:
    """Rows of (t [s], leg 0 left / 1 right, |torque| [N m], load [N])."""
    plant = MakeRobotPlant(RobotConfig(name=robot))
    description = robot_description(plant)
    context = plant.CreateDefaultContext()
    corners = [plant.GetFrameByName(n) for n in corner_order(plant)]
    knees = [plant.GetJointByName(description.knee_joint_name(s)) for s in SIDES]
    nq = plant.num_positions()
    rows = []
    for k in range(0, len(log["t"]), 10):
        plant.SetPositions(context, log["state"][k, :nq])
        forces = log["corner_forces"][k]
        for leg, knee in enumerate(knees):
            f = forces[4 * leg: 4 * leg + 4]
            if f.sum() < 1.0:
                continue
            X = knee.frame_on_child().CalcPoseInWorld(context)
            axis = X.rotation().matrix() @ knee.revolute_axis()
            tau = sum(np.cross(corners[4 * leg + i].CalcPoseInWorld(context).translation() - X.translation(),
                               [0.0, 0.0, f[i]]) @ axis for i in range(4))
            rows.append((log["t"][k], leg, abs(tau), f.sum()))
    return np.array(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", help="a physics run's log.npz")
    parser.add_argument("--robot", default="jvrc1")
    parser.add_argument("--limit", type=float, default=None, help="[N m] (default: the model's knee effort limit)")
    args = parser.parse_args()
    log = dict(np.load(args.log))
    if "corner_forces" not in log:
        raise SystemExit(f"{args.log} has no corner_forces: a physics run's log is needed")
    limit = args.limit
    if limit is None:
        plant = MakeRobotPlant(RobotConfig(name=args.robot))
        knee = plant.GetJointByName(robot_description(plant).knee_joint_name("left"))
        (actuator,) = [plant.get_joint_actuator(a) for a in plant.GetJointActuatorIndices()
                       if plant.get_joint_actuator(a).joint().index() == knee.index()]
        limit = actuator.effort_limit()
    rows = knee_torques(log, args.robot)
    tau = rows[:, 2]
    print(f"{args.log}: knee torque from the ground forces, largest {tau.max():.0f} N m, 95th percentile "
          f"{np.percentile(tau, 95):.0f} N m; above {limit:.0f} N m on {np.mean(tau > limit):.0%} of "
          f"{len(tau)} loaded samples")


if __name__ == "__main__":
    main()
