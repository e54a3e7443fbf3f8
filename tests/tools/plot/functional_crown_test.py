"""quern_plot.functional_crown: a functional-crown study folder's removed-material map. On a
synthetic unit cube crown (occlusal axis +z) with material removed at one top corner, the map
shows the top face only, seen from +z, with the marker on the corner that lost the most."""

import json
import os

import numpy as np
import pytest

from quern_plot import functional_crown
from quern_plot.errors import RunFolderError
from support import FigureCatcher, assert_png, run_plot

CUBE = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
                dtype=float)
# Outward-facing triangles: bottom (-z), top (+z), and the four sides.
CELLS = [[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5],
         [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]]


def write_study(folder, removed):
    os.makedirs(folder, exist_ok=True)
    lines = ["# vtk DataFile Version 3.0", "test", "ASCII", "DATASET POLYDATA", "POINTS 8 double"]
    lines += [" ".join(str(x) for x in p) for p in CUBE]
    lines += [f"POLYGONS {len(CELLS)} {4 * len(CELLS)}"] + ["3 " + " ".join(map(str, c)) for c in CELLS]
    lines += ["POINT_DATA 8", "SCALARS removed_mm double 1", "LOOKUP_TABLE default"]
    lines += [str(r) for r in removed]
    with open(os.path.join(folder, "carved_T46.vtk"), "w") as f:
        f.write("\n".join(lines) + "\n")
    summary = {"tooth": "T46", "carving": {"occlusal_axis": [0, 0, 1], "volume_removed_mm3": 0.1,
                                           "carved_vertices": 1, "vertices": 8}}
    with open(os.path.join(folder, "functional_crown.json"), "w") as f:
        json.dump(summary, f)


def test_the_map_shows_the_top_face_with_the_most_removed_where_it_was(tmp_path):
    removed = [0, 0, 0, 0, 0, 0, 0.4, 0]  # the top corner (1, 1, 1)
    write_study(str(tmp_path), removed)
    catcher = FigureCatcher()
    functional_crown.fig_removed_material(str(tmp_path), catcher, str(tmp_path / "map.png"))
    ax = catcher.figures[-1].axes[0]
    shaded = ax.collections[0]
    assert len(shaded.get_array()) == 2           # the top face's two triangles, not the sides
    u, v, _ = functional_crown.occlusal_basis([0, 0, 1])
    marker = ax.lines[-1]
    expected = (CUBE[6] @ u, CUBE[6] @ v)
    assert marker.get_xdata()[0] == pytest.approx(expected[0])
    assert marker.get_ydata()[0] == pytest.approx(expected[1])
    assert np.cross(u, v) @ np.array([0, 0, 1]) == pytest.approx(1.0)  # seen from the antagonist


def test_quern_plot_draws_a_study_folder(tmp_path):
    write_study(str(tmp_path), [0, 0, 0, 0, 0, 0, 0.4, 0])
    r = run_plot(str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert_png(str(tmp_path / "fig_removed_material.png"), "removed material", min_size=(400, 300))


def test_a_vtk_without_its_field_is_named(tmp_path):
    write_study(str(tmp_path), [0] * 8)
    path = tmp_path / "carved_T46.vtk"
    path.write_text(path.read_text().replace("removed_mm", "other"))
    with pytest.raises(RunFolderError, match="carved_T46.vtk"):
        functional_crown.read_legacy_vtk(str(path))
