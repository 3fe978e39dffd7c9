"""The project's FMUs and SSP run in two external co-simulation masters:
libcosim (Open Simulation Platform, pip `libcosimpy`) and Ecos (pip `ecospy`,
needs apt `libtbb12`). For the tests and scripts/run_paper_scenario.py.

Each runner steps a fixed 1 ms (or `h`) `n` times and returns a dict with
`t` (n + 1 times), `q`, `qd` (the plant's state at each t, rad, rad/s), `tau`
(the torque the plant holds as its input during the step from t, N.m) and
`wall` (s spent stepping). libcosim initialises inside its first step, so its
runs have NaN for q and qd at t = 0, and for the plant's tau at the last t.

Both masters use the step-then-exchange (Jacobi) order: every FMU steps, then
the outputs go to the connected inputs. The controller's tau read after its
step to t_k is computed from the plant's state at t_k-1, so the plant runs one
step behind the order the FMUs expect (eapf_pipeline::StepOrder,
fmu/README.md "Stepping order"). Gen3ClosedLoop has no connections: it gives
the expected order in any master.

    from cosim_masters import libcosim_two_fmus, ecos_ssp
    r = ecos_ssp(build / "ssp" / "Gen3Paper.ssp", "eapf", n=3000)
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

DOF = 7  # joints of the Kinova Gen3
H = 1e-3  # s, the paper's 1 ms control period
NS = 1_000_000_000  # libcosim's time unit is the nanosecond

PLANT, CONTROLLER, CLOSED_LOOP = "plant", "controller", "closed_loop"


def _names(prefix):
    return [f"{prefix}[{i}]" for i in range(1, DOF + 1)]


def _wiring():
    """(source instance, source variable, sink instance, sink variable)."""
    out = []
    for p in ("q", "qd"):
        out += [(PLANT, v, CONTROLLER, v) for v in _names(p)]
    out += [(CONTROLLER, v, PLANT, v) for v in _names("tau")]
    return out


def _result(t, q, qd, tau, wall):
    return {"t": np.asarray(t), "q": np.asarray(q), "qd": np.asarray(qd), "tau": np.asarray(tau), "wall": wall}


# ---------------------------------------------------------------- libcosim


def _lc():
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)  # the default traces every FMI call
    return CosimExecution, CosimObserver, CosimLocalSlave


def _lc_refs(execution, index):
    return {v.name.decode(): v.reference for v in execution.slave_variables(index)}


def _lc_set_parameters(execution, index, refs, params):
    for name, value in params.items():
        if isinstance(value, bool):
            ok = execution.boolean_initial_value(index, refs[name], value)
        elif isinstance(value, int):
            ok = execution.integer_initial_value(index, refs[name], value)
        else:
            ok = execution.real_initial_value(index, refs[name], float(value))
        if not ok:
            raise RuntimeError(f"libcosim refused the initial value {name} = {value}")


def _lc_run(execution, n, plant_index, plant_refs, tau_is_input=True):
    """Steps `execution` n times, reading the plant (or closed-loop FMU) after
    each step with a last-value observer. An input reads as the value held
    during the step just taken, so the plant's tau after step k is the torque
    of the step from t_k-1 (shifted here; the last row is NaN); the closed-loop
    FMU's tau output after step k is already the torque from t_k."""
    _, CosimObserver, _ = _lc()
    obs = CosimObserver.create_last_value()
    execution.add_observer(obs)
    q_r = [plant_refs[v] for v in _names("q")]
    qd_r = [plant_refs[v] for v in _names("qd")]
    tau_r = [plant_refs[v] for v in _names("tau")]
    t, Q, QD, TAU = [0.0], [None], [None], [[math.nan] * DOF]
    wall = 0.0
    for k in range(1, n + 1):
        a = time.perf_counter()
        if not execution.step(1):
            raise RuntimeError(f"libcosim step {k} failed: {execution.status()}")
        wall += time.perf_counter() - a
        t.append(k * H)
        Q.append(obs.last_real_values(plant_index, q_r))
        QD.append(obs.last_real_values(plant_index, qd_r))
        TAU.append(obs.last_real_values(plant_index, tau_r))
    Q[0], QD[0] = [math.nan] * DOF, [math.nan] * DOF
    if tau_is_input:
        TAU = TAU[1:] + [[math.nan] * DOF]
    return _result(t, Q, QD, TAU, wall)


