"""Every promise of the C ABI's header, checked on every entry point it declares.

The prototypes come from ffi/include/eapf.h and eapf_f32.h (so a new entry point is
covered, or the test fails for want of a valid argument for it). For each function, in
both precisions:

- a valid call returns EAPF_OK and its array outputs are finite;
- each pointer NULL, each length wrong, each float input NaN and ±infinity, each array
  misaligned, each handle of another type, of the other precision and ended, unknown
  enumeration values, out-of-range scalars, bad indices: each gives its documented
  status;
- after every error, no output was written (outputs, storage and returned handle
  pointers are filled with a sentinel before the call and compared after), the bytes
  of every handle passed in (all in caller storage) are unchanged, and the handles
  still answer a valid call;
- inputs so large that results overflow (1e-8 and 0.75 of the largest finite value)
  give EAPF_OK with finite outputs or an error with no output written, never a panic;
- precedence: for every two wrong arguments, the status is the one of the argument
  that comes first, checks against a handle's state coming after every argument.
"""

from __future__ import annotations

import ctypes as C
import itertools
import math
import re

import numpy as np
import pytest

from ffi_abi import ENUM_TYPES, HANDLE_KINDS, PAPER_GOAL, STATUS, Ctx, build_release, load, \
    prototypes

SENTINEL = 0xA5

# Output pointers documented as optional (NULL skips them).
OPTIONAL = {("eapf_model_point_jacobian", "position"), ("eapf_scene_add_obstacle", "index"),
            ("eapf_scene_add_table", "index"),  # header: "may be NULL"
            ("eapf_planner_get_state", "q"), ("eapf_planner_get_state", "qd"),
            ("eapf_planner_get_state", "time"), ("eapf_planner_get_state", "steps"),
            ("eapf_plant_get_state", "q"), ("eapf_plant_get_state", "qd"),
            ("eapf_plant_get_state", "time"), ("eapf_plant_ee", "velocity"),
            ("eapf_plant_init", "config"), ("eapf_plant_new", "config")}
ARRAY_LEN = {"q": 7, "qd": 7, "qdd": 7, "tau": 7, "q0": 7, "qd0": 7, "goal": 7, "q_ref": 7,
             "qd_ref": 7, "qdd_ref": 7, "kp": 7, "kd": 7, "point": 3, "a": 3, "b": 3,
             "pose": 16, "poses": 112, "jac": 42, "mass": 49, "position": 3, "velocity": 3,
             "waypoints": 8 * 128, "points": 7 * 10, "ki": 7, "limit": 7, "z": 7}
SCALARS = {"dt": 0.01, "t": 0.5, "duration": 1.0, "spacing": 0.05, "radius": 0.05,
           "time": 0.0, "period": 1e-3}
# Scalars with a documented range, and a value outside it.
SCALAR_RANGE = {("eapf_planner_plan_path", "spacing"): -0.05,
                ("eapf_trajectory_init", "duration"): 0.0,
                ("eapf_trajectory_new", "duration"): -1.0,
                ("eapf_scene_add_capsule", "radius"): -0.01,
                ("eapf_plant_step", "dt"): -0.01,
                ("eapf_controller_set_integral", "period"): -1e-3}
# Index arguments checked against a handle's state (after every argument).
STATE_INDEX = {("eapf_scene_set_obstacle", "index"), ("eapf_scene_get_obstacle", "index")}

ARG, STATE = 0, 1  # classes of checks: on one argument, against a handle's state


@pytest.fixture(scope="module")
def lib():
    return load(build_release())


def fill(addr: int, size: int) -> None:
    C.memset(addr, SENTINEL, size)


def untouched(addr: int, size: int) -> bool:
    return C.string_at(addr, size) == bytes([SENTINEL]) * size


