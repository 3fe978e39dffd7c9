"""Parameter sweeps of the planner and the closed loop on Dask: ``python -m eapf.sweep``.

A sweep is a grid (every combination of the values given per parameter) × planner
variants × scenes (the paper's and seeded random ones, as ``plan_benchmark`` draws them).
Each combination is a *task* with a stable id (a hash of its definition); the result of a
task depends on nothing but that definition, so a sweep is deterministic and its rows are
the same on one core, on a local cluster or on many machines (only the wall-time columns
``TIMING_COLUMNS`` differ).

Task types:

- ``plan``: one benchmark run of the planner (:func:`eapf.evaluate_plan`): success,
  collisions, stalls, clearance, path length, steps, escapes.
- ``closed-loop``: plan → optimise → computed torque on the simulated Gen3, natively
  (:func:`eapf.closed_loop`) or through the ``Gen3ClosedLoop`` FMU with fmpy
  (``--backend fmu``, :mod:`eapf.fmu`).

Where it runs: an embedded ``dask.distributed.LocalCluster`` with ``--workers`` worker
processes (default), an existing cluster with ``--scheduler tcp://HOST:8786``, or no Dask
at all with ``--serial``. Results land in ``--out DIR``: ``sweep.json`` (the definition),
``parts/*.parquet`` (results as they arrive), ``results.parquet`` (all rows, in task
order), ``summary.md`` / ``summary.csv`` (one row per variant × parameter combination) and
``*.png`` plots. An interrupted sweep run again with the same ``--out`` resumes: tasks
whose rows are in ``parts/`` are not run again.

Examples::

    python -m eapf.sweep plan --scenes 200 --seed 1 --out out/sweep-plan
    python -m eapf.sweep plan --scenes 50 --variant "eapf (default)" \
        --grid field.k_r=0.01,0.02,0.05 --grid field.gamma=0,0.4,0.8 --out out/kr-gamma
    python -m eapf.sweep closed-loop --scenes 10 --grid lambda=100,1000 \
        --grid payload_mass=0,0.1 --out out/cl
    python -m eapf.sweep closed-loop --backend fmu --fmu build/fmus/Gen3ClosedLoop.fmu ...
    python -m eapf.sweep plan ... --scheduler tcp://10.0.0.5:8786
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import hashlib
import itertools
import json
import logging
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence

import numpy as np

import eapf

__all__ = ["SweepSpec", "Task", "tasks_of", "run_task", "run_chunk", "run_sweep", "summarise",
           "plot", "TIMING_COLUMNS", "main"]

#: Columns that hold wall times: the only ones that differ between two runs of a sweep.
TIMING_COLUMNS = ("compute_ms", "wall_ms", "cpu_ms")

#: Parameters of a closed-loop task that are not planner options, with their defaults:
#: λ (optimiser default, 100), the paper's E-APF gains (Section VI: K_p 49, K_d 11.2), no
#: payload or friction, the 1 ms control period and 1 s settling of ``closed_loop``.
CLOSED_LOOP_DEFAULTS = {"lambda": 100.0, "kp": 49.0, "kd": 11.2, "payload_mass": 0.0,
                        "viscous_friction": 0.0, "coulomb_friction": 0.0,
                        "control_period": 1e-3, "settle_time": 1.0}

FORMAT_VERSION = 1


@dataclass
class SweepSpec:
    """What a sweep runs. ``grid`` maps a parameter to its values: planner options by their
    path in :class:`eapf.PlannerConfig` (``"field.k_r"``, ``"goal_factor.enabled"``,
    ``"escape.seed"``, ``"dt"``, …) and, for closed loops, the keys of
    ``CLOSED_LOOP_DEFAULTS``. ``variants``: names of :func:`eapf.planner_variants` or of
    the presets (``eapf.PLANNER_PRESETS``)."""

    kind: str = "plan"  #: "plan" or "closed-loop"
    scenes: int = 20  #: random scenes (plus the paper's scene if include_paper)
    seed: int = 1  #: seed of the random scenes
    include_paper: bool = True
    jitter: float = 0.1  #: m, obstacle jitter of the random scenes
    moving_every: int = 10  #: every n-th random scene has a moving sphere (0: none)
    variants: List[str] = field(default_factory=lambda: ["eapf (default)"])
    grid: Dict[str, List[Any]] = field(default_factory=dict)
    backend: str = "native"  #: closed loop: "native" or "fmu"

    def validate(self) -> None:
        if self.kind not in ("plan", "closed-loop"):
            raise eapf.OutOfRangeError(f"kind: '{self.kind}' is not 'plan' or 'closed-loop'")
        if self.backend not in ("native", "fmu"):
            raise eapf.OutOfRangeError(f"backend: '{self.backend}' is not 'native' or 'fmu'")
        if self.backend == "fmu" and self.kind != "closed-loop":
            raise eapf.OutOfRangeError("the FMU backend runs closed loops only")
        if self.scenes < 0 or (self.scenes == 0 and not self.include_paper):
            raise eapf.OutOfRangeError("no scenes to run")
        known = {name for name, _, _ in eapf.planner_variants()} | set(eapf.PLANNER_PRESETS)
        for v in self.variants:
            if v not in known:
                raise eapf.OutOfRangeError(f"unknown variant '{v}' (known: {sorted(known)})")
        for key, values in self.grid.items():
            if not values:
                raise eapf.OutOfRangeError(f"grid parameter '{key}' has no values")
            if key in CLOSED_LOOP_DEFAULTS and self.kind != "closed-loop":
                raise eapf.OutOfRangeError(f"'{key}' is a closed-loop parameter")
        # Every planner option must be known to the core: validate one configuration per
        # grid point now, not in a worker an hour later.
        model = eapf.Model.gen3()
        for variant in self.variants:
            for params in self.grid_points():
                eapf.planner_config(planner_config(variant, params), model)

    def grid_points(self) -> List[Dict[str, Any]]:
        keys = sorted(self.grid)
        return [dict(zip(keys, combo)) for combo in itertools.product(*(self.grid[k] for k in keys))]

    def to_dict(self) -> Dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class Task:
    """One unit of a sweep: a scene (by its index in the sweep's scene list), a variant and
    one grid point. ``id`` is a stable hash of that definition."""

    id: str
    kind: str
    backend: str
    scene_index: int
    scene_name: str
    variant: str
    params: Dict[str, Any]


def _variant_configs() -> Dict[str, Dict[str, Any]]:
    configs = {name: config for name, _, config in eapf.planner_variants()}
    model = eapf.Model.gen3()
    for name in eapf.PLANNER_PRESETS:
        configs.setdefault(name, eapf.planner_preset(name, model))
    return configs


def _set_path(d: Dict[str, Any], path: str, value: Any) -> None:
    keys = path.split(".")
    for k in keys[:-1]:
        d = d.setdefault(k, {})
    d[keys[-1]] = value


def planner_config(variant: str, params: Dict[str, Any]) -> Dict[str, Any]:
    """The planner configuration (nested dict) of a variant with the grid point's planner
    options applied."""
    config = copy.deepcopy(_variant_configs()[variant])
    for key, value in params.items():
        if key not in CLOSED_LOOP_DEFAULTS:
            _set_path(config, key, value)
    return config


def scenes_of(spec: SweepSpec) -> List["eapf.Scene"]:
    """The sweep's scenes: the paper's (if included) then ``spec.scenes`` seeded random ones."""
    scenes = [eapf.paper_scene()] if spec.include_paper else []
    if spec.scenes:
        scenes += eapf.random_scenes(spec.scenes, seed=spec.seed, jitter=spec.jitter,
                                     moving_every=spec.moving_every)
    return scenes


def _task_id(definition: Dict[str, Any]) -> str:
    text = json.dumps(definition, sort_keys=True, default=float)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def tasks_of(spec: SweepSpec, scenes: Sequence["eapf.Scene"]) -> List[Task]:
    """Every task of the sweep, in a fixed order (variant, grid point, scene)."""
    out = []
    for variant in spec.variants:
        for params in spec.grid_points():
            for i, scene in enumerate(scenes):
                definition = {"v": FORMAT_VERSION, "kind": spec.kind, "backend": spec.backend,
                              "seed": spec.seed, "jitter": spec.jitter,
                              "moving_every": spec.moving_every, "scene": scene.name,
                              "variant": variant, "params": params}
                out.append(Task(_task_id(definition), spec.kind, spec.backend, i, scene.name,
                                variant, dict(params)))
    return out


def _row_head(task: Task) -> Dict[str, Any]:
    row: Dict[str, Any] = {"task": task.id, "kind": task.kind, "backend": task.backend,
                           "scene": task.scene_name, "scene_index": task.scene_index,
                           "variant": task.variant}
    for k, v in task.params.items():
        row[f"p.{k}"] = v
    return row


def run_task(task: Task, scene: "eapf.Scene", fmu: Optional[bytes] = None) -> Dict[str, Any]:
    """Runs one task and returns its row (a flat dict). Planner failures and refused
    input are results (``status``), not exceptions, so one bad grid point does not stop a
    sweep."""
    row = _row_head(task)
    start = time.perf_counter()
    cpu = time.thread_time()
    try:
        config = planner_config(task.variant, task.params)
        if task.kind == "plan":
            r = eapf.evaluate_plan(scene, config, keep_path=False)
            row.update({k: r[k] for k in ("success", "reached", "collided", "stalled",
                                          "within_limits", "final_joint_error",
                                          "final_ee_error", "path_length_joint",
                                          "path_length_ee", "min_clearance", "peak_speed",
                                          "steps", "escapes")})
            row["compute_ms"] = 1e3 * r["compute_time"]
            row["status"] = "ok"
        else:
            p = {**CLOSED_LOOP_DEFAULTS,
                 **{k: v for k, v in task.params.items() if k in CLOSED_LOOP_DEFAULTS}}
            if task.backend == "native":
                r = eapf.closed_loop(
                    scene, planner=config, options={"lambda": float(p["lambda"])},
                    controller=eapf.ComputedTorque(float(p["kp"]), float(p["kd"]), dof=7),
                    plant={"payload_mass": float(p["payload_mass"]),
                           "viscous_friction": float(p["viscous_friction"]),
                           "coulomb_friction": float(p["coulomb_friction"])},
                    control_period=float(p["control_period"]),
                    settle_time=float(p["settle_time"]))
                metrics = r["metrics"]
                metrics["planner_steps"] = r["planner"]["steps"]
            else:
                from . import fmu as fmu_loop

                if fmu is None:
                    raise eapf.InvalidStateError("the FMU backend needs the FMU")
                planner_keys = {k: v for k, v in task.params.items()
                                if k not in CLOSED_LOOP_DEFAULTS}
                base = _variant_configs()[task.variant]
                # The FMU starts from the project E-APF; carry the variant's values of the
                # options it exposes, then the grid's.
                flat = {"field.gamma": base["field"]["gamma"], "field.k_a": base["field"]["k_a"],
                        "field.k_r": base["field"]["k_r"],
                        "field.rho_o": base["field"]["rho_o"],
                        "goal_factor.enabled": base["goal_factor"]["enabled"],
                        "escape.enabled": base["escape"]["enabled"], **planner_keys}
                metrics = fmu_loop.closed_loop(
                    fmu, scene, planner=flat, kp=float(p["kp"]), kd=float(p["kd"]),
                    lambda_=float(p["lambda"]), payload_mass=float(p["payload_mass"]),
                    viscous_friction=float(p["viscous_friction"]),
                    coulomb_friction=float(p["coulomb_friction"]),
                    settle_time=float(p["settle_time"]),
                    control_period=float(p["control_period"]))
            for k in ("duration", "time_to_goal", "tracking_rms", "tracking_max", "peak_speed",
                      "peak_acceleration", "peak_torque", "min_clearance", "saturated_ticks",
                      "final_error"):
                row[k] = metrics[k]
            row["success"] = bool(not math.isnan(metrics["time_to_goal"])
                                  and metrics["min_clearance"] > 0)
            row["status"] = "ok"
    except eapf.PlanningFailedError as e:
        row["status"], row["error"], row["success"] = "planning_failed", str(e), False
    except eapf.EapfError as e:
        row["status"], row["error"], row["success"] = "error", f"{type(e).__name__}: {e}", False
    row["wall_ms"] = 1e3 * (time.perf_counter() - start)
    row["cpu_ms"] = 1e3 * (time.thread_time() - cpu)  # this thread's CPU time
    return row


def run_chunk(tasks: List[Task], scenes: List["eapf.Scene"],
              fmu: Optional[bytes] = None) -> List[Dict[str, Any]]:
    """Runs a chunk of tasks (one Dask task) and returns their rows."""
    return [run_task(t, s, fmu) for t, s in zip(tasks, scenes)]


# ---------------------------------------------------------------- storage


def _frame(rows: List[Dict[str, Any]]):
    import pandas as pd

    return pd.DataFrame(rows)


def _write_part(parts: Path, rows: List[Dict[str, Any]]) -> None:
    if not rows:
        return
    parts.mkdir(parents=True, exist_ok=True)
    name = hashlib.sha256("".join(r["task"] for r in rows).encode()).hexdigest()[:16]
    tmp = parts / f".part-{name}.tmp"
    _frame(rows).to_parquet(tmp, index=False)
    os.replace(tmp, parts / f"part-{name}.parquet")  # atomic: a part is whole or absent


def read_parts(out: Path):
    """Every row stored under ``out/parts`` (one per task; duplicates dropped)."""
    import pandas as pd

    files = sorted((out / "parts").glob("part-*.parquet"))
    if not files:
        return pd.DataFrame()
    df = pd.concat([pd.read_parquet(f) for f in files], ignore_index=True)
    return df.drop_duplicates("task", keep="first")


def _check_spec(out: Path, spec: SweepSpec) -> None:
    f = out / "sweep.json"
    stored = {"format": FORMAT_VERSION, "spec": spec.to_dict()}
    if f.exists():
        old = json.loads(f.read_text())
        if old != json.loads(json.dumps(stored)):
            raise eapf.InvalidStateError(
                f"{f} holds another sweep; use another --out or delete it (stored: {old['spec']})")
    else:
        out.mkdir(parents=True, exist_ok=True)
        f.write_text(json.dumps(stored, indent=2))


# ---------------------------------------------------------------- running


def _chunks(seq: List[Any], size: int) -> List[List[Any]]:
    return [seq[i:i + size] for i in range(0, len(seq), size)]


def _progress(total: int, initial: int, enabled: bool, desc: str):
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, disable=None if enabled else True, desc=desc,
                unit="task", dynamic_ncols=True)


def run_sweep(spec: SweepSpec, out: Path, *, scheduler: Optional[str] = None,
              workers: int = 2, threads_per_worker: int = 1, chunk: Optional[int] = None,
              serial: bool = False, fmu_path: Optional[Path] = None, progress: bool = True,
              flush_seconds: float = 5.0, limit: Optional[int] = None):
    """Runs (or resumes) ``spec`` into ``out`` and returns all rows (pandas DataFrame, in
    task order). ``limit`` stops after that many new tasks (used to test resuming)."""
    spec.validate()
    out = Path(out)
    _check_spec(out, spec)
    scenes = scenes_of(spec)
    tasks = tasks_of(spec, scenes)
    done = read_parts(out)
    done_ids = set(done["task"]) if len(done) else set()
    pending = [t for t in tasks if t.id not in done_ids]
    if limit is not None:
        pending = pending[:limit]
    fmu = Path(fmu_path).read_bytes() if spec.backend == "fmu" else None
    if spec.backend == "fmu" and fmu is None:
        raise eapf.InvalidStateError("--backend fmu needs --fmu PATH")
    if chunk is None:
        chunk = 20 if spec.kind == "plan" else 1
    bar = _progress(len(tasks), len(tasks) - len([t for t in tasks if t.id not in done_ids]),
                    progress, f"{spec.kind} sweep")
    buffer: List[Dict[str, Any]] = []
    last_flush = time.monotonic()

    def take(rows: List[Dict[str, Any]]) -> None:
        nonlocal last_flush
        buffer.extend(rows)
        bar.update(len(rows))
        if time.monotonic() - last_flush >= flush_seconds:
            _write_part(out / "parts", buffer)
            buffer.clear()
            last_flush = time.monotonic()

    try:
        if serial:
            for c in _chunks(pending, chunk):
                take(run_chunk(c, [scenes[t.scene_index] for t in c], fmu))
        elif pending:
            from dask.distributed import Client, LocalCluster, as_completed

            cluster = None
            if scheduler:
                client = Client(scheduler)
            else:
                # Worker processes (the GIL is released in the Rust calls anyway);
                # shutdown chatter of the embedded cluster silenced (task errors still
                # reach this process).
                logging.getLogger("distributed").setLevel(logging.ERROR)
                cluster = LocalCluster(n_workers=workers, threads_per_worker=threads_per_worker,
                                       processes=True, dashboard_address=":0",
                                       silence_logs=logging.CRITICAL)
                client = Client(cluster)
            try:
                shared_fmu = client.scatter(fmu, broadcast=True) if fmu is not None else None
                futures = []
                for c in _chunks(pending, chunk):
                    key = "eapf-" + hashlib.sha256("".join(t.id for t in c).encode()).hexdigest()[:24]
                    futures.append(client.submit(run_chunk, c, [scenes[t.scene_index] for t in c],
                                                 shared_fmu, key=key, pure=False))
                for _, rows in as_completed(futures, with_results=True):
                    take(rows)
            finally:
                client.close()
                if cluster is not None:
                    cluster.close()
    finally:
        _write_part(out / "parts", buffer)  # what finished is kept, even when interrupted
        buffer.clear()
        bar.close()
    df = read_parts(out)
    order = {t.id: i for i, t in enumerate(tasks)}
    df = df[df["task"].isin(order)].copy()
    df["_order"] = df["task"].map(order)
    df = df.sort_values("_order").drop(columns="_order").reset_index(drop=True)
    df.attrs["ran"] = len(pending)  # tasks run by this call (the rest were resumed)
    if len(df) == len(tasks):
        df.to_parquet(out / "results.parquet", index=False)
        summary = summarise(df)
        summary.to_csv(out / "summary.csv", index=False)
        (out / "summary.md").write_text(markdown(summary, spec))
        plot(df, summary, out)
    return df


# ---------------------------------------------------------------- summary and plots


def _group_columns(df) -> List[str]:
    return ["variant"] + sorted(c for c in df.columns if c.startswith("p."))


def summarise(df):
    """One row per variant × grid point: counts, rates and percentiles."""
    import pandas as pd

    keys = _group_columns(df)
    rows = []
    for group, g in df.groupby(keys, dropna=False, sort=False):
        group = group if isinstance(group, tuple) else (group,)
        r: Dict[str, Any] = dict(zip(keys, group))
        r["tasks"] = len(g)
        r["success_rate"] = float(g["success"].mean())
        r["errors"] = int((g["status"] != "ok").sum())
        pct = lambda col, p: float(np.nanpercentile(g[col].astype(float), p)) if col in g and g[col].notna().any() else float("nan")  # noqa: E731
        if (g["kind"] == "plan").all():
            r["stalled_rate"] = float(g["stalled"].mean())
            r["collided_rate"] = float(g["collided"].mean())
            r["clearance_p5"] = pct("min_clearance", 5)
            r["clearance_p50"] = pct("min_clearance", 50)
            r["steps_p50"] = pct("steps", 50)
            r["compute_ms_p50"] = pct("compute_ms", 50)
        else:
            r["duration_p50"] = pct("duration", 50)
            r["time_to_goal_p50"] = pct("time_to_goal", 50)
            r["tracking_rms_p50"] = pct("tracking_rms", 50)
            r["tracking_max_max"] = pct("tracking_max", 100)
            r["peak_torque_max"] = pct("peak_torque", 100)
            r["clearance_min"] = pct("min_clearance", 0)
            r["final_error_p50"] = pct("final_error", 50)
            r["wall_ms_p50"] = pct("wall_ms", 50)
        rows.append(r)
    return pd.DataFrame(rows)


def markdown(summary, spec: Optional[SweepSpec] = None) -> str:
    """The summary as a Markdown table."""
    cols = list(summary.columns)

    def cell(v):
        if isinstance(v, float):
            return "nan" if math.isnan(v) else f"{v:.4g}"
        return str(v)

    head = ""
    if spec is not None:
        head = (f"# {spec.kind} sweep: {len(summary)} combinations, scenes: "
                f"{'paper + ' if spec.include_paper else ''}{spec.scenes} random (seed "
                f"{spec.seed}), backend {spec.backend}\n\n")
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in summary.itertuples(index=False)]
    return head + "\n".join(lines) + "\n"


def plot(df, summary, out: Path) -> List[Path]:
    """Plots into ``out``: the success rate per combination, the clearance distribution
    per combination and, per grid parameter with several values, the key metrics against
    it (one line per variant)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = _group_columns(df)
    label = summary[keys].astype(str).agg(" ".join, axis=1)
    files = []
    fig, ax = plt.subplots(figsize=(max(6, 0.5 * len(summary) + 3), 4))
    ax.bar(range(len(summary)), summary["success_rate"])
    ax.set_xticks(range(len(summary)), label, rotation=60, ha="right", fontsize=7)
    ax.set_ylabel("success rate")
    ax.set_ylim(0, 1)
    fig.tight_layout()
    files.append(out / "success.png")
    fig.savefig(files[-1], dpi=120)
    plt.close(fig)
    if "min_clearance" not in df:
        return files  # every task failed: nothing more to draw
    fig, ax = plt.subplots(figsize=(max(6, 0.5 * len(summary) + 3), 4))
    groups = [g["min_clearance"].dropna().to_numpy() for _, g in df.groupby(keys, sort=False)]
    ax.boxplot(groups)
    ax.set_xticks(range(1, len(groups) + 1), label, rotation=60, ha="right", fontsize=7)
    ax.set_ylabel("min clearance (m)")
    fig.tight_layout()
    files.append(out / "clearance.png")
    fig.savefig(files[-1], dpi=120)
    plt.close(fig)
    metric = "compute_ms_p50" if "compute_ms_p50" in summary else "tracking_rms_p50"
    for p in [c for c in keys if c.startswith("p.") and summary[c].nunique() > 1]:
        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        for variant, g in summary.groupby("variant", sort=False):
            g = g.groupby(p, sort=True)[["success_rate", metric]].mean()
            axes[0].plot(g.index.astype(float), g["success_rate"], "o-", label=variant)
            axes[1].plot(g.index.astype(float), g[metric], "o-", label=variant)
        axes[0].set_ylabel("success rate")
        axes[1].set_ylabel(metric)
        for a in axes:
            a.set_xlabel(p[2:])
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        files.append(out / f"vs_{p[2:].replace('.', '_')}.png")
        fig.savefig(files[-1], dpi=120)
        plt.close(fig)
    return files


# ---------------------------------------------------------------- command line


def _value(text: str) -> Any:
    low = text.lower()
    if low in ("true", "false"):
        return low == "true"
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def parse_grid(items: Iterable[str]) -> Dict[str, List[Any]]:
    """``["field.k_r=0.01,0.02", "lambda=100"]`` → ``{"field.k_r": [0.01, 0.02], …}``."""
    grid: Dict[str, List[Any]] = {}
    for item in items:
        if "=" not in item:
            raise eapf.OutOfRangeError(f"--grid '{item}': expected NAME=V1,V2,...")
        key, values = item.split("=", 1)
        grid[key.strip()] = [_value(v.strip()) for v in values.split(",") if v.strip()]
    return grid


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m eapf.sweep", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("kind", choices=["plan", "closed-loop"])
    ap.add_argument("--out", type=Path, required=True, help="results folder (resumed if present)")
    ap.add_argument("--scenes", type=int, default=20, help="random scenes (default 20)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the random scenes (default 1)")
    ap.add_argument("--no-paper", action="store_true", help="leave out the paper's scene")
    ap.add_argument("--jitter", type=float, default=0.1)
    ap.add_argument("--moving-every", type=int, default=10)
    ap.add_argument("--variant", action="append", default=None,
                    help="planner variant or preset (repeatable; 'all' for every variant; "
                         "default: 'eapf (default)')")
    ap.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2,...",
                    help="parameter values (repeatable): planner options by path "
                         "(field.k_r, goal_factor.enabled, escape.seed, dt, ...) and, for "
                         f"closed loops, {', '.join(CLOSED_LOOP_DEFAULTS)}")
    ap.add_argument("--backend", choices=["native", "fmu"], default="native")
    ap.add_argument("--fmu", type=Path, default=Path("build/fmus/Gen3ClosedLoop.fmu"),
                    help="the closed-loop FMU for --backend fmu")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler, e.g. "
                                        "tcp://HOST:8786 (default: an embedded LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--threads-per-worker", type=int, default=1)
    ap.add_argument("--chunk", type=int, help="tasks per Dask task (default 20 plan, 1 closed loop)")
    ap.add_argument("--serial", action="store_true", help="run in this process, no Dask")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--flush-seconds", type=float, default=5.0,
                    help="write finished rows to parts/ at least this often (default 5 s)")
    args = ap.parse_args(argv)
    variants = args.variant or ["eapf (default)"]
    if variants == ["all"]:
        variants = [name for name, _, _ in eapf.planner_variants()]
    spec = SweepSpec(kind=args.kind, scenes=args.scenes, seed=args.seed,
                     include_paper=not args.no_paper, jitter=args.jitter,
                     moving_every=args.moving_every, variants=variants,
                     grid=parse_grid(args.grid), backend=args.backend)
    try:
        df = run_sweep(spec, args.out, scheduler=args.scheduler, workers=args.workers,
                       threads_per_worker=args.threads_per_worker, chunk=args.chunk,
                       serial=args.serial, fmu_path=args.fmu, progress=not args.no_progress,
                       flush_seconds=args.flush_seconds)
    except KeyboardInterrupt:
        print(f"\ninterrupted: finished tasks are kept in {args.out / 'parts'}; run the same "
              "command again to resume", file=sys.stderr)
        return 130
    except eapf.EapfError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print((args.out / "summary.md").read_text())
    print(f"{len(df)} rows: {args.out / 'results.parquet'}")
    return 0


if __name__ == "__main__":
    # Run from the importable module, not from __main__: the functions and tasks sent to
    # Dask workers must pickle as eapf.sweep.*, which every worker can import.
    from eapf.sweep import main as _main

    sys.exit(_main())
