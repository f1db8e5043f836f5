"""The IK's tasks, one per module (see `task.Task` for the conventions)."""

from drake_limit_walk.ik.tasks.com_task import ComTask
from drake_limit_walk.ik.tasks.foot_corners_task import FootCornersTask
from drake_limit_walk.ik.tasks.foot_pose_task import FootPoseTask
from drake_limit_walk.ik.tasks.posture_task import PostureTask
from drake_limit_walk.ik.tasks.task import Task
from drake_limit_walk.ik.tasks.torso_task import TorsoTask

__all__ = ["ComTask", "FootCornersTask", "FootPoseTask", "PostureTask", "Task", "TorsoTask"]
