"""The package as users get it: the abi3 wheel (one for CPython >= 3.9) with the stubs and
py.typed, stubs that name exactly what the compiled module has, docstrings on every public
object, and the exception hierarchy."""

import ast
import zipfile
from pathlib import Path

import eapf
from eapf import _eapf

ROOT = Path(__file__).resolve().parent.parent
STUB = ROOT / "python" / "eapf" / "_eapf.pyi"


def stub_names():
    tree = ast.parse(STUB.read_text())
    names = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    members.add(item.target.id)
            names[node.name] = members
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = None
        elif isinstance(node, ast.AnnAssign) and node.target.id not in ("Array",):
            names[node.target.id] = None
    return names


def test_stubs_name_exactly_the_compiled_api():
    stubs = stub_names()
    runtime = {n for n in dir(_eapf) if not n.startswith("_") or n == "__version__"}
    assert set(stubs) == runtime
    for cls, members in stubs.items():
        if members is None:
            continue
        obj = getattr(_eapf, cls)
        public = {m for m in dir(obj) if not m.startswith("_")}
        assert members - {"__init__", "__len__", "__int__"} == public, cls


def test_every_public_object_has_a_docstring():
    for name in eapf.__all__:
        obj = getattr(eapf, name)
        if callable(obj) or isinstance(obj, type):
            assert obj.__doc__ and obj.__doc__.strip(), name
    for cls in (eapf.Model, eapf.Planner, eapf.Obstacle, eapf.Plant, eapf.Trajectory):
        for m in dir(cls):
            if not m.startswith("_"):
                assert getattr(cls, m).__doc__, f"{cls.__name__}.{m}"


def test_exception_hierarchy():
    assert issubclass(eapf.NonFiniteError, eapf.InputError)
    assert issubclass(eapf.InputError, ValueError) and issubclass(eapf.InputError, eapf.EapfError)
    assert issubclass(eapf.DTypeError, TypeError)
    assert issubclass(eapf.NotPositiveDefiniteError, ArithmeticError)
    assert issubclass(eapf.InvalidStateError, RuntimeError)
    for name in eapf.errors.__all__:
        assert issubclass(getattr(eapf, name), eapf.EapfError)


def test_the_installed_package_is_the_abi3_wheel_with_the_stubs():
    """scripts/setup.sh builds the wheel into python/target/wheels and installs it: the
    tests run against what users install, not the source tree."""
    wheels = list((ROOT / "python" / "target" / "wheels").glob("eapf-*.whl"))
    assert len(wheels) == 1
    assert "-cp39-abi3-" in wheels[0].name  # one wheel for every CPython >= 3.9
    names = zipfile.ZipFile(wheels[0]).namelist()
    for f in ("eapf/__init__.py", "eapf/py.typed", "eapf/_eapf.pyi", "eapf/sweep.py",
              "eapf/fmu.py", "eapf/config.py", "eapf/errors.py"):
        assert f in names, f
    assert any(n.startswith("eapf/_eapf") and n.endswith(".so") for n in names)
    installed = Path(eapf.__file__).resolve()
    assert "site-packages" in installed.parts and (installed.parent / "py.typed").exists()
