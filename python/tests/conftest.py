"""Shared fixtures: the repository, the uvms command-line tool to cross-check against, and the
paper's robot at a random state."""

import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import uvms

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli() -> pathlib.Path:
    """The uvms tool: $UVMS_CLI (scripts/test.sh sets it; missing there is a failure), else
    build/uvms in the repository (skipped if not built: `pip install .` alone has no tool)."""
    given = os.environ.get("UVMS_CLI")
    if given:
        path = pathlib.Path(given)
        assert path.is_file(), f"UVMS_CLI={given} does not exist"
        return path
    path = REPO / "build" / "uvms"
    if not path.is_file():
        found = shutil.which("uvms")
        if not found:
            pytest.skip("the uvms tool is not built (cmake --build build), nor on PATH")
        path = pathlib.Path(found)
    return path


def run_cli(cli: pathlib.Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([str(cli), *args], capture_output=True, text=True, check=False)


def small_model() -> uvms.Model:
    """A second model of other sizes: one arm of five joints (tests/models)."""
    return uvms.load_model(str(REPO / "tests" / "models" / "single_arm_5dof.yaml"))


@pytest.fixture
def model() -> uvms.Model:
    return uvms.Model.default()


def random_state(model: uvms.Model, rng: np.random.Generator) -> uvms.State:
    """A state with the vehicle anywhere within 1 m, turned anyhow, moving, the joints anywhere."""
    s = uvms.State(model)
    s.r0 = rng.uniform(-1, 1, 3)
    q = rng.normal(size=4)
    s.q0 = q / np.linalg.norm(q)
    s.phi = rng.uniform(-np.pi, np.pi, model.njoints)
    s.zeta = np.concatenate(
        [rng.uniform(-0.3, 0.3, 3), rng.uniform(-0.5, 0.5, 3), rng.uniform(-1, 1, model.njoints)]
    )
    return s
