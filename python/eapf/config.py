"""Configuration objects mirroring the core's configuration types.

Each is a dataclass with the core's field names, units and defaults; ``to_dict()`` gives
the nested dict the compiled functions take (they also accept plain dicts, partial ones
included: missing keys keep the preset's values). New core options appear here as new
fields. Presets come from the core itself, so the numbers live in one place.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

from . import _eapf

__all__ = [
    "FieldParams",
    "GoalFactor",
    "Escape",
    "SampledEscape",
    "SelfCollision",
    "FirstOrder",
    "PlannerConfig",
    "TrajectoryLimits",
    "OptimiserOptions",
    "PlantConfig",
]


def _plain(d: Dict[str, Any]) -> Dict[str, Any]:
    return {k: (_plain(v) if isinstance(v, dict) else v) for k, v in d.items()}


@dataclass
class FieldParams:
    """Gains, influence bounds and safeguards of the fields (``eapf_core::field``)."""

    k_a: float  #: attractive gain (paper Table I: 5)
    k_r: float  #: repulsive gain, N·m² (paper Table I: 10; project default 0.02)
    rho_o: float  #: influence distance ρ_o, m (paper Table I: 0.4)
    gamma: float  #: velocity scaling γ (paper Table I: 0.8; 0 = classic APF)
    mu_max: float  #: largest velocity influence bound μ_max, m/s
    speed_floor: float  #: floor on the relative speed v_o, m/s
    inertia_cap: float  #: cap on the velocity-term inertia c_o per pair, kg
    switch_width: float  #: fraction of μ_o over which c_o fades out
    min_distance: float  #: floor on r_o in the repulsive force, m
    force_cap: float  #: cap on the repulsive force per pair, N


@dataclass
class GoalFactor:
    """Ge & Cui goal-distance factor on the repulsive potential."""

    enabled: bool
    exponent: float  #: n (> 0)
    scale: float  #: ρ_g0, rad (joint goal) or m (Cartesian goal)
    saturating: bool  #: ρ^n/(ρ^n + ρ_g0^n) if True, else (ρ/ρ_g0)^n


@dataclass
class SampledEscape:
    """The sampled escape (``eapf_core::planner::SampledEscape``, docs/reach.md): a
    bounded bidirectional tree over certified segments gives the sub-goals."""

    enabled: bool  #: False: the random-walk escape (sub-goal in a random direction)
    clearance: float  #: clearance every certified segment keeps, m
    extension: float  #: longest tree extension, rad
    iterations: int  #: samples per search
    acceleration: float  #: along a followed segment, rad/s² (largest joint)
    walk_budget: int  #: steps one escape may follow sampled sub-goals


@dataclass
class Escape:
    """Escape from local minima: stall detection, the random walk and the sampled
    search."""

    enabled: bool
    stall_speed: float  #: rad/s
    stall_steps: int
    stall_progress: float  #: rad (or m)
    walk_distance: float  #: rad
    walk_growth: float  #: ≥ 1
    walk_steps: int
    max_escapes: int
    seed: int  #: seed of the deterministic escape directions
    sampling: SampledEscape


@dataclass
class SelfCollision:
    """Repulsion between the arm's own capsules (``eapf_core::planner::SelfCollisionField``)."""

    enabled: bool
    influence: float  #: influence distance, m


@dataclass
class FirstOrder:
    """The first-order scheme (``eapf_core::planner::FirstOrder``; docs/e-apf.md §1.2):
    the field commands the joint velocity instead of accelerating a virtual mass."""

    command: str  #: "velocity" (v = F/m) or "normalised_step" (η rad per tick)
    step: Optional[float]  #: η, rad per tick ("normalised_step" only)
    braking: Optional[float]  #: braking distance ρ_b, rad or m ("normalised_step" only)
    attraction: str  #: "joint" or "end_effector"
    attractive_velocity_term: bool
    repulsive_velocity_term: bool
    difference: str  #: "per_tick" or "per_second"


