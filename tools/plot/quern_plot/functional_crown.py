"""A functional-crown study folder (quern rehab with `carve:`, docs/outputs.md): the material
removed from the crown, per vertex (carved_T##.vtk, field removed_mm), seen along the occlusal
axis (functional_crown.json) onto the carved occlusal table, with where the most was removed."""

import json
import os

import numpy as np

from .errors import RunFolderError


def is_functional_crown(folder):
    return os.path.isfile(os.path.join(folder, "functional_crown.json"))


def read_legacy_vtk(path):
    """(points Nx3, triangles Mx3, removed_mm N) of the ASCII PolyData the study writes."""
    try:
        with open(path) as f:
            words = f.read().split()
    except OSError as e:
        raise RunFolderError(f"{path}: {e.strerror}")
    try:
        k = words.index("POINTS")
        n = int(words[k + 1])
        points = np.array(words[k + 3:k + 3 + 3 * n], dtype=float).reshape(n, 3)
        k = words.index("POLYGONS")
        m = int(words[k + 1])
        cells = np.array(words[k + 3:k + 3 + 4 * m], dtype=int).reshape(m, 4)[:, 1:]
        k = words.index("removed_mm")
        start = words.index("default", k) + 1
        removed = np.array(words[start:start + n], dtype=float)
    except (ValueError, IndexError):
        raise RunFolderError(f"{path}: not the study's VTK PolyData with removed_mm")
    if len(removed) != n:
        raise RunFolderError(f"{path}: removed_mm has {len(removed)} values for {n} points")
    return points, cells, removed


def occlusal_basis(axis):
    """Two unit vectors across the occlusal axis (a right-handed view from the antagonist)."""
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    helper = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(helper, a)
    u /= np.linalg.norm(u)
    return u, np.cross(a, u), a


def axis_text(w):
    """A direction as its components, rounded: (0, -1, 0)."""
    return "(" + ", ".join(f"{x:.2g}" if abs(x) > 1e-9 else "0" for x in w) + ")"


def fig_removed_material(folder, plt, path):
    """The occlusal table's triangles (those facing the antagonist) coloured by the mean material
    removed at their corners, the most marked where it was."""
    with open(os.path.join(folder, "functional_crown.json")) as f:
        summary = json.load(f)
    tooth = summary["tooth"]
    points, cells, removed = read_legacy_vtk(os.path.join(folder, f"carved_{tooth}.vtk"))
    u, v, a = occlusal_basis(summary["carving"]["occlusal_axis"])
    normals = np.cross(points[cells[:, 1]] - points[cells[:, 0]], points[cells[:, 2]] - points[cells[:, 0]])
    facing = normals @ a > 0
    xy = np.column_stack([points @ u, points @ v])
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    shade = ax.tripcolor(xy[:, 0], xy[:, 1], cells[facing], facecolors=removed[cells[facing]].mean(axis=1),
                         cmap="viridis", edgecolors="none")
    ax.triplot(xy[:, 0], xy[:, 1], cells[facing], color="0.5", linewidth=0.2)
    fig.colorbar(shade, ax=ax, label="material removed, mean of each triangle's corners (mm)")
    k = int(np.argmax(removed))
    if removed[k] > 0:
        ax.plot(xy[k, 0], xy[k, 1], "r+", markersize=14, markeredgewidth=2)
        ax.annotate(f"most: {removed[k]:.3f} mm", (xy[k, 0], xy[k, 1]), textcoords="offset points",
                    xytext=(-40, -22), color="red", ha="right")
    c = summary["carving"]
    ax.set_title(f"{tooth} carved along the motion: {c['volume_removed_mm3']:.2f} mm³ from "
                 f"{c['carved_vertices']} of {c['vertices']} vertices\n"
                 f"its occlusal table seen from the antagonist", fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlabel(f"along {axis_text(u)} of the scan's frame (mm)")
    ax.set_ylabel(f"along {axis_text(v)} of the scan's frame (mm)")
    fig.savefig(path, dpi=150, bbox_inches="tight")
    plt.close(fig)
    return path
