"""Closed loops through the project's FMI 2.0 co-simulation FMU ``Gen3ClosedLoop``
(planner + optimiser + computed torque + plant in one FMU) with fmpy, returning the same
metrics as :func:`eapf.closed_loop`.

The FMU is built by ``scripts/build_fmus.sh`` (``build/fmus/Gen3ClosedLoop.fmu``). Its
planner takes the project's E-APF preset and overrides ``gamma``, ``k_a``, ``k_r``,
``rho_o``, ``goal_factor`` and ``escape`` (``fmu/README.md``); other planner options cannot
be set through it and are refused here. Obstacles go into its five slots (any shape, any
orientation; slot 5 holds the mounting table by default, cleared here like every slot the
scene does not fill).
"""

from __future__ import annotations

import hashlib
import math
import os
import tempfile
from pathlib import Path
from typing import Any, Dict, Optional

import numpy as np

from .errors import InvalidStateError, OutOfRangeError, PlanningFailedError

DOF = 7
SLOTS = 5
#: Planner options the FMU exposes, by their FMU parameter name.
PLANNER_PARAMETERS = {"field.gamma": "gamma", "field.k_a": "k_a", "field.k_r": "k_r",
                      "field.rho_o": "rho_o", "goal_factor.enabled": "goal_factor",
                      "escape.enabled": "escape"}

_EXTRACTED: Dict[str, str] = {}


def extracted(fmu: bytes) -> str:
    """Unzips the FMU (its bytes) once per process into a temporary folder keyed by its
    SHA-256, and returns that folder (workers of a Dask cluster each do this once)."""
    from fmpy import extract

    key = hashlib.sha256(fmu).hexdigest()
    if key not in _EXTRACTED:
        root = Path(tempfile.gettempdir()) / f"eapf-fmu-{key[:16]}-{os.getpid()}"
        root.mkdir(parents=True, exist_ok=True)
        archive = root / "model.fmu"
        archive.write_bytes(fmu)
        _EXTRACTED[key] = extract(str(archive), str(root / "unzipped"))
    return _EXTRACTED[key]


def _names(prefix: str, n: int = DOF):
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


