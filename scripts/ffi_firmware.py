#!/usr/bin/env python3
"""The C ABI on the emulated Cortex-M4F: eapf-ffi's staticlib (no_std, f32 entry
points) linked by arm-none-eabi-gcc into C images for QEMU mps2-an386.

Subcommands (default: ``report``):

  run      build and run ``paper_loop.elf`` (ffi/firmware/main.c: the paper's scene
           streamed tick by tick, planner + computed torque vs the plant), print output
  nopanic  link ``nopanic.elf``: every exported symbol of the staticlib forced in
           (``--require-defined``, every function the header declares) with the shipped profile; the library's panic handler calls an
           undefined function, so the image links only if no panic path survives
  report   flash/RAM per image, then instructions (exact, QEMU trace) and stack
           high-water mark of one planner step, controller step and plant step (f32)

The staticlib is built with ``cargo build -p eapf-ffi --no-default-features
--target thumbv7em-none-eabihf --release`` and the firmware's shipped profile
(firmware/Cargo.toml: its opt-level, fat LTO, codegen-units 1, panic abort) through
CARGO_PROFILE_RELEASE_* variables. Instruction counting reuses ``scripts/firmware.py:measure_image``.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import firmware  # scripts/firmware.py

ROOT = Path(__file__).resolve().parent.parent

FW = ROOT / "ffi" / "firmware"
TARGET = "thumbv7em-none-eabihf"
OUT = ROOT / "build" / "ffi-firmware"
CFLAGS = ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16", "-Os",
          "-std=c99", "-Wall", "-Wextra", "-Werror", "-ffunction-sections", "-fdata-sections",
          "-DEAPF_NO_STD", f"-I{ROOT / 'ffi' / 'include'}"]
LDFLAGS = ["--specs=rdimon.specs", f"-T{FW / 'link.ld'}", "-Wl,--gc-sections",
           "-Wl,-z,noexecstack", "-Wl,--no-warn-rwx-segments"]
PANIC_SYMBOL = "eapf_ffi_panic_path_survived"
# Exports that still reach a panic path *inside eapf-core* (bounds-checked
# indexing the optimiser cannot prove in range), reported to the core's owners;
# left out of the forced set so the check holds for every other export. The
# firmware's control loop uses none of them.
CORE_PANICS: dict[str, str] = {}  # exports with a known panic path inside eapf-core (none)
PROFILE = {
    # The firmware's shipped opt-level (chosen by `scripts/firmware.py optlevels`).
    "CARGO_PROFILE_RELEASE_OPT_LEVEL": firmware.shipped_opt_level(),
    "CARGO_PROFILE_RELEASE_LTO": "fat",
    "CARGO_PROFILE_RELEASE_CODEGEN_UNITS": "1",
    "CARGO_PROFILE_RELEASE_PANIC": "abort",
    "CARGO_PROFILE_RELEASE_DEBUG": "false",
}


def target_dir() -> Path:
    env = os.environ.get("CARGO_TARGET_DIR")
    return Path(env) if env else ROOT / "target"


def staticlib(find_panics: bool = False) -> Path:
    """Builds (if needed) and returns the no_std staticlib."""
    cmd = ["cargo", "build", "--release", "-p", "eapf-ffi", "--lib", "--no-default-features",
           "--target", TARGET]
    env = {**os.environ, **PROFILE}
    if find_panics:
        cmd += ["--features", "find-panics"]
        env["CARGO_PROFILE_RELEASE_DEBUG"] = "true"
    r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        raise SystemExit("staticlib build failed")
    return target_dir() / TARGET / "release" / "libeapf.a"


def link(name: str, sources: list[Path], extra: list[str] | None = None,
         check: bool = True, find_panics: bool = False) -> subprocess.CompletedProcess:
    OUT.mkdir(parents=True, exist_ok=True)
    lib = staticlib(find_panics)
    cmd = (["arm-none-eabi-gcc"] + CFLAGS + [str(s) for s in sources] + LDFLAGS
           + (extra or []) + [str(lib), "-lm", "-o", str(OUT / name)])
    r = subprocess.run(cmd, capture_output=True, text=True)
    if check and r.returncode != 0:
        sys.stderr.write(r.stderr)
        raise SystemExit(f"link of {name} failed")
    return r


def build_loop() -> Path:
    link("paper_loop.elf", [FW / "startup.c", FW / "main.c"])
    return OUT / "paper_loop.elf"


def build_measure() -> Path:
    link("measure.elf", [FW / "startup.c", FW / "measure.c"])
    return OUT / "measure.elf"


HEADERS = (ROOT / "ffi" / "include" / "eapf.h", ROOT / "ffi" / "include" / "eapf_f32.h")


def exported_symbols(_lib: Path) -> list[str]:
    """Every function the headers declare for a no_std build (outside `#if
    defined(EAPF_STD)` blocks), `double` and `float`."""
    names = []
    for header in HEADERS:
        depth_std = 0
        for line in header.read_text().splitlines():
            if line.startswith("#if defined(EAPF_STD)"):
                depth_std += 1
            elif line.startswith("#endif") and depth_std:
                depth_std -= 1
            m = re.match(r"^[A-Za-z_][\w \*]*?\b(eapf_\w+)\(", line)
            if m and not depth_std:
                names.append(m.group(1))
    return sorted(set(names))


def cmd_run(_: argparse.Namespace) -> int:
    r = firmware.run_qemu(build_loop())
    sys.stdout.write(r.stdout)
    sys.stderr.write(r.stderr)
    return r.returncode


def nopanic() -> tuple[bool, int, str]:
    """(links, number of exports forced in, linker stderr)."""
    syms = [s for s in exported_symbols(staticlib()) if s not in CORE_PANICS]
    extra = [f"-Wl,--require-defined={s}" for s in syms]
    src = OUT / "nopanic_main.c"
    OUT.mkdir(parents=True, exist_ok=True)
    src.write_text("int main(void) { return 0; }\n")
    r = link("nopanic.elf", [FW / "startup.c", src], extra, check=False)
    return r.returncode == 0, len(syms), r.stderr


def cmd_nopanic(_: argparse.Namespace) -> int:
    ok, n, err = nopanic()
    if ok:
        print(f"nopanic: links with {n} exports forced in (no panic path)")
        for name, why in CORE_PANICS.items():
            print(f"  left out (panic path in eapf-core): {name}: {why}")
        return 0
    if PANIC_SYMBOL in err:
        print(f"nopanic: DOES NOT LINK ({PANIC_SYMBOL} referenced): panic paths survive")
        syms = [s for s in exported_symbols(staticlib()) if s not in CORE_PANICS]
        link("nopanic-find.elf", [FW / "startup.c", OUT / "nopanic_main.c"],
             [f"-Wl,--require-defined={s}" for s in syms], find_panics=True)
        for site in firmware.panic_sites(OUT / "nopanic-find.elf"):
            print(site)
        staticlib()  # leave the shipped library in place
    else:
        sys.stderr.write(err)
    return 1


def cmd_report(args: argparse.Namespace) -> int:
    loop = build_loop()
    meas = build_measure()
    ok, n, _ = nopanic()
    sizes = {name: firmware.text_size(OUT / name)
             for name in ("paper_loop.elf", "measure.elf", "nopanic.elf") if (OUT / name).exists()}
    print("Flash and RAM per image (arm-none-eabi-size, bytes; Rust: opt-level "
          f"{PROFILE['CARGO_PROFILE_RELEASE_OPT_LEVEL']}, fat LTO; "
          "C: -Os; newlib with float printf)")
    print(f"| {'image':<16} | {'text':>7} | {'data':>5} | {'bss':>6} |")
    print(f"|{'-' * 18}|{'-' * 9}|{'-' * 7}|{'-' * 8}|")
    for name, s in sizes.items():
        print(f"| {name:<16} | {s['text']:>7} | {s['data']:>5} | {s['bss']:>6} |")
    print(f"nopanic: {'links' if ok else 'DOES NOT LINK'} with all {n} exports forced in")
    rows = firmware.measure_image(meas)
    base = next(m for m in rows if m.entry == "empty")
    print()
    print("Per call, f32, QEMU Cortex-M4F (mps2-an386), the paper's scene, first three ticks "
          "from the start")
    print("instructions exact (harness `empty` subtracted); stack high-water mark below the "
          "caller, bytes (`empty` subtracted)")
    print(f"| {'call':<16} | {'tick':>4} | {'instructions':>12} | {'stack':>6} |")
    print(f"|{'-' * 18}|{'-' * 6}|{'-' * 14}|{'-' * 8}|")
    table = []
    counts: dict[str, int] = {}
    for m in rows:
        if m.entry == "empty":
            continue
        k = counts.get(m.entry, 0)
        counts[m.entry] = k + 1
        i = m.instructions - base.instructions
        s = m.stack - base.stack
        table.append({"call": m.entry, "tick": k, "instructions": i, "stack": s})
        print(f"| {m.entry:<16} | {k:>4} | {i:>12,} | {s:>6,} |")
    ticks = {}
    for row in table:
        if row["call"] in ("planner_step", "controller_step"):
            ticks[row["tick"]] = ticks.get(row["tick"], 0) + row["instructions"]
    for k, v in sorted(ticks.items()):
        print(f"control tick {k} (planner step + controller step): {v:,} instructions")
    r = firmware.run_qemu(meas)
    arena = [line.split()[1] for line in r.stdout.splitlines() if line.startswith("ARENA")]
    if arena:
        print(f"handles (model, scene, planner, controller, plant) in f32: {arena[0]} bytes of "
              "caller storage")
    if args.json:
        Path(args.json).write_text(json.dumps({"sizes": sizes, "nopanic_links": ok,
                                               "exports": n, "calls": table,
                                               "ticks": ticks}, indent=2))
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd")
    sub.add_parser("run")
    sub.add_parser("nopanic")
    rp = sub.add_parser("report")
    rp.add_argument("--json")
    args = ap.parse_args()
    if args.cmd is None:
        args = rp.parse_args([])
        args.cmd = "report"
    return {"run": cmd_run, "nopanic": cmd_nopanic, "report": cmd_report}[args.cmd](args)


if __name__ == "__main__":
    sys.exit(main())
