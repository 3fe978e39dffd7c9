#!/usr/bin/env python3
"""Packs FMI 2.0 and FMI 3.0 FMUs from the eapf-fmu shared library.

For every model folder <md>/<Model>/ it writes <out>/<Model>.fmu; the layout
follows the description's fmiVersion:

    FMI 2.0 (modelDescription/<Model>/ -> build/fmus/<Model>.fmu)
    modelDescription.xml                 (the committed, generated file)
    binaries/linux64/<modelIdentifier>.so (the library, renamed)
    binaries/win64/<modelIdentifier>.dll  (with --win64-lib: the x86_64-pc-windows-gnu build)
    documentation/_main.html, diagram.svg (generated from the variable table)

    FMI 3.0 (modelDescription/fmi3/<Model>/ -> build/fmus/fmi3/<Model>.fmu)
    binaries/x86_64-linux/<id>.so, binaries/x86_64-windows/<id>.dll (platform tuples)
    documentation/index.html, diagram.svg

The archive is reproducible: entries in a fixed order, fixed timestamps
(1980-01-01), fixed permissions, deflate level 9. Usage:

    package_fmu.py --lib target/release/libeapf_fmu.so --docs build/fmus/docs \
        [--win64-lib target/x86_64-pc-windows-gnu/release/eapf_fmu.dll] \
        [--md modelDescription] [--out build/fmus] [--generated DIR]

With --generated DIR (freshly generated model descriptions) it fails when the
committed modelDescription.xml differs from the generated one.
"""
import argparse
import hashlib
import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

FIXED_TIME = (1980, 1, 1, 0, 0, 0)


def add(zf: zipfile.ZipFile, name: str, data: bytes, mode: int = 0o644) -> None:
    info = zipfile.ZipInfo(name, date_time=FIXED_TIME)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = (0o100000 | mode) << 16
    info.create_system = 3  # Unix, so the permissions are kept
    zf.writestr(info, data, compress_type=zipfile.ZIP_DEFLATED, compresslevel=9)


def pack(md_file: pathlib.Path, lib: pathlib.Path, docs: pathlib.Path, out: pathlib.Path,
         win64_lib: pathlib.Path | None = None) -> pathlib.Path:
    root = ET.parse(md_file).getroot()
    version = root.get("fmiVersion")
    layouts = {  # platform folders (linux, windows) and the documentation entry page
        "2.0": ("linux64", "win64", "_main.html"),
        "3.0": ("x86_64-linux", "x86_64-windows", "index.html"),
    }
    if version not in layouts:
        raise SystemExit(f"{md_file}: fmiVersion {version!r} is not 2.0 or 3.0")
    linux, windows, entry_page = layouts[version]
    cs = root.find("CoSimulation")
    if cs is None:
        raise SystemExit(f"{md_file}: no <CoSimulation>")
    ident = cs.get("modelIdentifier")
    if not ident or not ident.isidentifier():
        raise SystemExit(f"{md_file}: bad modelIdentifier {ident!r}")
    me = root.find("ModelExchange")
    if me is not None and me.get("modelIdentifier") != ident:
        raise SystemExit(f"{md_file}: <ModelExchange> and <CoSimulation> name different libraries")
    entries = [
        ("modelDescription.xml", md_file.read_bytes(), 0o644),
        (f"binaries/{linux}/{ident}.so", lib.read_bytes(), 0o755),
        (f"documentation/{entry_page}", (docs / ident / entry_page).read_bytes(), 0o644),
        ("documentation/diagram.svg", (docs / ident / "diagram.svg").read_bytes(), 0o644),
    ]
    if win64_lib is not None:
        entries.append((f"binaries/{windows}/{ident}.dll", win64_lib.read_bytes(), 0o755))
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{ident}.fmu"
    with zipfile.ZipFile(path, "w") as zf:
        for name, data, mode in sorted(entries):
            add(zf, name, data, mode)
    return path


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lib", required=True, type=pathlib.Path)
    ap.add_argument("--docs", required=True, type=pathlib.Path)
    ap.add_argument("--md", default=pathlib.Path("modelDescription"), type=pathlib.Path)
    ap.add_argument("--out", default=pathlib.Path("build/fmus"), type=pathlib.Path)
    ap.add_argument("--generated", type=pathlib.Path)
    ap.add_argument("--win64-lib", type=pathlib.Path, help="also ship this Windows x64 DLL")
    a = ap.parse_args()
    if not a.lib.is_file():
        raise SystemExit(f"no library at {a.lib}")
    if a.win64_lib is not None and not a.win64_lib.is_file():
        raise SystemExit(f"no Windows library at {a.win64_lib}")
    models = sorted(p for p in a.md.iterdir() if (p / "modelDescription.xml").is_file())
    if not models:
        raise SystemExit(f"no model descriptions under {a.md}")
    for m in models:
        md = m / "modelDescription.xml"
        if a.generated is not None:
            gen = a.generated / m.name / "modelDescription.xml"
            if not gen.is_file() or gen.read_bytes() != md.read_bytes():
                raise SystemExit(
                    f"{md} is out of date: run `cargo run -p eapf-fmu --bin write-model-descriptions`"
                )
        path = pack(md, a.lib, a.docs, a.out, a.win64_lib)
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
        print(f"{path}  sha256 {digest}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
