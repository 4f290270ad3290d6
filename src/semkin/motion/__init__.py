"""Motion: MoveIt-Task-Constructor-style stages, containers, solvers, IK, collision checking,
time parameterization and solutions.

The planning scene is built from what the caller gives it (never from the simulator)::

    from semkin.core import SE3
    from semkin.motion import CollisionObject, CurrentState, MoveTo, PlanningScene, State, Task
    from semkin.robot import DEFAULT_ROBOT

    scene = PlanningScene.from_objects([
        CollisionObject.table(),
        CollisionObject.box("cube", (0.04, 0.04, 0.04), SE3.from_xyz_yaw(0.5, 0.0, 0.0, 0.0)),
    ])
    start = State(DEFAULT_ROBOT.named_pose("home"), 0.05, scene)
    task = Task("observe", [CurrentState("current"), MoveTo("observe", goal="observe")])
    solution = task.plan(start)[0]     # raises PlanningFailure with an explanation tree
    print(task.describe())

Tasks made of primitives come from the template library (``semkin.library``, ``semkin.tasks``).
"""

from semkin.motion.collision import CollisionChecker, Contact, checker_for
from semkin.motion.containers import Alternatives, Fallbacks, SerialContainer
from semkin.motion.errors import PlanningError, PlanningFailure
from semkin.motion.ik import IKSolver, ur_ik
from semkin.motion.registry import STAGE_TYPES, stage_type
from semkin.motion.scene import CollisionObject, PlanningScene
from semkin.motion.solution import GripperCommand, Solution, State, SubSolution
from semkin.motion.solvers import CartesianPath, JointInterpolation, SamplingPlanner, seed_ompl
from semkin.motion.stage import PROPERTY_DEFAULTS, Stage
from semkin.motion.stages import (
    ComputeIK,
    Connect,
    CurrentState,
    FixedState,
    GenerateGraspPose,
    GeneratePlacePose,
    GeneratePose,
    Gripper,
    ModifyPlanningScene,
    MoveRelative,
    MoveTo,
)
from semkin.motion.task import Task
from semkin.motion.trajectory import JointTrajectory, Limits, time_linear, time_smooth

__all__ = [
    "CollisionObject", "PlanningScene", "CollisionChecker", "Contact", "checker_for",
    "State", "Solution", "SubSolution", "GripperCommand", "JointTrajectory", "Limits", "time_linear", "time_smooth",
    "IKSolver", "ur_ik", "JointInterpolation", "CartesianPath", "SamplingPlanner", "seed_ompl",
    "Stage", "PROPERTY_DEFAULTS", "CurrentState", "FixedState", "GeneratePose", "GenerateGraspPose",
    "GeneratePlacePose", "ComputeIK", "MoveTo", "MoveRelative", "Gripper", "ModifyPlanningScene", "Connect",
    "SerialContainer", "Alternatives", "Fallbacks", "Task", "STAGE_TYPES", "stage_type",
    "PlanningError", "PlanningFailure",
]
