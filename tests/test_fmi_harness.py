"""The shared FMI master harness (scripts/fmi_harness.py) itself: the
validators it combines do reject a broken FMU (so the FMU tests' "no
problems" means something), and `open_slave` picks the class of the FMU's FMI
version."""

import zipfile

import pytest

pytest.importorskip("fmpy")
import fmi_harness  # noqa: E402  (scripts/fmi_harness.py)


def rewrite_xml(src, dst, edit):
    """A copy of the .fmu archive `src` with modelDescription.xml edited."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                edited = edit(text)
                assert edited != text, "the edit changed nothing"
                data = edited.encode()
            zout.writestr(item, data)


def test_both_validators_accept_the_plant_and_reject_a_broken_copy(fmu_dir, tmp_path):
    good = fmu_dir / "Gen3Plant.fmu"
    assert fmi_harness.validation_problems(good) == []
    for name, edit in [
        # A causality the standard does not have: a schema error.
        ("causality", lambda x: x.replace('causality="output"', 'causality="outward"', 1)),
        # An output that depends on a variable that does not exist (index past
        # the end of ModelVariables): a ModelStructure error.
        ("structure", lambda x: x.replace('<Unknown index="', '<Unknown index="9', 1)),
    ]:
        broken = tmp_path / name / "Gen3Plant.fmu"
        broken.parent.mkdir()
        rewrite_xml(good, broken, edit)
        problems = fmi_harness.validation_problems(broken)
        assert any(p.startswith("fmpy:") for p in problems), (name, problems)
        assert any(p.startswith("fmutool:") for p in problems), (name, problems)


def test_open_slave_picks_the_class_of_the_fmi_version(fmu_dir, tmp_path):
    with fmi_harness.open_slave(fmu_dir / "Gen3Plant.fmu", tmp_path / "two", "two") as s2:
        assert type(s2) is fmi_harness.Slave
        s2.start()
        s2.fmu.doStep(0.0, 1e-3)
        q2 = s2.get(fmi_harness.names("q"))
    with fmi_harness.open_slave(fmu_dir / "fmi3" / "Gen3Plant.fmu", tmp_path / "three", "three") as s3:
        assert type(s3) is fmi_harness.Slave3
        s3.start()
        s3.fmu.doStep(0.0, 1e-3)
        q3 = s3.get(["q"])
    assert q2.shape == q3.shape == (7,)
    assert (q2 == q3).all()  # the same library under both versions
    assert s2.errors() == [] and s3.errors() == []
