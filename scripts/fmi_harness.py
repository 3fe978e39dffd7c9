"""One FMI master harness for the scripts and the tests: the project's FMUs
driven call by call through fmpy's low-level classes, addressed by variable
name, with a logger that keeps every (status, category, message).

Importable as `fmi_harness` from the scripts (their folder is on `sys.path`
when run) and from the tests (`pytest.ini`: `pythonpath = scripts`); nothing
edits `sys.path`.

    from fmi_harness import Slave, names, validation_problems
    s = Slave(fmu_dir / "Gen3Controller.fmu", tmp_path / "ctrl", "ctrl")
    s.start({"kp": 49.0}, inputs={"q[1]": 0.1})   # setupExperiment + initialisation
    s.fmu.doStep(0.0, 1e-3)                       # fmpy's own object for the rest
    tau = s.get(names("tau"))
    s.free()

Classes: `Slave` (FMI 2.0 co-simulation, fmpy `FMU2Slave`), `Slave3` (FMI 3.0
co-simulation, `FMU3Slave`; array variables set and read whole), `Model2` (FMI 2.0
model exchange, `FMU2Model`); `open_slave` picks the co-simulation class from
`modelDescription.fmiVersion`. They share `SlaveBase`: the model description,
name → value reference and type maps, the message log, status capture and
terminate/free. A new kind (FMI 3.0 model exchange, scheduled execution) is one
more subclass with its own `_instantiate`, accessors and `start`.
"""

from __future__ import annotations

import ctypes
import math
import shutil
import subprocess
import sys
from abc import ABC, abstractmethod
from pathlib import Path

# FMI status codes (FMI 2.0 fmi2Status and FMI 3.0 fmi3Status share them).
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4

DOF = 7  # joints of the Kinova Gen3 (the FMUs' vector variables)


def names(prefix: str, n: int = DOF) -> list[str]:
    """The FMU variable names `prefix[1]` ... `prefix[n]` (1-based, as in the XML)."""
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


def extract(fmu_path, workdir):
    """(modelDescription, extraction folder) of an .fmu archive, for several
    instances of one unpacked FMU (`Slave(..., extracted=...)`)."""
    from fmpy import extract as fmpy_extract, read_model_description

    return read_model_description(str(fmu_path)), fmpy_extract(str(fmu_path), str(workdir))


class SlaveBase(ABC):
    """What does not depend on the FMI version: the model description, name →
    value reference and type maps, the message log, status capture and
    name-addressed set/get, terminate/free. Subclasses provide `_instantiate`,
    `_accessors` and `start`."""

    def __init__(self, fmu_path=None, workdir=None, instance_name="instance", *, extracted=None,
                 guid=None, logging_on=True):
        """Either `fmu_path` + `workdir` (extracted there) or `extracted` from
        `extract()`. `guid` overrides the one of the XML (to test a wrong GUID)."""
        if extracted is None:
            if fmu_path is None or workdir is None:
                raise ValueError("give fmu_path and workdir, or extracted")
            extracted = extract(fmu_path, workdir)
        self.md, self.unzip_dir = extracted
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.type_of_vr = {v.valueReference: v.type for v in self.md.modelVariables}
        self.messages: list[tuple[int, str, str]] = []
        self.fmu = self._instantiate(instance_name, guid or self.md.guid, logging_on)

    def _log(self, status, category, message):
        self.messages.append((int(status), _text(category), _text(message)))

    # -- name-addressed access ------------------------------------------------
    def ref(self, name) -> int:
        """Value reference of the named variable."""
        return self.vr[name]

    def refs(self, names_) -> list[int]:
        """Value references of the named variables."""
        return [self.vr[n] for n in names_]

    def set(self, values: dict) -> None:
        """Sets variables (parameters or inputs) by name, or by value reference
        (int keys), grouped into one call per type."""
        by_type: dict[str, tuple[list, list]] = {}
        for key, x in values.items():
            vr, t = (key, self.type_of_vr[key]) if isinstance(key, int) else (self.vr[key], self.types[key])
            refs, xs = by_type.setdefault(t, ([], []))
            refs.append(vr)
            xs.append(x)
        accessors = self._accessors()
        for t, (refs, xs) in by_type.items():
            setter, _, convert = accessors[t]
            setter(refs, [convert(x) for x in xs])

    def get(self, names_):
        """Values of the named variables (all of one type) as a numpy array."""
        import numpy as np

        types = {self.types[n] for n in names_}
        if len(types) != 1:
            raise ValueError(f"get() reads one type at a time, got {sorted(types)}")
        _, getter, _ = self._accessors()[types.pop()]
        return np.array(getter(self.refs(names_)))

    # -- status and messages --------------------------------------------------
    def status(self, f, *args) -> int:
        """Calls an fmpy method and returns its FMI status (fmpy raises above
        warning; OK is returned for OK and warning, see `warnings()`)."""
        from fmpy.fmi1 import FMICallException

        try:
            f(*args)
            return OK
        except FMICallException as e:
            return e.status

    def errors(self) -> list[str]:
        """Messages logged with status error."""
        return [m for s, _, m in self.messages if s == ERROR]

    def warnings(self) -> list[str]:
        """Messages logged with status warning."""
        return [m for s, _, m in self.messages if s == WARNING]

    # -- version specific -----------------------------------------------------
    @abstractmethod
    def _instantiate(self, instance_name, guid, logging_on):
        """Creates the fmpy instance of this FMI version (defined by each version)."""

    @abstractmethod
    def _accessors(self) -> dict:
        """{model variable type: (setter, getter, convert)}."""

    def free(self):
        """terminate + freeInstance (freeInstance even when terminate fails)."""
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()


