"""Shared set-up of the quern module's tests: the source tree, the quern executable and short runs
of the shipped scenarios on coarse meshes (each case runs once per session)."""

import os
import subprocess
import sys

import pytest

SOURCE_DIR = os.environ.get("QUERN_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY = os.environ.get("QUERN_BINARY", os.path.join(SOURCE_DIR, "build", "quern"))
sys.path.insert(0, os.environ.get("QUERN_PYTHONPATH", os.path.join(SOURCE_DIR, "build", "python")))

import quern  # noqa: E402


def coarse(base, generator, recipe, name, duration_s):
    """A shipped scenario on a 1 mm mesh (rehab's coarse setting), cut short, two VTK frames."""
    return f"""
base: {SOURCE_DIR}/{base}
name: {name}
geometry: {{generator: {generator}, recipe: {SOURCE_DIR}/{recipe},
           recipe_overrides: {{edge_mm: 1.0}}}}
time: {{duration_s: {duration_s}}}
output: {{vtk_frames: 2}}
"""


# The goat study for 0.08 s: a clench, then the stroke.
SMALL_GOAT = coarse("scenarios/goat_grinding.yaml", "goat_jaw", "assets/goat/goat_jaw.yaml",
                    "small_goat", 0.08)
# The generated human jaw (FDI teeth: teeth, occlusion and guidance tables), short.
SMALL_HUMAN = coarse("scenarios/human_grinding.yaml", "human_jaw", "assets/human/human_jaw.yaml",
                     "small_human", 0.12)


def small(text, name):
    return quern.Scenario.from_string(text, name)


@pytest.fixture(scope="session")
def goat():
    return small(SMALL_GOAT, "small_goat.yaml")


@pytest.fixture(scope="session")
def human_file(tmp_path_factory):
    """The small human scenario as a file: `quern run` and quern.run read the same one."""
    path = tmp_path_factory.mktemp("human") / "small_human.yaml"
    path.write_text(SMALL_HUMAN)
    return path


@pytest.fixture(scope="session")
def human(human_file):
    return quern.Scenario.load(human_file)


@pytest.fixture(scope="session")
def human_cli_run(human_file):
    """`quern run` of the small human scenario: its run folder."""
    out = human_file.parent / "run"
    subprocess.run([BINARY, "run", str(human_file), "--out", str(out), "--threads", "1", "--quiet"],
                   check=True, capture_output=True)
    return out


@pytest.fixture(scope="session")
def human_memory_run(human):
    return quern.run(human, threads=1)
