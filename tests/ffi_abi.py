"""The C ABI (library `eapf`) from Python through ctypes, typed from its headers.

Shared by tests/test_ffi.py and tests/test_ffi_contract.py: builds the release
library, reads every prototype, enumeration and status from ffi/include/eapf.h
and eapf_f32.h, and makes valid arguments for any entry point (`Ctx`).
"""

from __future__ import annotations

import ctypes as C
import os
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
INCLUDE = ROOT / "ffi" / "include"
HEADERS = (INCLUDE / "eapf.h", INCLUDE / "eapf_f32.h")


def target_dir() -> Path:
    env = os.environ.get("CARGO_TARGET_DIR")
    return Path(env) if env else ROOT / "target"


def build_release() -> Path:
    """Builds the release library and the Rust twin of the C example; returns the dir."""
    subprocess.run(["cargo", "build", "--release", "-p", "eapf-ffi", "--lib",
                    "--example", "paper_scene"], cwd=ROOT, check=True, capture_output=True)
    return target_dir() / "release"


def _code(path: Path) -> str:
    """A header without its comments."""
    text = re.sub(r"/\*.*?\*/", "", path.read_text(), flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def enumerations() -> dict[str, dict[str, int]]:
    """Every `enum eapf_x_t { NAME = value, ... }` of eapf.h."""
    out = {}
    for m in re.finditer(r"^enum (eapf_\w+_t)\b[^{;]*\{(.*?)\};", _code(HEADERS[0]), re.S | re.M):
        out[m.group(1)] = {k: int(v) for k, v in re.findall(r"(EAPF_\w+) = (-?\d+)", m.group(2))}
    return out


STATUS = {k.removeprefix("EAPF_ERR_") if k != "EAPF_OK" else "OK": v
          for k, v in enumerations()["eapf_status_t"].items()}
ENUM_TYPES = set(enumerations())

PROTO = re.compile(r"^[\w \*]*?\b(eapf_\w+)\(([^;]*?)\);", re.M | re.S)


def prototypes() -> dict[str, list[tuple[str, str]]]:
    """Every function of both headers: name -> [(type, parameter name)]."""
    out = {}
    for h in HEADERS:
        for m in PROTO.finditer(_code(h)):
            params = []
            for p in m.group(2).split(","):
                p = " ".join(p.split())
                if not p or p == "void":
                    continue
                name = re.findall(r"\w+", p)[-1]
                params.append((p[: p.rfind(name)].strip(), name))
            out[m.group(1)] = params
    return out


CTYPE = {"size_t": C.c_size_t, "uint32_t": C.c_uint32, "int32_t": C.c_int32,
         "uint8_t": C.c_uint8, "double": C.c_double, "float": C.c_float, "int": C.c_int,
         **{e: C.c_uint32 for e in ENUM_TYPES}}


def load(libdir: Path) -> C.CDLL:
    """The cdylib with every prototype's argument types set from the headers."""
    dll = C.CDLL(str(libdir / "libeapf.so"))
    for name, params in prototypes().items():
        f = getattr(dll, name)
        f.argtypes = [C.c_void_p if "*" in ty else CTYPE[ty] for ty, _ in params]
        f.restype = C.c_uint32
    dll.eapf_status_str.restype = C.c_char_p
    return dll


HANDLE_KINDS = ("model", "scene", "planner", "controller", "plant", "trajectory")
PAPER_GOAL = [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4]


class Ctx:
    """Live handles and valid inputs of one precision."""

    def __init__(self, lib, f32: bool):
        self.lib, self.f32 = lib, f32
        self.sfx = "_f32" if f32 else ""
        self.real = C.c_float if f32 else C.c_double
        self.keep = []
        self.model = self.new("model")
        self.scene = self.new("scene")

    def fn(self, name):
        return getattr(self.lib, name)

    def buf(self, nbytes=65536, align=16):
        raw = C.create_string_buffer(nbytes + align)
        self.keep.append(raw)
        off = (-C.addressof(raw)) % align
        return C.c_void_p(C.addressof(raw) + off)

    def real_array(self, values):
        a = (self.real * len(values))(*values)
        self.keep.append(a)
        return a

    def struct_in(self, kind):
        """A valid input struct (filled by the ABI's own presets/readers)."""
        b = self.buf(8192)
        s = self.sfx
        if kind == "arm_params":
            assert self.fn("eapf_arm_params_gen3" + s)(b) == 0
        elif kind == "planner_config":
            assert self.fn("eapf_planner_config_preset" + s)(self.model, 0, b) == 0
        elif kind == "plant_config":
            assert self.fn("eapf_plant_config_default" + s)(b) == 0
        elif kind == "payload":
            C.memset(b, 0, 8192)  # no payload (zero mass, centre and inertia): valid
        elif kind == "obstacle":
            assert self.fn("eapf_scene_get_obstacle" + s)(self.scene_paper(), C.c_size_t(1),
                                                           b) == 0
        else:
            raise KeyError(f"no valid input struct {kind}")
        return b

    def scene_paper(self):
        h = C.c_void_p()
        assert self.fn("eapf_scene_new_paper" + self.sfx)(C.byref(h)) == 0
        return h

    def storage_size(self, kind) -> int:
        size, align = C.c_size_t(), C.c_size_t()
        assert self.fn(f"eapf_{kind}_storage{self.sfx}")(C.byref(size), C.byref(align)) == 0
        return size.value

    def new(self, kind, heap=True):
        """A live handle of `kind` (heap, or in caller storage)."""
        s, h = self.sfx, C.c_void_p()
        pre = "new" if heap else "init"
        st_args = [] if heap else [self.buf(), C.c_size_t(65536)]
        q7 = self.real_array([0.0] * 7)
        if kind == "model":
            st = self.fn(f"eapf_model_{pre}_gen3{s}")(*st_args, C.byref(h))
        elif kind == "scene":
            st = self.fn(f"eapf_scene_{pre}_paper{s}")(*st_args, C.byref(h))
        elif kind == "planner":
            goal = self.real_array(PAPER_GOAL)
            st = self.fn(f"eapf_planner_{pre}{s}")(
                *st_args, self.model, self.struct_in("planner_config"), 0, goal, 7, q7, 7,
                C.byref(h))
        elif kind == "controller":
            g = self.real_array([25.0] * 7)
            st = self.fn(f"eapf_controller_{pre}{s}")(*st_args, g, 7, g, 7, 1, C.byref(h))
        elif kind == "plant":
            st = self.fn(f"eapf_plant_{pre}{s}")(*st_args, self.model, q7, 7, q7, 7, None,
                                                 C.byref(h))
        elif kind == "trajectory":
            pts = self.real_array([0.1 * (k // 7) for k in range(70)])
            st = self.fn(f"eapf_trajectory_{pre}{s}")(*st_args, self.real(1.0), pts, 70,
                                                      C.byref(h))
        else:
            raise KeyError(kind)
        assert st == 0, (kind, st)
        return h