class _Fmi2(SlaveBase):
    """What FMI 2.0 co-simulation and model exchange share: the callbacks with
    the recording logger, instantiation, Real/Integer/Boolean/String access."""

    _interface = ""  # "coSimulation" or "modelExchange" (the model description's element)

    @abstractmethod
    def _fmpy_class(self):
        """fmpy's class for this interface (co-simulation or model exchange)."""

    def _instantiate(self, instance_name, guid, logging_on):
        cb = _fmi2_callbacks(self._log)
        self.callbacks = cb  # kept alive as long as the instance
        fmu = self._fmpy_class()(guid=guid, unzipDirectory=self.unzip_dir,
                                 modelIdentifier=getattr(self.md, self._interface).modelIdentifier,
                                 instanceName=instance_name)
        fmu.instantiate(callbacks=cb, loggingOn=logging_on)
        return fmu

    def _accessors(self):
        f = self.fmu
        return {"Real": (f.setReal, f.getReal, float),
                "Integer": (f.setInteger, f.getInteger, int),
                "Boolean": (f.setBoolean, f.getBoolean, bool),
                "String": (f.setString, f.getString, str)}


class Slave(_Fmi2):
    """FMI 2.0 co-simulation instance (fmpy `FMU2Slave`), instantiated with
    logging on for warnings, discards and errors (the per-call `logEvents`
    category off unless `log_events`)."""

    _interface = "coSimulation"

    def __init__(self, *args, log_events=False, **kw):
        self._log_events = log_events
        super().__init__(*args, **kw)

    def _fmpy_class(self):
        from fmpy.fmi2 import FMU2Slave

        return FMU2Slave

    def _instantiate(self, instance_name, guid, logging_on):
        fmu = super()._instantiate(instance_name, guid, logging_on)
        if logging_on and not self._log_events:
            fmu.setDebugLogging(False, ["logEvents"])
        return fmu

    def start(self, params=None, inputs=None, start_time=0.0, stop_time=None):
        """Sets `params` (before initialisation), runs setupExperiment and
        initialisation, setting `inputs` inside it; returns self."""
        if params:
            self.set(params)
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.fmu.enterInitializationMode()
        if inputs:
            self.set(inputs)
        self.fmu.exitInitializationMode()
        return self


