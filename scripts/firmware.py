#!/usr/bin/env python3
"""Build and run the eapf-core firmware on QEMU's Cortex-M4F (mps2-an386).

Subcommands (default: ``report``):

  values   run the ``values`` image and print its records (inputs and results, hex bits)
  nopanic  build the ``nopanic`` image in the shipped profile; if it does not link,
           rebuild it with a plain panic handler and name every surviving panic
           call site (objdump + addr2line), exit 1
  report   print flash per image, then per entry of the firmware's ENTRIES table the
           exact instruction count and stack high-water mark in f32 and f64
           (``--opt-level`` measures another opt-level than the shipped one)
  optlevels  the size-versus-speed table behind the shipped opt-level: flash and
           f32/f64 instruction counts per entry at opt-level s and 3 side by side

Instruction counts: the ``measure`` image brackets each call with the
``eapf_mark_begin``/``eapf_mark_end`` markers; QEMU runs it one instruction per
translation block (``-singlestep -icount shift=0 -d exec,nochain``), the trace is
streamed through a FIFO (never written to disk) and the lines between the two
markers are counted. The ``empty`` row (markers around an empty closure) is the
harness overhead and is subtracted. Counts are instructions, not cycles (QEMU does
not model timing); they are exact and repeatable for one binary.

Any image that defines the two marker symbols and prints
``MEASURE <id> <entry> <ty> <stack bytes>`` lines (ids in call order) can be
measured the same way (``measure_image``), e.g. a C image linking the staticlib.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FIRMWARE = ROOT / "firmware"
TARGET = "thumbv7em-none-eabihf"
QEMU = [
    "qemu-system-arm", "-cpu", "cortex-m4", "-machine", "mps2-an386", "-nographic",
    "-semihosting-config", "enable=on,target=native",
]
TIMEOUT_S = 60
PANIC_SYMBOL = "eapf_firmware_panic_path_survived"
# Functions that only panic (mangled names): a branch to one is a panic call site.
PANICKY = re.compile(r"panicking|rust_begin_unwind|unwrap_failed|expect_failed|"
                     r"assert_failed|slice_index|str_index|len_mismatch_fail")


# opt-level the images are built with; None: the shipped profile of firmware/Cargo.toml.
OPT_LEVEL: str | None = None


def shipped_opt_level() -> str:
    """The opt-level of the shipped profile (`[profile.release]` of firmware/Cargo.toml)."""
    text = (FIRMWARE / "Cargo.toml").read_text()
    m = re.search(r"\[profile\.release\][^\[]*?\nopt-level\s*=\s*\"?([0-3sz])\"?", text)
    if m is None:
        raise SystemExit("firmware/Cargo.toml: no opt-level in [profile.release]")
    return m.group(1)


def target_dir() -> Path:
    """The firmware's cargo target dir (CARGO_TARGET_DIR if set, else firmware/target);
    images of a non-shipped opt-level go to a subdirectory of it."""
    env = os.environ.get("CARGO_TARGET_DIR")
    base = Path(env) if env else FIRMWARE / "target"
    return base / f"opt-{OPT_LEVEL}" if OPT_LEVEL is not None else base


def image(name: str) -> Path:
    return target_dir() / TARGET / "release" / name


def cargo_build(bins: list[str], features: list[str] | None = None,
                check: bool = True) -> subprocess.CompletedProcess:
    cmd = ["cargo", "build", "--release"]
    for b in bins:
        cmd += ["--bin", b]
    if features:
        cmd += ["--features", ",".join(features)]
    env = dict(os.environ)
    if OPT_LEVEL is not None:
        env["CARGO_PROFILE_RELEASE_OPT_LEVEL"] = OPT_LEVEL
        env["CARGO_TARGET_DIR"] = str(target_dir())
    r = subprocess.run(cmd, cwd=FIRMWARE, capture_output=True, text=True, env=env)
    if check and r.returncode != 0:
        sys.stderr.write(r.stderr)
        raise SystemExit(f"firmware build failed: {' '.join(cmd)}")
    return r


def run_qemu(elf: Path, extra: list[str] | None = None) -> subprocess.CompletedProcess:
    """Runs an image to completion (exit code of debug::exit), bounded by `timeout`."""
    cmd = ["timeout", str(TIMEOUT_S)] + QEMU + (extra or []) + ["-kernel", str(elf)]
    return subprocess.run(cmd, capture_output=True, text=True)


def symbol_address(elf: Path, name: str) -> int:
    out = subprocess.run(["arm-none-eabi-nm", str(elf)], capture_output=True, text=True,
                         check=True).stdout
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[2] == name:
            return int(parts[0], 16) & ~1  # Thumb bit
    raise SystemExit(f"{elf.name}: no symbol {name}")


def text_size(elf: Path) -> dict[str, int]:
    out = subprocess.run(["arm-none-eabi-size", str(elf)], capture_output=True, text=True,
                         check=True).stdout.splitlines()
    text, data, bss = (int(x) for x in out[1].split()[:3])
    return {"text": text, "data": data, "bss": bss}


@dataclass
class Measurement:
    id: int
    entry: str
    ty: str
    stack: int
    instructions: int | None = None


def _count_trace(fifo: str, begin: int, end: int, result: dict) -> None:
    """Reads the QEMU exec trace from `fifo`; records the line numbers of every
    first instruction of the begin and end markers, in order."""
    pat = re.compile(rb"\[[0-9a-f]{8}/(%08x|%08x)/" % (begin, end))
    begin_tag = b"%08x" % begin
    events: list[tuple[str, int]] = []
    lines = 0
    carry = b""
    with open(fifo, "rb", buffering=0) as f:
        while True:
            chunk = f.read(1 << 22)
            if not chunk:
                break
            buf = carry + chunk
            cut = buf.rfind(b"\n") + 1
            buf, carry = buf[:cut], buf[cut:]
            pos = 0
            for m in pat.finditer(buf):
                lines += buf.count(b"\n", pos, m.start())
                pos = m.start()
                events.append(("b" if m.group(1) == begin_tag else "e", lines))
            lines += buf.count(b"\n", pos)
    result["events"] = events
    result["lines"] = lines


def measure_image(elf: Path) -> list[Measurement]:
    """Runs `elf` twice: plainly for the MEASURE records (stack), and under the
    one-instruction-per-block trace for the instruction counts."""
    r = run_qemu(elf)
    if r.returncode != 0:
        raise SystemExit(f"{elf.name} failed ({r.returncode}):\n{r.stdout}{r.stderr}")
    rows = []
    for line in r.stdout.splitlines():
        w = line.split()
        if w and w[0] == "MEASURE":
            rows.append(Measurement(int(w[1]), w[2], w[3], int(w[4])))
    begin = symbol_address(elf, "eapf_mark_begin")
    end = symbol_address(elf, "eapf_mark_end")
    with tempfile.TemporaryDirectory() as tmp:
        fifo = os.path.join(tmp, "trace")
        os.mkfifo(fifo)
        result: dict = {}
        reader = threading.Thread(target=_count_trace, args=(fifo, begin, end, result))
        reader.start()
        t = run_qemu(elf, ["-singlestep", "-icount", "shift=0", "-d", "exec,nochain",
                           "-D", fifo])
        if t.returncode != 0:
            # Unblock the reader if QEMU never opened the FIFO.
            with open(fifo, "wb"):
                pass
        reader.join()
    if t.returncode != 0:
        raise SystemExit(f"{elf.name} failed under trace ({t.returncode}): {t.stderr}")
    events = result["events"]
    pairs = []
    it = iter(events)
    for kind, line in it:
        if kind != "b":
            raise SystemExit("trace: end marker without begin")
        kind2, line2 = next(it, ("?", 0))
        if kind2 != "e":
            raise SystemExit("trace: begin marker without end")
        pairs.append(line2 - line)
    if len(pairs) != len(rows):
        raise SystemExit(f"trace: {len(pairs)} marker pairs for {len(rows)} MEASURE records")
    for row, n in zip(sorted(rows, key=lambda m: m.id), pairs):
        row.instructions = n
    return rows


def cmd_values(_: argparse.Namespace) -> int:
    cargo_build(["values"])
    r = run_qemu(image("values"))
    sys.stdout.write(r.stdout)
    sys.stderr.write(r.stderr)
    return r.returncode


def panic_sites(elf: Path) -> list[str]:
    """Source chains (innermost first) of every branch to a panic function."""
    dis = subprocess.run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", str(elf)],
                         capture_output=True, text=True, check=True).stdout
    call = re.compile(r"^\s*([0-9a-f]+):\s+(?:bl|b|b\.w|blx)\s+[0-9a-f]+ <([^>]*)>")
    current = ""
    addrs = []
    for line in dis.splitlines():
        if line.endswith(">:"):
            current = line
            continue
        m = call.match(line)
        if m and PANICKY.search(m.group(2)) and not PANICKY.search(current):
            addrs.append(m.group(1))
    sites = []
    for a in addrs:
        out = subprocess.run(["arm-none-eabi-addr2line", "-e", str(elf), "-i", "-f", "-C",
                              "0x" + a], capture_output=True, text=True).stdout.splitlines()
        frames = [f"{fn}  {re.sub(r'^.*/registry/src/[^/]+/', '', loc)}"
                  for fn, loc in zip(out[0::2], out[1::2])]
        sites.append(f"0x{a}:\n    " + "\n    ".join(frames))
    return sites


def cmd_nopanic(_: argparse.Namespace) -> int:
    r = cargo_build(["nopanic"], check=False)
    if r.returncode == 0:
        q = run_qemu(image("nopanic"))
        print(f"nopanic: links (no panic path in the shipped profile); runs: exit {q.returncode}")
        return 0 if q.returncode == 0 else 1
    if PANIC_SYMBOL not in r.stderr:
        sys.stderr.write(r.stderr)
        print("nopanic: build failed for another reason")
        return 2
    print(f"nopanic: DOES NOT LINK ({PANIC_SYMBOL} referenced): panic paths survive")
    cargo_build(["nopanic"], features=["find-panics"])
    for s in panic_sites(image("nopanic")):
        print(s)
    return 1


def current_opt_level() -> str:
    return OPT_LEVEL if OPT_LEVEL is not None else shipped_opt_level()


def collect(print_tables: bool = True) -> dict:
    """Builds the images at the current opt-level, measures them and returns the
    figures (printing the flash and per-entry tables when `print_tables`)."""
    out = print if print_tables else (lambda *a, **k: None)
    cargo_build(["values", "measure"])
    np = cargo_build(["nopanic"], check=False)
    out(f"Flash per image (arm-none-eabi-size, bytes; profile release: opt-level "
        f"{current_opt_level()}, fat LTO, codegen-units 1, panic abort)")
    out(f"| {'image':<36} | {'text':>7} | {'data':>5} | {'bss':>5} |")
    out(f"|{'-' * 38}|{'-' * 9}|{'-' * 7}|{'-' * 7}|")
    notes = {
        "values": "values (all entries, f32+f64, fmt)",
        "measure": "measure (all entries, f32+f64, fmt)",
        "nopanic": "nopanic (all entries, f32+f64)",
        "nopanic-f32": "nopanic (all entries, f32 only)",
        "nopanic-f64": "nopanic (all entries, f64 only)",
    }
    sizes = {}
    for name in ("values", "measure"):
        sizes[name] = text_size(image(name))
    if np.returncode == 0:
        sizes["nopanic"] = text_size(image("nopanic"))
        for key, feature in (("nopanic-f32", "skip-f64"), ("nopanic-f64", "skip-f32")):
            cargo_build(["nopanic"], features=[feature])
            sizes[key] = text_size(image("nopanic"))
        cargo_build(["nopanic"])  # leave the shipped image in place
    for name, what in notes.items():
        s = sizes.get(name)
        if s is None:
            out(f"| {what:<36} | {'no link: panic paths, see nopanic':>23} |")
        else:
            out(f"| {what:<36} | {s['text']:>7} | {s['data']:>5} | {s['bss']:>5} |")
    out("(text of the images with integer formatting includes core::fmt; no float "
          "formatting is linked: results are printed as hex bits)")
    rows = measure_image(image("measure"))
    by = {(m.entry, m.ty): m for m in rows}
    base = {ty: by[("empty", ty)] for ty in ("f32", "f64")}
    out()
    out("Per call on QEMU Cortex-M4F (mps2-an386), Gen3 at the paper's goal "
          "configuration, fresh workspace per call")
    out("instructions: exact, harness overhead (`empty` row) subtracted; stack: high-water "
          "mark in bytes below the probe frame, `empty` overhead subtracted")
    head = (f"| {'entry':<22} | {'instr f32':>10} | {'instr f64':>10} | {'f64/f32':>7} "
            f"| {'stack f32':>9} | {'stack f64':>9} |")
    out(head)
    out("|" + "|".join("-" * (len(c)) for c in head.split("|")[1:-1]) + "|")
    table = []
    for m in rows:
        if m.ty != "f32" or m.entry == "empty":
            continue
        d = by[(m.entry, "f64")]
        i32 = m.instructions - base["f32"].instructions
        i64 = d.instructions - base["f64"].instructions
        s32 = m.stack - base["f32"].stack
        s64 = d.stack - base["f64"].stack
        table.append({"entry": m.entry, "instructions_f32": i32, "instructions_f64": i64,
                      "stack_f32": s32, "stack_f64": s64})
        out(f"| {m.entry:<22} | {i32:>10,} | {i64:>10,} | {i64 / i32:>7.2f} "
              f"| {s32:>9,} | {s64:>9,} |")
    out(f"harness overhead (empty row): f32 {base['f32'].instructions} instr, "
          f"{base['f32'].stack} B; f64 {base['f64'].instructions} instr, {base['f64'].stack} B")
    return {
        "opt_level": current_opt_level(), "sizes": sizes,
        "nopanic_links": np.returncode == 0, "entries": table,
        "overhead": {ty: {"instructions": b.instructions, "stack": b.stack}
                     for ty, b in base.items()},
    }


def cmd_report(args: argparse.Namespace) -> int:
    global OPT_LEVEL
    if args.opt_level is not None and args.opt_level != shipped_opt_level():
        OPT_LEVEL = args.opt_level
    figures = collect()
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=2))
    return 0


def cmd_optlevels(args: argparse.Namespace) -> int:
    """Flash and instruction counts at opt-level s and 3, side by side."""
    global OPT_LEVEL
    shipped = shipped_opt_level()
    figures = {}
    for level in ("s", "3"):
        OPT_LEVEL = None if level == shipped else level
        print(f"measuring opt-level {level} ...", file=sys.stderr, flush=True)
        figures[level] = collect(print_tables=False)
    OPT_LEVEL = None
    s, o3 = figures["s"], figures["3"]
    print(f"Size versus speed on QEMU Cortex-M4F (shipped: opt-level {shipped}; fat LTO, "
          "codegen-units 1, panic abort)")
    print()
    print(f"| {'image (text bytes)':<36} | {'opt s':>8} | {'opt 3':>8} | {'3 / s':>6} |")
    print(f"|{'-' * 38}|{'-' * 10}|{'-' * 10}|{'-' * 8}|")
    for key, what in (("nopanic", "all entries, f32 + f64"), ("nopanic-f32", "all entries, f32 only"),
                      ("nopanic-f64", "all entries, f64 only")):
        a, b = s["sizes"].get(key), o3["sizes"].get(key)
        if a and b:
            print(f"| {what:<36} | {a['text']:>8,} | {b['text']:>8,} | {b['text'] / a['text']:>6.2f} |")
    print()
    head = (f"| {'entry (instructions)':<22} | {'f32 s':>9} | {'f32 3':>9} | {'3 / s':>5} "
            f"| {'f64 s':>10} | {'f64 3':>10} | {'3 / s':>5} | {'stack f32 s / 3':>15} |")
    print(head)
    print("|" + "|".join("-" * (len(c)) for c in head.split("|")[1:-1]) + "|")
    by3 = {e["entry"]: e for e in o3["entries"]}
    for e in s["entries"]:
        f = by3[e["entry"]]
        a32, b32, a64, b64 = (e["instructions_f32"], f["instructions_f32"],
                              e["instructions_f64"], f["instructions_f64"])
        print(f"| {e['entry']:<22} | {a32:>9,} | {b32:>9,} | {b32 / a32:>5.2f} "
              f"| {a64:>10,} | {b64:>10,} | {b64 / a64:>5.2f} "
              f"| {e['stack_f32']:>7,} / {f['stack_f32']:<5,} |")
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=2))
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd")
    sub.add_parser("values")
    sub.add_parser("nopanic")
    rp = sub.add_parser("report")
    rp.add_argument("--json", help="also write the figures to this file")
    rp.add_argument("--opt-level", choices=["0", "1", "2", "3", "s", "z"],
                    help="measure this opt-level instead of the shipped one")
    op = sub.add_parser("optlevels")
    op.add_argument("--json", help="also write the figures to this file")
    args = ap.parse_args()
    if args.cmd is None:
        args = rp.parse_args([])
        args.cmd = "report"
    return {"values": cmd_values, "nopanic": cmd_nopanic, "report": cmd_report,
            "optlevels": cmd_optlevels}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