def _rpy_of_axis(axis) -> list:
    """URDF roll, pitch, yaw (yaw 0) of a rotation whose z axis is the unit ``axis``:
    Rz(0) Ry(p) Rx(r) ẑ = (cos r sin p, −sin r, cos r cos p)."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    return [float(np.arcsin(np.clip(-a[1], -1.0, 1.0))), float(np.arctan2(a[0], a[2])), 0.0]


def _rpy_of_rotation(r) -> list:
    """URDF roll, pitch, yaw of a rotation matrix (R = Rz(yaw) Ry(pitch) Rx(roll))."""
    r = np.asarray(r, float)
    return [float(np.arctan2(r[2, 1], r[2, 2])), float(np.arcsin(np.clip(-r[2, 0], -1.0, 1.0))),
            float(np.arctan2(r[1, 0], r[0, 0]))]


def scene_parameters(scene) -> Dict[str, Any]:
    """q0, q_goal and the obstacle slots of ``scene`` as FMU parameter values (slots:
    ``kind``, ``radius``, ``half_length``, ``half_extents``, ``position0``,
    ``orientation0`` (URDF rpy; the shape's z axis is a cylinder's or capsule's axis),
    ``velocity0``; fmu/README.md)."""
    p: Dict[str, Any] = {}
    p.update(dict(zip(_names("q0"), map(float, scene.start))))
    p.update(dict(zip(_names("q_goal"), map(float, scene.goal))))
    obstacles = scene.obstacles
    if len(obstacles) > SLOTS:
        raise OutOfRangeError(f"the FMU holds {SLOTS} obstacles, the scene has {len(obstacles)}")
    for k in range(1, SLOTS + 1):
        p[f"obstacle{k}_kind"] = 0
    for k, o in enumerate(obstacles, start=1):
        d = o.to_dict()
        radius, half_length, half_extents, rpy = 0.0, 0.0, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
        if d["kind"] == "sphere":
            kind, pos, radius = 1, d["centre"], d["radius"]
        elif d["kind"] == "cylinder":
            kind, pos, radius, half_length = 2, d["centre"], d["radius"], d["half_height"]
            rpy = _rpy_of_axis(d["axis"])
        elif d["kind"] == "box":
            kind, pos, half_extents = 3, d["centre"], d["half_extents"]
            rpy = _rpy_of_rotation(d["rotation"])
        elif d["kind"] == "half_space":
            kind, pos = 5, d["point"]
            rpy = _rpy_of_axis(d["normal"])
        else:
            a, b = np.array(d["a"]), np.array(d["b"])
            kind, pos, radius = 4, list((a + b) / 2), d["radius"]
            half_length = float(np.linalg.norm(b - a) / 2)
            if half_length > 0:
                rpy = _rpy_of_axis(b - a)
        p[f"obstacle{k}_kind"] = kind
        # Only the dimensions the kind uses (the others keep their start values: the FMU
        # refuses dimensions below 1 mm).
        if kind in (1, 2, 4):
            p[f"obstacle{k}_radius"] = float(radius)
        if kind in (2, 4):
            p[f"obstacle{k}_half_length"] = float(half_length)
        if kind == 3:
            p.update(dict(zip(_names(f"obstacle{k}_half_extents", 3), map(float, half_extents))))
        p.update(dict(zip(_names(f"obstacle{k}_position0", 3), map(float, pos))))
        p.update(dict(zip(_names(f"obstacle{k}_orientation0", 3), rpy)))
        p.update(dict(zip(_names(f"obstacle{k}_velocity0", 3), map(float, d["velocity"]))))
        p[f"obstacle{k}_exempt_capsules"] = int(d.get("exempt_capsules", 0))
    return p


def closed_loop(fmu: bytes, scene, *, planner: Optional[Dict[str, Any]] = None,
                kp: float = 49.0, kd: float = 11.2, lambda_: float = 100.0,
                payload_mass: float = 0.0, viscous_friction: float = 0.0,
                coulomb_friction: float = 0.0, settle_time: float = 1.0,
                control_period: float = 1e-3, goal_tolerance: float = 0.01) -> Dict[str, Any]:
    """Runs the closed-loop FMU on ``scene`` for T_f + ``settle_time`` at
    ``control_period`` and returns the metrics of :func:`eapf.closed_loop` (``duration``,
    ``time_to_goal``, ``tracking_rms``, ``tracking_max``, ``peak_speed``,
    ``peak_acceleration``, ``peak_torque``, ``min_clearance``, ``saturated_ticks``,
    ``final_error``). ``planner``: flat overrides of the keys in ``PLANNER_PARAMETERS``.
    The default gains are the paper's E-APF gains (K_p 49, K_d 11.2, Section VI) and
    λ = 100 the optimiser's default, as the FMU's start values."""
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave

    unzipped = extracted(fmu)
    md = read_model_description(unzipped)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    types = {v.name: v.type for v in md.modelVariables}
    params = scene_parameters(scene)
    for key, value in (planner or {}).items():
        if key not in PLANNER_PARAMETERS:
            raise OutOfRangeError(f"planner option '{key}' cannot be set through the FMU "
                                  f"(it takes {', '.join(PLANNER_PARAMETERS)})")
        params[PLANNER_PARAMETERS[key]] = value
    params.update({"kp": kp, "kd": kd, "lambda": lambda_, "payload_mass": payload_mass,
                   "control_period": control_period})
    params.update(dict(zip(_names("viscous_friction"), [float(viscous_friction)] * DOF)))
    params.update(dict(zip(_names("coulomb_friction"), [float(coulomb_friction)] * DOF)))
    fmu2 = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                     modelIdentifier=md.coSimulation.modelIdentifier, instanceName="sweep")
    fmu2.instantiate(loggingOn=False)
    try:
        groups: Dict[str, tuple] = {"Real": ([], []), "Integer": ([], []), "Boolean": ([], [])}
        for name, value in params.items():
            refs, vals = groups[types[name]]
            refs.append(vr[name])
            vals.append(value)
        fmu2.setReal(*groups["Real"])
        fmu2.setInteger(groups["Integer"][0], [int(x) for x in groups["Integer"][1]])
        fmu2.setBoolean(groups["Boolean"][0], [bool(x) for x in groups["Boolean"][1]])
        fmu2.setupExperiment(startTime=0.0)
        fmu2.enterInitializationMode()
        try:
            fmu2.exitInitializationMode()  # plans and optimises here
        except Exception as e:  # fmpy's FMICallException: fmi2Error for refused parameters
            raise InvalidStateError(f"the FMU refused the parameters at initialisation: {e}")
        status = fmu2.getInteger([vr["status"]])[0]
        if status in (3, 4):  # fmu/README.md: 3 stalled, 4 planning/optimisation failed
            raise PlanningFailedError(
                "the FMU's planner did not reach the goal: "
                + ("stalled in a local minimum" if status == 3 else "planning failed"))
        t_f = fmu2.getReal([vr["T_f"]])[0]
        outs = _names("q") + _names("qd") + _names("q_d") + _names("qdd_d") + _names("tau") + [
            "min_clearance", "goal_error"]
        refs = [vr[n] for n in outs]
        sat_ref = [vr["saturated"]]
        n = math.ceil((t_f + settle_time) / control_period)
        rows = np.empty((n + 1, len(refs)))
        saturated = 0
        for k in range(n + 1):
            rows[k] = fmu2.getReal(refs)
            saturated += fmu2.getInteger(sat_ref)[0] != 0
            if k < n:
                fmu2.doStep(k * control_period, control_period)
        fmu2.terminate()
    finally:
        fmu2.freeInstance()
    q, qd = rows[:, 0:7], rows[:, 7:14]
    q_d, qdd_d, tau = rows[:, 14:21], rows[:, 21:28], rows[:, 28:35]
    clearance, err = rows[:, 35], rows[:, 36]
    t = np.arange(n + 1) * control_period
    inside = err < goal_tolerance
    if inside[-1]:
        outside = np.nonzero(~inside)[0]
        time_to_goal = float(t[outside[-1] + 1]) if len(outside) else 0.0
    else:
        time_to_goal = float("nan")
    e = q_d - q
    return {
        "duration": float(t_f),
        "time_to_goal": time_to_goal,
        "tracking_rms": float(np.sqrt(np.mean(np.sum(e * e, axis=1)))),
        "tracking_max": float(np.max(np.abs(e))),
        "peak_speed": float(np.max(np.abs(qd))),
        "peak_acceleration": float(np.max(np.abs(qdd_d))),
        "peak_torque": float(np.max(np.abs(tau))),
        "min_clearance": float(np.min(clearance)),
        "saturated_ticks": int(saturated),
        "final_error": float(err[-1]),
    }
