#!/usr/bin/env python3
"""Writes the SSP (System Structure and Parameterization 1.0) archive of the
paper's closed loop: the Gen3Plant and Gen3Controller FMUs (FMI 2.0
co-simulation), their connections and the paper's parameters.

    Gen3Paper.ssp
      SystemStructure.ssd        the system (below)
      resources/Gen3Plant.fmu    the FMUs, copied as built by scripts/build_fmus.sh
      resources/Gen3Controller.fmu

The system `Gen3ClosedLoop` has two components, `plant` and `controller`, and
21 connections: plant.q[i] -> controller.q[i], plant.qd[i] -> controller.qd[i]
and controller.tau[i] -> plant.tau[i] (i = 1..7, N.m, rad, rad/s). Every
parameter of both FMUs is bound explicitly, in one named parameter set per run
of scripts/run_paper_scenario.py:

    eapf   the paper's E-APF (the FMUs' start values: gamma 0.8, goal factor and
           escape on, K_p 49, K_d 11.2; the sources of every start value are in
           fmu/src/models/); the first set, so the default of libcosim
    apf    the classic APF + goal-distance factor (gamma 0, no escape, K_p 25,
           K_d 10: the paper's APF gains)

The default experiment is 0 .. the controller's stopTime with a fixed 1 ms step
(the paper's control period), also as the OSP annotation libcosim reads.

Stepping order: libcosim and Ecos (and any master that steps every FMU and
then exchanges values) give the plant, over [t_k, t_k+1], the torque the
controller output right after its own step to t_k, computed from the plant's
state at t_k-1: one step of measurement delay. The FMUs expect (and the
Rust-native loop and scripts/run_paper_scenario.py's fmpy master use) the
order read plant -> set controller -> read tau -> set plant -> step both; see
fmu/README.md "Stepping order".

    write_ssp.py --fmus build/fmus --out build/ssp/Gen3Paper.ssp
"""
import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

from run_paper_scenario import RUNS  # scripts/run_paper_scenario.py: the runs' parameters

DOF = 7  # joints of the Kinova Gen3
SSD_NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
STEP = 1e-3  # s: the paper's 1 ms control period
COMPONENTS = {"plant": "Gen3Plant", "controller": "Gen3Controller"}
# Parameter sets in this order: the first is libcosim's default.
PARAMETER_SETS = ["eapf", "apf"]
FIXED_TIME = (1980, 1, 1, 0, 0, 0)  # reproducible archive


def connections():
    """(start element, start connector, end element, end connector, type)."""
    out = []
    for i in range(1, DOF + 1):
        out.append(("plant", f"q[{i}]", "controller", f"q[{i}]"))
        out.append(("plant", f"qd[{i}]", "controller", f"qd[{i}]"))
        out.append(("controller", f"tau[{i}]", "plant", f"tau[{i}]"))
    return out


def parameters(md_root):
    """[(name, type tag, start text)] of every causality="parameter" variable."""
    out = []
    for v in md_root.find("ModelVariables"):
        if v.get("causality") == "parameter":
            t = next(iter(v))
            out.append((v.get("name"), t.tag, t.get("start")))
    return out


def ssv_value(tag, value):
    """(ssv element name, value text) of one parameter value."""
    if tag == "Real":
        return "Real", repr(float(value))
    if tag == "Integer":
        return "Integer", str(int(value))
    if tag == "Boolean":
        if isinstance(value, str):
            value = value in ("true", "1")
        return "Boolean", "true" if value else "false"
    raise SystemExit(f"parameter type {tag} has no SSP value here")