class Slave3(SlaveBase):
    """FMI 3.0 co-simulation instance (fmpy `FMU3Slave`). Array variables
    (`q`, `tau`, ...) are set and read whole; `set` also takes the per-element
    names `x[i]` of arrays declared element by element."""

    def __init__(self, *args, event_mode_used=False, **kw):
        self._event_mode_used = event_mode_used
        super().__init__(*args, **kw)

    def _instantiate(self, instance_name, guid, logging_on):
        from fmpy.fmi3 import FMU3Slave

        fmu = FMU3Slave(guid=guid, unzipDirectory=self.unzip_dir,
                        modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name)
        fmu.instantiate(loggingOn=logging_on, eventModeUsed=self._event_mode_used,
                        logMessage=lambda _env, status, category, message:
                        self._log(status, category or b"", message))
        return fmu

    def size(self, name) -> int:
        """Number of elements of the named variable (1 for a scalar)."""
        v = self.vars[name]
        return math.prod(int(d.start) for d in v.dimensions) if v.dimensions else 1

    def _accessors(self):
        f = self.fmu
        return {"Float64": (f.setFloat64, f.getFloat64, float),
                "Int32": (f.setInt32, f.getInt32, int),
                "Boolean": (f.setBoolean, f.getBoolean, bool)}

    def set(self, values: dict) -> None:
        """Sets variables by name; a value may be a sequence (an array variable)."""
        import numpy as np

        accessors = self._accessors()
        for n, x in values.items():
            if n not in self.vars:  # an array declared element by element: scalars n[i]
                self.set({f"{n}[{i + 1}]": v for i, v in enumerate(np.atleast_1d(x))})
                continue
            t = self.vars[n].type
            if t not in accessors:
                raise KeyError(f"{n}: type {t} not supported by the harness")
            setter, _, convert = accessors[t]
            setter([self.vr[n]], [convert(v) for v in np.atleast_1d(x)])

    def get(self, names_):
        """Float64 values of the named variables, arrays expanded, as one array."""
        import numpy as np

        out = []
        for n in names_:
            out.extend(self.fmu.getFloat64([self.vr[n]], self.size(n)))
        return np.array(out)

    def get_int(self, name) -> int:
        """The value of a scalar Int32 variable."""
        return self.fmu.getInt32([self.vr[name]])[0]

    def start(self, params=None, inputs=None, start_time=0.0, stop_time=None):
        """Sets `params`, enters initialisation (start/stop time), sets
        `inputs` inside it and leaves it; returns self."""
        if params:
            self.set(params)
        self.fmu.enterInitializationMode(startTime=start_time, stopTime=stop_time)
        if inputs:
            self.set(inputs)
        self.fmu.exitInitializationMode()
        return self


class Model2(_Fmi2):
    """FMI 2.0 model exchange instance (fmpy `FMU2Model`) with the recording
    logger; the caller drives the modes and the integration."""

    _interface = "modelExchange"

    def _fmpy_class(self):
        from fmpy.fmi2 import FMU2Model

        return FMU2Model


def _fmi2_callbacks(log):
    """FMI 2.0 callbacks: `log(status, category, message)` as the logger
    (through fmpy's proxy, which formats the variadic message), fmpy's
    calloc/free for memory."""
    from fmpy.fmi1 import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda _env, _name, status, category, message: log(status, category, message))
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(cb))
    return cb


def open_slave(fmu_path, workdir, instance_name="instance", **kw) -> SlaveBase:
    """A co-simulation instance of the class for the FMU's FMI version."""
    extracted = extract(fmu_path, workdir)
    version = extracted[0].fmiVersion
    if version == "2.0":
        return Slave(instance_name=instance_name, extracted=extracted, **kw)
    if version == "3.0":
        return Slave3(instance_name=instance_name, extracted=extracted, **kw)
    raise ValueError(f"FMI {version}: not an FMI version the harness knows")


# -- validators ---------------------------------------------------------------
def fmutool() -> str | None:
    """The `fmutool` program (pip fmu-manipulation-toolbox) beside this Python, or on PATH."""
    beside = Path(sys.executable).parent / "fmutool"
    return str(beside) if beside.exists() else shutil.which("fmutool")


def fmutool_problems(fmu_path) -> list[str]:
    """What `fmutool -check` finds wrong: empty when it exits 0, reports the FMU
    compliant with the FMI version of its model description and without semantic
    errors, and prints no ERROR line."""
    import xml.etree.ElementTree as ET
    import zipfile

    tool = fmutool()
    if tool is None:
        return ["fmutool (pip fmu-manipulation-toolbox) not found"]
    with zipfile.ZipFile(fmu_path) as z:
        version = ET.fromstring(z.read("modelDescription.xml")).get("fmiVersion")
    r = subprocess.run([tool, "-input", str(fmu_path), "-check"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    problems = [line for line in out.splitlines() if "ERROR" in line]
    if r.returncode != 0:
        problems.append(f"exit status {r.returncode}")
    if f"compliant with FMI-{version}" not in out:
        problems.append(f"not reported compliant with FMI-{version}")
    if "No semantic error" not in out:
        problems.append("semantic errors reported")
    return problems + [f"(fmutool output:\n{out})"] if problems else []


def validation_problems(fmu_path) -> list[str]:
    """Problems found by both independent validators: fmpy's `validate_fmu`
    (schema and model description rules) and `fmutool -check`. Empty = valid."""
    from fmpy.validation import validate_fmu

    try:
        fmpy_problems = list(validate_fmu(str(fmu_path)))
    except Exception as e:  # noqa: BLE001 (fmpy raises on some malformed descriptions)
        fmpy_problems = [f"validate_fmu raised {e!r}"]
    return [f"fmpy: {p}" for p in fmpy_problems] + [f"fmutool: {p}" for p in fmutool_problems(fmu_path)]


def _text(x) -> str:
    return x.decode() if isinstance(x, bytes) else str(x)