def libcosim_two_fmus(plant_fmu, controller_fmu, controller_params, n, h=H):
    """Gen3Plant + Gen3Controller added one by one and connected (21 real
    connections) in a libcosim fixed-step execution."""
    CosimExecution, _, CosimLocalSlave = _lc()
    ex = CosimExecution.from_step_size(step_size=int(round(h * NS)))
    idx = {PLANT: ex.add_local_slave(CosimLocalSlave(str(plant_fmu), PLANT)),
           CONTROLLER: ex.add_local_slave(CosimLocalSlave(str(controller_fmu), CONTROLLER))}
    refs = {k: _lc_refs(ex, i) for k, i in idx.items()}
    for a, av, b, bv in _wiring():
        if ex.connect_real_variables(idx[a], refs[a][av], idx[b], refs[b][bv]) != 0:  # C status, 0 = success
            raise RuntimeError(f"libcosim refused the connection {a}.{av} -> {b}.{bv}")
    _lc_set_parameters(ex, idx[CONTROLLER], refs[CONTROLLER], controller_params or {})
    return _lc_run(ex, n, idx[PLANT], refs[PLANT])


def libcosim_closed_loop(closed_loop_fmu, params, n, h=H):
    """Gen3ClosedLoop alone in a libcosim execution; `tau` is its output (the
    torque it applies over the step from t)."""
    CosimExecution, _, CosimLocalSlave = _lc()
    ex = CosimExecution.from_step_size(step_size=int(round(h * NS)))
    i = ex.add_local_slave(CosimLocalSlave(str(closed_loop_fmu), CLOSED_LOOP))
    refs = _lc_refs(ex, i)
    _lc_set_parameters(ex, i, refs, params or {})
    return _lc_run(ex, n, i, refs, tau_is_input=False)


def libcosim_ssp(ssp, n):
    """The SSP archive in libcosim (its default parameter set: the first,
    `eapf`; step size from the SSP's OSP algorithm annotation)."""
    CosimExecution, _, _ = _lc()
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp))
    infos = {s.name.decode(): s.index for s in ex.slave_infos()}
    return _lc_run(ex, n, infos[PLANT], _lc_refs(ex, infos[PLANT]))


# ---------------------------------------------------------------- Ecos


def _ecos_run(sim, n, instance, parameter_set, state_instance=None):
    state_instance = state_instance or instance
    ids_q = [f"{state_instance}::{v}" for v in _names("q")]
    ids_qd = [f"{state_instance}::{v}" for v in _names("qd")]
    ids_tau = [f"{instance}::{v}" for v in _names("tau")]
    if not sim.init(parameter_set=parameter_set):
        from ecospy import EcosLib

        raise RuntimeError(f"Ecos init failed: {EcosLib.get_last_error()}")

    def read():
        return ([sim.get_real(i) for i in ids_q], [sim.get_real(i) for i in ids_qd],
                [sim.get_real(i) for i in ids_tau])

    t, Q, QD, TAU = [], [], [], []
    wall = 0.0
    for k in range(n + 1):
        q, qd, tau = read()
        t.append(k * H)
        Q.append(q)
        QD.append(qd)
        TAU.append(tau)
        if k < n:
            a = time.perf_counter()
            sim.step(1)
            wall += time.perf_counter() - a
    sim.terminate()
    return _result(t, Q, QD, TAU, wall)


def _ecos_params(instance, params):
    """Ecos takes a parameter's type from the Python type: bool, int (Integer)
    or float (Real)."""
    return {f"{instance}::{k}": v for k, v in (params or {}).items()}


def ecos_two_fmus(plant_fmu, controller_fmu, controller_params, n, h=H):
    """Gen3Plant + Gen3Controller added one by one and connected in an Ecos
    fixed-step simulation (the controller's parameters as a parameter set)."""
    from ecospy import EcosSimulation, EcosSimulationStructure

    with EcosSimulationStructure() as ss:
        ss.add_model(PLANT, str(plant_fmu))
        ss.add_model(CONTROLLER, str(controller_fmu))
        for a, av, b, bv in _wiring():
            ss.make_real_connection(f"{a}::{av}", f"{b}::{bv}")
        ss.add_parameter_set("run", _ecos_params(CONTROLLER, controller_params))
        with EcosSimulation(structure=ss, step_size=h) as sim:
            return _ecos_run(sim, n, PLANT, "run")


def ecos_closed_loop(closed_loop_fmu, params, n, h=H):
    """Gen3ClosedLoop alone in Ecos; `tau` is its output."""
    from ecospy import EcosSimulation, EcosSimulationStructure

    with EcosSimulationStructure() as ss:
        ss.add_model(CLOSED_LOOP, str(closed_loop_fmu))
        ss.add_parameter_set("run", _ecos_params(CLOSED_LOOP, params))
        with EcosSimulation(structure=ss, step_size=h) as sim:
            return _ecos_run(sim, n, CLOSED_LOOP, "run")


def ecos_ssp(ssp, parameter_set, n, h=H):
    """The SSP archive in Ecos with the named parameter set (`eapf`, `apf`)."""
    from ecospy import EcosSimulation

    with EcosSimulation(ssp_path=str(Path(ssp)), step_size=h) as sim:
        return _ecos_run(sim, n, PLANT, parameter_set)