class Call:
    """Valid arguments for one entry point, with what it writes and the handles it takes."""

    def __init__(self, ctx: Ctx, fname: str, params):
        self.ctx, self.fname, self.params = ctx, fname, params
        self.base = fname.removesuffix("_f32")
        self.args, self.meta = [], []  # meta: (kind, info, argument id)
        self.outputs: list[tuple[int, int]] = []  # (address, bytes) of everything written
        self.real_outputs: list[tuple[object, int]] = []  # (array, length) of real outputs
        self.handles: list[tuple[int, int]] = []  # (address, bytes) of handles passed in
        arg_id = -1
        for i, (ty, name) in enumerate(params):
            if not name.endswith("_len"):
                arg_id += 1
            self._add(i, ty, name, arg_id)

    def _out(self, obj, size: int) -> None:
        self.outputs.append((C.addressof(obj) if not isinstance(obj, int) else obj, size))

    def _add(self, i, ty, name, arg_id):
        ctx, base, params = self.ctx, self.base, self.params
        handle_kind = next((k for k in HANDLE_KINDS
                            if re.search(rf"\beapf_{k}(_f32)?_t\b", ty)), None)
        stars = ty.count("*")
        if handle_kind and stars == 2:
            v = C.c_void_p()
            ctx.keep.append(v)
            self.args.append(C.pointer(v))
            self._out(v, C.sizeof(v))
            self.meta.append(("out_handle", None, arg_id))
        elif handle_kind:
            heap = base.endswith("_free")
            h = ctx.new(handle_kind, heap=heap)
            if not heap:
                self.handles.append((h.value, ctx.storage_size(handle_kind)))
            self.args.append(h)
            self.meta.append(("handle", handle_kind, arg_id))
        elif name == "storage":
            b = ctx.buf()
            self.args.append(b)
            self._out(b.value, 65536)
            self.meta.append(("storage", None, arg_id))
        elif name == "storage_size":
            self.args.append(C.c_size_t(65536))
            self.meta.append(("storage_size", None, arg_id))
        elif stars == 0 and ty in ENUM_TYPES:
            self.args.append(C.c_uint32(0))
            self.meta.append(("enum", name, arg_id))
        elif ty.startswith("const eapf_") or (stars == 1 and ty.startswith("eapf_")):
            kind = re.match(r"(?:const )?eapf_(\w+?)(?:_f32)?_t", ty).group(1)
            if ty.startswith("const"):
                self.args.append(ctx.struct_in(kind))
                self.meta.append(("struct_in", kind, arg_id))
            else:
                b = ctx.buf(8192)
                self.args.append(b)
                self._out(b.value, 8192)
                self.meta.append(("struct_out", kind, arg_id))
        elif (stars == 1 and ("double" in ty or "float" in ty)
              and (i + 1 >= len(params) or params[i + 1][1] != name + "_len")):
            v = ctx.real()  # a single output value
            ctx.keep.append(v)
            self.args.append(C.pointer(v))
            self._out(v, C.sizeof(v))
            self.real_outputs.append((v, 1))
            self.meta.append(("out_one", None, arg_id))
        elif stars == 1 and ("double" in ty or "float" in ty):
            n = ARRAY_LEN[name]
            if base == "eapf_model_point_jacobian" and name == "jac":
                n = 21
            if ty.startswith("const"):
                vals = (PAPER_GOAL if name == "goal"
                        else [0.1 * ((k % 7) + 1) * (1 + k // 7) * 0.1 for k in range(n)])
                self.args.append(ctx.real_array(vals))
                self.meta.append(("const_array", n, arg_id))
            else:
                a = ctx.real_array([0.0] * n)
                self.args.append(a)
                self._out(a, C.sizeof(a))
                self.real_outputs.append((a, n))
                self.meta.append(("out_array", n, arg_id))
        elif stars == 1:  # size_t *, uint32_t *
            v = (C.c_uint32 if "uint32" in ty else C.c_size_t)()
            ctx.keep.append(v)
            self.args.append(C.pointer(v))
            self._out(v, C.sizeof(v))
            self.meta.append(("out_one", None, arg_id))
        elif name.endswith("_len"):
            prev = self.meta[-1]
            n = prev[1] if prev[0] in ("const_array", "out_array") else 0
            self.args.append(C.c_size_t(n))
            self.meta.append(("len", None, arg_id))
        elif ty in ("double", "float"):
            self.args.append(ctx.real(SCALARS[name]))
            self.meta.append(("real", name, arg_id))
        elif name == "link":
            self.args.append(C.c_int32(2) if "int32" in ty else C.c_size_t(3))
            self.meta.append(("link", ty, arg_id))
        elif name == "index":
            self.args.append(C.c_size_t(0))
            self.meta.append(("index", None, arg_id))
        elif name in ("first", "second"):
            # eapf_scene_add_self_pair: base (0) and shoulder (1), adjacent, so not
            # among the Gen3's listed pairs.
            self.args.append(C.c_size_t(0 if name == "first" else 1))
            self.meta.append(("pair", None, arg_id))
        elif name in ("saturate", "enabled"):
            self.args.append(C.c_uint8(1))
            self.meta.append(("flag", None, arg_id))
        else:
            raise KeyError(f"no valid argument for {self.fname}({ty} {name})")

    def run(self):
        for addr, size in self.outputs:
            fill(addr, size)
        self.before = [C.string_at(a, n) for a, n in self.handles]
        return self.ctx.fn(self.fname)(*self.args)

    def nothing_written(self) -> str | None:
        for addr, size in self.outputs:
            if not untouched(addr, size):
                return f"an output at {addr:#x} ({size} bytes) was written"
        for (addr, size), b in zip(self.handles, self.before):
            if C.string_at(addr, size) != b:
                return f"the handle at {addr:#x} changed"
        return None

    def outputs_finite(self) -> bool:
        return all(math.isfinite(x) for a, n in self.real_outputs
                   for x in (a[:n] if n > 1 else [a.value]))


def mutations(call: Call):
    """Every bad-input variant: (argument id, class, expected status, label, apply(args))."""
    out = []
    ctx, base, params = call.ctx, call.base, call.params
    for i, (kind, info, aid) in enumerate(call.meta):
        pname = params[i][1]
        if kind in ("out_handle", "handle", "storage", "struct_in", "struct_out", "const_array",
                    "out_array", "out_one"):
            if (base, pname) not in OPTIONAL:
                out.append((aid, ARG, "NULL", f"NULL {pname}",
                            lambda a, i=i: a.__setitem__(i, None)))
        if kind == "len":
            out.append((aid, ARG, "LENGTH", f"long {pname}",
                        lambda a, i=i: a.__setitem__(i, C.c_size_t(a[i].value + 1))))
            if call.meta[i - 1][1] > 1:
                out.append((aid, ARG, "LENGTH", f"short {pname}",
                            lambda a, i=i: a.__setitem__(i, C.c_size_t(a[i].value - 1))))
        if kind in ("const_array", "out_array"):
            def misalign(a, i=i):
                a[i] = C.c_void_p(C.addressof(a[i]) + 1)
            out.append((aid, ARG, "ALIGNMENT", f"misaligned {pname}", misalign))
        if kind == "const_array":
            for bad in (math.nan, math.inf, -math.inf):
                def poison(a, i=i, bad=bad):
                    a[i][0] = bad
                out.append((aid, ARG, "NON_FINITE", f"{bad} in {pname}", poison))
        if kind == "real":
            for bad in (math.nan, math.inf):
                out.append((aid, ARG, "NON_FINITE", f"{bad} {pname}",
                            lambda a, i=i, bad=bad: a.__setitem__(i, ctx.real(bad))))
            if (base, pname) in SCALAR_RANGE:
                v = SCALAR_RANGE[(base, pname)]
                out.append((aid, ARG, "OUT_OF_RANGE", f"{pname} = {v}",
                            lambda a, i=i, v=v: a.__setitem__(i, ctx.real(v))))
        if kind == "handle":
            wrong = "scene" if info != "scene" else "model"
            out.append((aid, ARG, "BAD_HANDLE", f"{wrong} handle as {info}",
                        lambda a, i=i, w=wrong: a.__setitem__(i, ctx.new(w, heap=False))))
            other = Ctx(ctx.lib, not ctx.f32)
            out.append((aid, ARG, "BAD_HANDLE", f"{info} handle of the other precision",
                        lambda a, i=i, o=other, k=info: a.__setitem__(i, o.new(k))))

            def dead(a, i=i, k=info):
                h = ctx.new(k, heap=False)
                assert ctx.fn(f"eapf_{k}_deinit{ctx.sfx}")(h) == 0
                a[i] = h
            out.append((aid, ARG, "BAD_HANDLE", f"ended {info}", dead))
            if base.endswith("_free"):
                out.append((aid, STATE, "INVALID_STATE", "free of a caller-storage handle",
                            lambda a, i=i, k=info: a.__setitem__(i, ctx.new(k, heap=False))))
            if base.endswith("_deinit"):
                out.append((aid, STATE, "INVALID_STATE", "deinit of a heap handle",
                            lambda a, i=i, k=info: a.__setitem__(i, ctx.new(k, heap=True))))
        if kind == "storage_size":
            out.append((aid, ARG, "STORAGE", "tiny storage",
                        lambda a, i=i: a.__setitem__(i, C.c_size_t(8))))
        if kind == "storage":
            out.append((aid, ARG, "ALIGNMENT", "misaligned storage",
                        lambda a, i=i: a.__setitem__(i, C.c_void_p(a[i].value + 1))))
        if kind == "enum":
            for bad in (99, 0xFFFFFFFF):
                out.append((aid, ARG, "OUT_OF_RANGE", f"{pname} = {bad}",
                            lambda a, i=i, b=bad: a.__setitem__(i, C.c_uint32(b))))
        if kind == "link":
            bad = C.c_int32(7) if "int32" in info else C.c_size_t(7)
            out.append((aid, ARG, "OUT_OF_RANGE", "link 7",
                        lambda a, i=i, b=bad: a.__setitem__(i, b)))
        if kind == "index" and (base, pname) in STATE_INDEX:
            out.append((aid, STATE, "OUT_OF_RANGE", "index 99",
                        lambda a, i=i: a.__setitem__(i, C.c_size_t(99))))
    return out


def special(lib, fname) -> bool:
    base = fname.removesuffix("_f32")
    if base == "eapf_status_str":
        f = lib.eapf_status_str
        assert f(0) == b"ok" and f(99) == b"unknown status" and f(0xFFFFFFFF) == b"unknown status"
        assert f(STATUS["NON_FINITE"]) == b"non-finite input"
        for s in STATUS.values():
            assert f(s) and f(s) != b"unknown status", s
        return True
    if base == "eapf_abi_version":
        assert lib.eapf_abi_version() == 200  # EAPF_ABI_VERSION (0.2.0)
        return True
    return False


def check_entry_point(lib, fname, params, f32: bool) -> int:
    """Every single bad input of one entry point; returns how many calls were checked."""
    if special(lib, fname):
        return 1
    ctx = Ctx(lib, f32)
    valid = Call(ctx, fname, params)
    assert valid.run() == 0, f"{fname}: valid call failed"
    assert valid.outputs_finite(), f"{fname}: non-finite output"
    n = 1
    for aid, cls, status, label, apply in mutations(valid):
        c = Call(ctx, fname, params)
        handles = list(c.args)
        apply(c.args)
        got = c.run()
        assert got == STATUS[status], f"{fname} {label}: {got}, expected EAPF_ERR_{status}"
        problem = c.nothing_written()
        assert problem is None, f"{fname} {label}: {problem}"
        n += 1
        # The handles still answer (a valid call with the handles of this one).
        if not c.base.endswith(("_free", "_deinit")):
            v = Call(ctx, fname, params)
            for j, (kind, _, _) in enumerate(c.meta):
                if kind == "handle" and c.args[j] is handles[j]:
                    v.args[j] = handles[j]
            assert v.run() == 0, f"{fname}: handle broken after {label}"
    return n


def check_huge(lib, fname, params, f32: bool) -> int:
    """Huge finite inputs: OK with finite outputs, or an error with nothing written."""
    if special(lib, fname):
        return 0
    ctx = Ctx(lib, f32)
    top = float(np.finfo(np.float32 if f32 else np.float64).max)
    n = 0
    probe = Call(ctx, fname, params)
    for i, (kind, info, _) in enumerate(probe.meta):
        if kind != "const_array":
            continue
        # Large, and so large that a sum of two overflows while each value is finite.
        for huge, sign in itertools.product((top * 1e-8, 0.75 * top), (1.0, -1.0)):
            c = Call(ctx, fname, params)
            for k in range(info):
                c.args[i][k] = sign * huge * (1 if k % 2 == 0 else -1)
            got = c.run()
            assert got != STATUS["PANIC"], f"{fname}: panic on huge {params[i][1]}"
            if got == 0:
                assert c.outputs_finite(), f"{fname}: non-finite output for huge {params[i][1]}"
            else:
                out_problem = next(((a, s) for a, s in c.outputs if not untouched(a, s)), None)
                assert out_problem is None, \
                    f"{fname}: huge {params[i][1]} gave status {got} and wrote an output"
            n += 1
    return n


def check_precedence(lib, fname, params, f32: bool) -> int:
    """Two wrong arguments: the status of the one checked first (arguments in order,
    then checks against a handle's state)."""
    if special(lib, fname):
        return 0
    ctx = Ctx(lib, f32)
    muts = mutations(Call(ctx, fname, params))
    # Two representatives per argument: its first and its last bad input (NULL and a
    # value, say), so that a late value check cannot hide behind an early NULL check.
    reps = {}
    for m in muts:
        reps.setdefault((m[0], m[1]), []).append(m)
    chosen = [m for ms in reps.values() for m in {id(ms[0]): ms[0], id(ms[-1]): ms[-1]}.values()]
    n = 0
    for x, y in itertools.combinations(chosen, 2):
        if x[0] == y[0]:
            continue  # the same argument: its own order is tested below
        first = min((x, y), key=lambda m: (m[1], m[0]))
        c = Call(ctx, fname, params)
        x[4](c.args)
        y[4](c.args)
        got = c.run()
        assert got == STATUS[first[2]], \
            f"{fname}: {x[3]} + {y[3]} gave {got}, expected {first[2]} ({first[3]})"
        assert c.nothing_written() is None, f"{fname}: {x[3]} + {y[3]} wrote an output"
        n += 1
    return n


@pytest.fixture(scope="module")
def protos():
    p = prototypes()
    assert len(p) > 140
    return p


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_every_entry_point_rejects_bad_input_and_writes_nothing(lib, protos, prec):
    names = [f for f in sorted(protos) if f.endswith("_f32") == (prec == "f32")
             or f in ("eapf_status_str", "eapf_abi_version")]
    total = sum(check_entry_point(lib, f, protos[f], prec == "f32") for f in names)
    print(f"{len(names)} entry points, {total} calls checked")
    assert total > 800


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_huge_inputs_never_pass_non_finite_results(lib, protos, prec):
    names = [f for f in sorted(protos) if f.endswith("_f32") == (prec == "f32")]
    total = sum(check_huge(lib, f, protos[f], prec == "f32") for f in names)
    print(f"{total} huge-input calls checked")
    assert total > 160


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_precedence_of_errors(lib, protos, prec):
    names = [f for f in sorted(protos) if f.endswith("_f32") == (prec == "f32")]
    total = sum(check_precedence(lib, f, protos[f], prec == "f32") for f in names)
    print(f"{total} pairs of wrong arguments checked")
    assert total > 800


def test_precedence_within_one_argument(lib):
    """NULL before alignment before length before values, for an array; for a struct,
    NaN in any field before any range."""
    ctx = Ctx(lib, False)
    d = C.c_double
    out = (d * 16)()
    fk = lib.eapf_model_ee_pose
    bad_q = (d * 8)(*([math.nan] * 8))
    assert fk(ctx.model, None, 99, out, 16) == STATUS["NULL"]
    assert fk(ctx.model, C.c_void_p(C.addressof(bad_q) + 1), 99, out, 16) == STATUS["ALIGNMENT"]
    assert fk(ctx.model, bad_q, 8, out, 16) == STATUS["LENGTH"]
    assert fk(ctx.model, bad_q, 7, out, 16) == STATUS["NON_FINITE"]
    # Arm parameters: NaN in the last field beats a bad mass; then fields in order.
    layout = {"dh": 0, "mass": 28, "com": 35, "inertia": 56, "lower": 119, "upper": 126,
              "velocity": 133, "effort": 140, "base": 147, "tool": 163, "gravity": 179}

    def status(**edits):
        p = (d * 512)()
        assert lib.eapf_arm_params_gen3(p) == 0
        for field, (k, v) in edits.items():
            p[layout[field] + k] = v
        h = C.c_void_p()
        st = lib.eapf_model_new(p, C.byref(h))
        assert (st == 0) == (h.value is not None)
        if h.value:
            lib.eapf_model_free(h)
        return st
    assert status(mass=(0, -1.0), gravity=(2, math.nan)) == STATUS["NON_FINITE"]
    assert status(mass=(0, -1.0), inertia=(0, -1.0)) == STATUS["MASS"]
    assert status(inertia=(0, -1.0), base=(3, 1e3)) == STATUS["INERTIA"]
    assert status(dh=(1, 1e3), mass=(0, 0.0)) == STATUS["OUT_OF_RANGE"]
    assert status(velocity=(0, 0.0), gravity=(2, 1e3)) == STATUS["OUT_OF_RANGE"]


def test_helpers_see_every_kind_of_output(lib, protos):
    """The harness finds an output of every kind (guards against a parser that finds none)."""
    ctx = Ctx(lib, False)
    kinds = set()
    for f in protos:
        if not f.endswith("_f32") and not special(lib, f):
            kinds |= {k for k, _, _ in Call(ctx, f, protos[f]).meta}
    assert {"out_handle", "handle", "storage", "struct_in", "struct_out", "out_array",
            "out_one", "const_array", "len", "real", "enum"} <= kinds, kinds
    assert np.isfinite(1.0)


# A point whose base-frame position is finite while its Jacobian overflows (found by a
# random search: q, link, point in that link's frame).
OVERFLOW_CASES = {
    False: ([1.3649119707695476, -0.43970179224055306, 1.898771251529157, 0.501045937660427,
             0.7744913388116608, 0.08610048852967012, -0.7641272036976354], 5,
            [-5.74195515979588e+307, -1.5232083999490263e+308, -1.790564261638825e+308]),
    True: ([1.147179043757994, 1.6612330744612338, 0.6812265869539083, 0.771448929340893,
            -1.3450333821873284, -1.9044447440847532, -1.7377473903263203], 4,
           [-4.191412932389707e+37, 3.236946416155072e+38, -2.0503068022452678e+38]),
}


@pytest.mark.parametrize("f32", [False, True])
def test_point_jacobian_overflow_writes_nothing(lib, f32):
    """Issue 11's case: a point so far out that its position is finite but the Jacobian
    overflows gave EAPF_ERR_NUMERICAL after writing the position."""
    real = C.c_float if f32 else C.c_double
    s = "_f32" if f32 else ""
    qv, link, pv = OVERFLOW_CASES[f32]
    ctx = Ctx(lib, f32)
    q, point = (real * 7)(*qv), (real * 3)(*pv)
    fn = getattr(lib, "eapf_model_point_jacobian" + s)
    jac = (real * 21)()
    assert fn(ctx.model, q, 7, link, point, 3, None, 0, jac, 21) == STATUS["NUMERICAL"]
    pos, jac = (real * 3)(7, 7, 7), (real * 21)(*[7] * 21)
    assert fn(ctx.model, q, 7, link, point, 3, pos, 3, jac, 21) == STATUS["NUMERICAL"]
    assert list(pos) == [7] * 3 and list(jac) == [7] * 21
