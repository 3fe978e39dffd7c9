"""E-APF planning and computed-torque control of the Kinova Gen3, from Python.

The compiled part (``eapf._eapf``, Rust via PyO3) holds the model, kinematics and
dynamics, obstacles, the planner, the trajectory optimiser, the controller, the plant
and the closed loop; arrays go in and out as float64 NumPy arrays (lists are accepted;
joint-space arguments of the model take a batch ``(k, N)`` too). Errors are the classes
of :mod:`eapf.errors`. Parameter sweeps on Dask: ``python -m eapf.sweep``.

Units are SI (m, rad, kg, s, N·m); poses are 4×4 homogeneous matrices in the robot's
base frame. Long calls (plans, optimisations, closed loops, batches) release the
interpreter, so Python threads run them in parallel.
"""

from . import errors
from ._eapf import (
    MAX_DOF,
    PLANNER_PRESETS,
    ArmCapsules,
    ComputedTorque,
    Model,
    Obstacle,
    Outcome,
    OutcomeKind,
    PlannedPath,
    Planner,
    Plant,
    Scene,
    Solution,
    StepResult,
    StepStatus,
    Trajectory,
    __version__,
    closed_loop,
    evaluate_plan,
    optimise,
    optimiser_defaults,
    paper_scene,
    plan,
    planner_config,
    planner_preset,
    planner_variants,
    random_scenes,
    trajectory_limits_preset,
)
from .config import (
    Escape,
    FirstOrder,
    SampledEscape,
    SelfCollision,
    FieldParams,
    GoalFactor,
    OptimiserOptions,
    PlannerConfig,
    PlantConfig,
    TrajectoryLimits,
)
from .errors import *  # noqa: F401,F403  (the exception classes at top level)

__all__ = [
    "MAX_DOF", "PLANNER_PRESETS", "ArmCapsules", "ComputedTorque", "Model", "Obstacle",
    "Outcome", "OutcomeKind", "PlannedPath", "Planner", "Plant", "Scene", "Solution",
    "StepResult", "StepStatus", "Trajectory", "__version__", "closed_loop", "evaluate_plan",
    "optimise", "optimiser_defaults", "paper_scene", "plan", "planner_config",
    "planner_preset", "planner_variants", "random_scenes", "trajectory_limits_preset",
    "Escape", "FieldParams", "FirstOrder", "SampledEscape", "SelfCollision", "GoalFactor", "OptimiserOptions", "PlannerConfig", "PlantConfig",
    "TrajectoryLimits", "errors",
] + errors.__all__