def system_structure(md_roots, stop_time):
    """The SystemStructure.ssd text for the model descriptions by component."""
    q = {k: f"{{{v}}}" for k, v in SSD_NS.items()}
    for k, v in SSD_NS.items():
        ET.register_namespace(k, v)
    root = ET.Element(q["ssd"] + "SystemStructureDescription", {"name": "Gen3Paper", "version": "1.0"})
    system = ET.SubElement(root, q["ssd"] + "System", {
        "name": "Gen3ClosedLoop",
        "description": "Kinova Gen3 (plant) under the E-APF planner and computed-torque control (controller)"})
    elements = ET.SubElement(system, q["ssd"] + "Elements")
    conns = connections()
    for comp, model in COMPONENTS.items():
        md = md_roots[comp]
        kinds = {v.get("name"): v.get("causality") for v in md.find("ModelVariables")}
        types = {v.get("name"): next(iter(v)).tag for v in md.find("ModelVariables")}
        e = ET.SubElement(elements, q["ssd"] + "Component", {
            "name": comp, "type": "application/x-fmu-sharedlibrary", "source": f"resources/{model}.fmu"})
        cs = ET.SubElement(e, q["ssd"] + "Connectors")
        used = [c[1] for c in conns if c[0] == comp] + [c[3] for c in conns if c[2] == comp]
        for name in sorted(set(used), key=used.index):
            kind = kinds.get(name)
            if kind not in ("input", "output"):
                raise SystemExit(f"{model}: no input or output {name!r} (got {kind})")
            c = ET.SubElement(cs, q["ssd"] + "Connector", {"name": name, "kind": kind})
            ET.SubElement(c, q["ssc"] + types[name])
        pbs = ET.SubElement(e, q["ssd"] + "ParameterBindings")
        for set_name in PARAMETER_SETS:
            overrides = RUNS[set_name]["params"] if comp == "controller" else {}
            pb = ET.SubElement(pbs, q["ssd"] + "ParameterBinding")
            pv = ET.SubElement(pb, q["ssd"] + "ParameterValues")
            ps = ET.SubElement(pv, q["ssv"] + "ParameterSet", {"version": "1.0", "name": set_name})
            plist = ET.SubElement(ps, q["ssv"] + "Parameters")
            declared = parameters(md)
            unknown = set(overrides) - {n for n, _, _ in declared}
            if unknown:
                raise SystemExit(f"{model}: run {set_name} sets undeclared parameters {sorted(unknown)}")
            for name, tag, start in declared:
                p = ET.SubElement(plist, q["ssv"] + "Parameter", {"name": name})
                el, text = ssv_value(tag, overrides.get(name, start))
                ET.SubElement(p, q["ssv"] + el, {"value": text})
    cx = ET.SubElement(system, q["ssd"] + "Connections")
    for a, ac, b, bc in conns:
        ET.SubElement(cx, q["ssd"] + "Connection", {
            "startElement": a, "startConnector": ac, "endElement": b, "endConnector": bc})
    ex = ET.SubElement(root, q["ssd"] + "DefaultExperiment", {"startTime": "0", "stopTime": repr(stop_time)})
    an = ET.SubElement(ET.SubElement(ex, q["ssd"] + "Annotations"), q["ssc"] + "Annotation",
                       {"type": "com.opensimulationplatform"})
    alg = ET.SubElement(an, q["osp"] + "Algorithm")
    ET.SubElement(alg, q["osp"] + "FixedStepAlgorithm", {"baseStepSize": repr(STEP)})
    ET.indent(root)
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True)


def fmu_model_description(fmu):
    with zipfile.ZipFile(fmu) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def write_ssp(fmu_dir, out):
    """Writes the archive `out` from the FMI 2.0 FMUs in `fmu_dir`; returns its path."""
    fmu_dir, out = pathlib.Path(fmu_dir), pathlib.Path(out)
    fmus = {comp: fmu_dir / f"{model}.fmu" for comp, model in COMPONENTS.items()}
    for f in fmus.values():
        if not f.is_file():
            raise SystemExit(f"no FMU at {f} (scripts/build_fmus.sh builds it)")
    roots = {comp: fmu_model_description(f) for comp, f in fmus.items()}
    for comp, r in roots.items():
        if r.get("fmiVersion") != "2.0":
            raise SystemExit(f"{fmus[comp]}: FMI {r.get('fmiVersion')}, the SSP takes the FMI 2.0 FMUs")
    stop = float(roots["controller"].find("DefaultExperiment").get("stopTime"))
    ssd = system_structure(roots, stop)
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w") as z:
        entries = [("SystemStructure.ssd", ssd)] + [
            (f"resources/{COMPONENTS[c]}.fmu", f.read_bytes()) for c, f in fmus.items()]
        for name, data in entries:
            info = zipfile.ZipInfo(name, date_time=FIXED_TIME)
            # The FMUs are zip archives already: stored, not compressed twice.
            info.compress_type = zipfile.ZIP_DEFLATED if name.endswith(".ssd") else zipfile.ZIP_STORED
            info.external_attr = 0o644 << 16
            z.writestr(info, data)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmus", type=pathlib.Path, default=pathlib.Path("build/fmus"))
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("build/ssp/Gen3Paper.ssp"))
    a = ap.parse_args()
    print(write_ssp(a.fmus, a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
