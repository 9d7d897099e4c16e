"""Shared fixtures: the packaged FMUs in target/fmu (built by `cargo xtask package`)."""
import os
import pathlib
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
# HYDROARM_FMU_DIR points the tests at another folder of packaged FMUs.
FMU_DIR = pathlib.Path(os.environ.get("HYDROARM_FMU_DIR", ROOT / "target" / "fmu"))


def fmu_paths():
    return sorted(FMU_DIR.glob("*.fmu"))


def pytest_generate_tests(metafunc):
    if "fmu_path" in metafunc.fixturenames:
        paths = fmu_paths()
        assert paths, f"no .fmu files in {FMU_DIR}: run `cargo xtask package` first"
        metafunc.parametrize("fmu_path", paths, ids=[p.stem for p in paths])


@pytest.fixture
def unpacked(fmu_path, tmp_path):
    """The FMU unpacked into a temporary folder; returns (folder, modelIdentifier)."""
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(tmp_path)
    return tmp_path, fmu_path.stem


@pytest.fixture(scope="session")
def root():
    return ROOT