@dataclass
class PlannerConfig:
    """Everything the planner needs besides the model, capsules and obstacles
    (``eapf_core::planner::PlannerConfig``). Build one from a preset:
    ``PlannerConfig.preset("eapf", model)`` (or ``.eapf(model)``, ``.apf``,
    ``.paper_eapf``, ``.paper_apf``), then change fields."""

    field: FieldParams
    velocity_sign: str  #: "paper_literal" (the paper's printed sign) or "inertia"
    goal_factor: GoalFactor
    escape: Escape
    self_collision: SelfCollision
    first_order: Optional[FirstOrder]  #: None: the second-order scheme (the default)
    virtual_mass: float  #: m_v
    damping_ratio: float  #: ζ
    dt: float  #: planner step, s of virtual time
    velocity_limit: List[float]  #: per joint, rad/s
    goal_tolerance: float  #: rad (‖q − q_g‖∞)
    ee_tolerance: float  #: m (Cartesian goal)
    settle_speed: float  #: rad/s
    collision_margin: float  #: m
    max_steps: int  #: step budget of plan()

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "PlannerConfig":
        d = dict(d)
        d.pop("preset", None)
        escape = dict(d.pop("escape"))
        escape["sampling"] = SampledEscape(**escape["sampling"])
        first_order = d.pop("first_order")
        return cls(
            field=FieldParams(**d.pop("field")),
            goal_factor=GoalFactor(**d.pop("goal_factor")),
            escape=Escape(**escape),
            self_collision=SelfCollision(**d.pop("self_collision")),
            first_order=None if first_order is None else FirstOrder(**first_order),
            velocity_limit=list(d.pop("velocity_limit")),
            **d,
        )

    @classmethod
    def preset(cls, name: str, model: "_eapf.Model") -> "PlannerConfig":
        """One of ``eapf.PLANNER_PRESETS``: "eapf" (project default), "apf",
        "paper_eapf", "paper_apf" (the paper's printed Table I gains)."""
        return cls.from_dict(_eapf.planner_preset(name, model))

    @classmethod
    def eapf(cls, model: "_eapf.Model") -> "PlannerConfig":
        """The project's default E-APF (docs/e-apf.md)."""
        return cls.preset("eapf", model)

    @classmethod
    def apf(cls, model: "_eapf.Model") -> "PlannerConfig":
        """Classic APF (γ = 0), project gains, no goal factor, no escape."""
        return cls.preset("apf", model)

    @classmethod
    def paper_eapf(cls, model: "_eapf.Model") -> "PlannerConfig":
        """The default E-APF with the paper's printed gains (k_r = 10)."""
        return cls.preset("paper_eapf", model)

    @classmethod
    def paper_apf(cls, model: "_eapf.Model") -> "PlannerConfig":
        """Classic APF with the paper's printed gains."""
        return cls.preset("paper_apf", model)

    def with_paper_velocity_sign(self) -> "PlannerConfig":
        """The paper's printed sign with m_v = 1 + γk_a (as the core's method)."""
        return dataclasses.replace(self, velocity_sign="paper_literal",
                                   virtual_mass=1.0 + self.field.gamma * self.field.k_a)

    def with_inertia_velocity_sign(self) -> "PlannerConfig":
        """The consistent (inertia-adding) sign with m_v = 1."""
        return dataclasses.replace(self, velocity_sign="inertia", virtual_mass=1.0)

    def to_dict(self) -> Dict[str, Any]:
        return _plain(dataclasses.asdict(self))

    def validated(self, model: "_eapf.Model") -> "PlannerConfig":
        """Checks every parameter in the core (raises the typed errors)."""
        return PlannerConfig.from_dict(_eapf.planner_config(self.to_dict(), model))


@dataclass
class TrajectoryLimits:
    """Limits the optimised trajectory respects everywhere (``eapf_trajopt::Limits``)."""

    velocity: List[float]  #: |q̇| bound per joint, rad/s
    acceleration: List[float]  #: |q̈| bound per joint, rad/s²
    lower: Optional[List[float]] = None  #: position bounds, rad (±inf allowed)
    upper: Optional[List[float]] = None

    @classmethod
    def preset(cls, name: str) -> "TrajectoryLimits":
        """"paper" (±10 rad/s, ±50 rad/s²) or "gen3" (Kinova's velocity and position
        limits, 50 rad/s²)."""
        return cls(**_eapf.trajectory_limits_preset(name))

    def to_dict(self) -> Dict[str, Any]:
        return {k: v for k, v in dataclasses.asdict(self).items() if v is not None}


@dataclass
class OptimiserOptions:
    """Optimiser settings (``eapf_trajopt::Options``; defaults from the core)."""

    lambda_: float = field(default_factory=lambda: _eapf.optimiser_defaults()["lambda"])
    waypoints: int = field(default_factory=lambda: _eapf.optimiser_defaults()["waypoints"])
    max_waypoints: int = field(default_factory=lambda: _eapf.optimiser_defaults()["max_waypoints"])
    extra_control_points: Optional[int] = None
    corridor_half_width: Optional[float] = None  #: None: through every waypoint
    clearance_margin: float = field(
        default_factory=lambda: _eapf.optimiser_defaults()["clearance_margin"])
    check_resolution: float = field(
        default_factory=lambda: _eapf.optimiser_defaults()["check_resolution"])
    max_repairs: int = field(default_factory=lambda: _eapf.optimiser_defaults()["max_repairs"])
    time_tolerance: float = field(
        default_factory=lambda: _eapf.optimiser_defaults()["time_tolerance"])

    def to_dict(self) -> Dict[str, Any]:
        d = dataclasses.asdict(self)
        d["lambda"] = d.pop("lambda_")
        return d


@dataclass
class PlantConfig:
    """Plant settings (``eapf_core::plant::PlantConfig``): model mismatch."""

    max_step: float = 1e-3  #: largest internal RK4 step, s (core default)
    payload_mass: float = 0.0  #: kg at the end effector
    payload_com: List[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  #: m, ee frame
    #: kg·m² about the payload's centre of mass, ee axes (3×3; zero: a point mass)
    payload_inertia: List[List[float]] = field(default_factory=lambda: [[0.0] * 3 for _ in range(3)])
    viscous_friction: Any = 0.0  #: N·m·s/rad, a float or one per joint
    coulomb_friction: Any = 0.0  #: N·m, a float or one per joint
    coulomb_velocity: float = 0.01  #: tanh smoothing speed, rad/s (core default)

    def to_dict(self) -> Dict[str, Any]:
        return dataclasses.asdict(self)
