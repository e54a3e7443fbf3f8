"""quern_plot.fig4: the seed's Fig. 4, each region's trace where its contact is (the pierce
point by default, the centroid or the seed's action point as options, named on the figure), in
the occlusal, frontal and sagittal views, over the upper jaw's surfaces; on real runs, every drawn
point of a contacting region lies within 2 mm of that region's surface."""

import fnmatch
import json
import os
import subprocess

import numpy as np
import pytest

import synthetic
from quern_plot import fig4
from quern_plot.regions import region_colours
from support import SOURCE_DIR, assert_png, draw_figure, run_plot
from transients import transients_run


def draw(run_dir, point="pierce"):
    """(figure, Run) of fig 4 drawn in-process."""
    return draw_figure(fig4.fig4_contact_points, run_dir, point, f"fig4_{point}.png")


def traces(fig, run, view):
    """{region: (u, v)} of the traces (the 1.8-wide lines) drawn in a view (0, 1, 2)."""
    colours = region_colours(run.order)
    out = {}
    for r in run.plotted_regions():
        lines = [ln for ln in fig.axes[view].get_lines()
                 if ln.get_color() == colours[r] and ln.get_linewidth() == 1.8]
        if lines:
            out[r] = tuple(np.asarray(d, dtype=float) for d in lines[0].get_data())
    return out


def drawn_points(fig, run):
    """{region: (3, n) points} from the occlusal view (antero-posterior, lateral) and the frontal
    view (lateral, vertical): what the figure shows, in world coordinates."""
    f = run.frame
    occlusal, frontal = traces(fig, run, 0), traces(fig, run, 1)
    out = {}
    for r, (u, v) in occlusal.items():
        P = np.full((3, len(u)), np.nan)
        P[f.ap], P[f.lateral] = u, v
        fu, fv = frontal[r]
        assert np.allclose(fu, v, equal_nan=True), f"{r}: the views disagree on the lateral coordinate"
        P[f.vertical] = fv
        out[r] = P
    return out


@pytest.mark.parametrize("frame, want", [
    ("goat", [("x antero-posterior [mm]  (+ anterior)", "z lateral [mm]  (+ right)", "occlusal view, from below"),
              ("z lateral [mm]  (+ right)", "y vertical [mm]  (+ clench direction)", "frontal view, from behind"),
              ("x antero-posterior [mm]  (+ anterior)", "y vertical [mm]  (+ clench direction)",
               "sagittal view, from the subject's right")]),
    ("F1", [("y antero-posterior [mm]  (+ posterior)", "x lateral [mm]  (+ left)", "occlusal view, from below"),
            ("x lateral [mm]  (+ left)", "z vertical [mm]  (+ clench direction)", "frontal view, from the front"),
            ("y antero-posterior [mm]  (+ posterior)", "z vertical [mm]  (+ clench direction)",
             "sagittal view, from the subject's left")])])
def test_three_views_follow_the_clench_axis(frame, want, goat_run, f1_run):
    fig, _ = draw(goat_run if frame == "goat" else f1_run)
    for ax, (xlabel, ylabel, side) in zip(fig.axes[:3], want):
        assert (ax.get_xlabel(), ax.get_ylabel()) == (xlabel, ylabel), ax.get_title()
        assert side in ax.get_title(), f"{frame}: title {ax.get_title()!r} should say {side!r}"


def test_the_f1_frame_run_draws_without_a_warning(f1_run):
    proc = run_plot(f1_run)
    assert proc.returncode == 0 and not proc.stderr.strip(), proc.stderr


@pytest.mark.parametrize("point, prefix, words", [
    ("pierce", "p", "pierce point: where the central axis of the region's resultant meets the region's surface"),
    ("centroid", "c", "contact centroid: the normal-force-weighted centroid"),
    ("seed", "a", "action point: the seed's action point, the point of the central axis nearest the origin "
                  "(not on the jaw in general)")])
def test_each_point_choice_is_drawn_and_named_on_the_figure(point, prefix, words, goat_run):
    fig, run = draw(goat_run, point)
    title = fig._suptitle.get_text()
    assert f"--point {point}" in title and words in title, title
    f = run.frame
    for r, (u, v) in traces(fig, run, 0).items():
        s = run.regions[r]
        shown = np.isfinite(u)
        assert np.allclose(u[shown], s[f"{prefix}{'xyz'[f.ap]}_mm"][shown]), f"{point}: {r} is not its {prefix}*_mm"
        assert np.allclose(v[shown], s[f"{prefix}{'xyz'[f.lateral]}_mm"][shown])
    # The origin matters only to the seed's action point.
    texts = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert ("origin" in texts) == (point == "seed"), texts


def test_the_last_traced_point_before_a_loss_of_contact_is_marked(goat_run):
    fig, run = draw(goat_run)
    colours = region_colours(run.order)
    crosses = {ln.get_markerfacecolor(): ln for ln in fig.axes[0].get_lines() if ln.get_marker() == "X"}
    assert set(crosses) == {colours["LDA"], colours["RJ"]}, "LDA and RJ lose contact, LJ and RDA do not"
    u, _ = traces(fig, run, 0)["RJ"]
    assert np.isclose(np.ravel(crosses[colours["RJ"]].get_xdata())[0], u[np.isfinite(u)][-1])
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "loses contact" in legend, legend


def test_traces_leave_a_gap_where_the_force_fades(base):
    # LDA's last outputs (under 0.4 % of the clench) have points 30 mm off: masked, with no arrow
    # from them and the end marker on the last solid point.
    run_dir, spiked = transients_run(base)
    for point, prefix in (("pierce", "p"), ("seed", "a")):
        fig, run = draw(run_dir, point)
        lda = region_colours(run.order)["LDA"]
        occlusal = fig.axes[0]
        trace = next(ln for ln in occlusal.get_lines() if ln.get_color() == lda and ln.get_linewidth() == 1.8)
        u = np.asarray(trace.get_xdata(), dtype=float)
        at_spike = np.isin(np.round(run.regions["LDA"]["t_dimless"], 9), np.round(spiked, 9))
        assert np.all(np.isnan(u[at_spike])), f"{point}: LDA's trace should be masked where its force fades"
        assert np.max(np.abs(np.diff(u[np.isfinite(u)]))) < 5.0, f"{point}: LDA's trace jumps"
        end = next(ln for ln in occlusal.get_lines() if ln.get_marker() == "s" and ln.get_markeredgecolor() == lda)
        assert abs(float(np.ravel(end.get_xdata())[0]) - u[np.isfinite(u)][-1]) < 1e-9
        h = run.frame.occlusal_view()[0]
        spiked_u = run.regions["LDA"][f"{prefix}{'xyz'[h]}_mm"][at_spike]
        arrows = np.vstack([q.get_offsets() for q in occlusal.collections if hasattr(q, "U")])
        assert not np.any(np.isclose(arrows[:, 0][:, None], spiked_u[None, :], atol=1e-6)), \
            f"{point}: an arrow starts at a masked point"


def test_the_upper_jaws_surfaces_are_drawn_from_the_first_frame(goat_run, tmp_path):
    framed = tmp_path / "framed"
    import shutil
    shutil.copytree(goat_run, framed, ignore=shutil.ignore_patterns("*.png"))
    os.makedirs(framed / "contacts")
    upper = np.array([[60.0, -45, -24], [61, -45, -24], [0, 14, -42]])
    lower = np.array([[60.0, -47, -24], [0, 12, -42]])
    synthetic.write_vtp_frame(str(framed / "contacts" / "frame_00000.vtp"),
                              [(upper, [0, 0, 2]), (lower, [0, 2])], jaws=[0, 1])
    fig, _ = draw(str(framed))
    clouds = [c for c in fig.axes[0].collections if not hasattr(c, "U")]
    assert len(clouds) == 1 and len(clouds[0].get_offsets()) == 3, "the three upper nodes only"
    assert "upper jaw's contact surfaces" in [t.get_text() for t in fig.legends[0].get_texts()]
    fig, _ = draw(goat_run)   # no contacts/: no surfaces, no warning
    assert not [c for c in fig.axes[0].collections if not hasattr(c, "U")]


# ----------------------------------------------------------------------------------------------
# On real runs: the drawn points lie on the jaw.

# The pierce point lies on the region's upper surface (exactly: a point of one of its
# triangles); the contact centroid is the force-weighted mean of contact points spread over the
# region, on a curved patch a little inside it (the goat's RDA: up to 1.8 mm from its surface).
# 2 mm is the bound: a point drawn on a jaw must be on the jaw. The seed's action point
# is not, by tens of mm: the same check must fail for it, or it tests nothing.
ON_THE_JAW_MM = 2.0


def region_labels(summary, region):
    """The label ids of a reported region: its patterns (scenario.report_regions), else the label
    of its own name."""
    labels = summary["model"]["labels"]
    patterns = (summary["scenario"].get("report_regions") or {}).get(region, [region])
    return [i for i, name in enumerate(labels) if any(fnmatch.fnmatchcase(name, p) for p in patterns)]


def surface_distance(frame_path, ids):
    """A function: the distance [mm] from a point to the surfaces of the given labels (both jaws,
    at the frame's time), by VTK's exact point-to-triangle distance."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(frame_path)
    reader.Update()
    poly = reader.GetOutput()
    keep = np.isin(vtk_to_numpy(poly.GetCellData().GetArray("region_id")), ids)
    cells = vtk.vtkIdTypeArray()
    for k in np.flatnonzero(keep):
        cells.InsertNextValue(int(k))
    selection = vtk.vtkSelectionNode()
    selection.SetFieldType(vtk.vtkSelectionNode.CELL)
    selection.SetContentType(vtk.vtkSelectionNode.INDICES)
    selection.SetSelectionList(cells)
    chosen = vtk.vtkSelection()
    chosen.AddNode(selection)
    extract = vtk.vtkExtractSelection()
    extract.SetInputData(0, poly)
    extract.SetInputData(1, chosen)
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputConnection(extract.GetOutputPort())
    surface.Update()
    distance = vtk.vtkImplicitPolyDataDistance()
    distance.SetInput(surface.GetOutput())
    return lambda p: abs(distance.EvaluateFunction(*map(float, p)))


def farthest_drawn_points(run_dir, point):
    """{region: the largest distance [mm] of a drawn point of the region, while in contact, from
    the region's surface}, over the output times that have a contacts/ frame."""
    fig, run = draw(run_dir, point)
    points = drawn_points(fig, run)
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    from quern_plot.vtk_frames import frames
    worst = {r: 0.0 for r in points}
    checked = 0
    for time_s, path in frames(os.path.join(run_dir, "contacts")):
        for r, P in points.items():
            s = run.regions[r]
            k = int(np.argmin(np.abs(s["time_s"] - time_s)))
            if abs(s["time_s"][k] - time_s) > 1e-9 or s["contact_nodes"][k] <= 0 or not np.all(np.isfinite(P[:, k])):
                continue
            worst[r] = max(worst[r], surface_distance(path, region_labels(summary, r))(P[:, k]))
            checked += 1
    assert checked >= 20, f"{run_dir}: only {checked} drawn points at frame times"
    return worst


@pytest.fixture(scope="module")
def real_runs(quern_binary, tmp_path_factory):
    """The goat study at 1 mm spacing (the shipped goat_grinding's phases, 10 frames) and the
    human grinding run, run by `quern run`."""
    out = tmp_path_factory.mktemp("real")
    goat_yaml = out / "goat_coarse.yaml"
    goat_yaml.write_text(f"base: {SOURCE_DIR}/tests/scenarios/data/goat_small.yaml\nname: goat_coarse\n"
                         "time: {duration_s: 0.4, output_interval_s: 0.004}\noutput: {vtk_frames: 10}\n")
    runs = {}
    for name, scenario in (("goat", str(goat_yaml)), ("human", f"{SOURCE_DIR}/scenarios/human_grinding.yaml")):
        runs[name] = str(out / name)
        proc = subprocess.run([quern_binary, "run", scenario, "--out", runs[name], "--quiet"],
                              capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr
    return runs


@pytest.mark.parametrize("run", ["goat", "human"])
@pytest.mark.parametrize("point", ["pierce", "centroid"])
def test_every_drawn_point_of_a_contacting_region_lies_on_its_surface(real_runs, run, point):
    worst = farthest_drawn_points(real_runs[run], point)
    assert set(worst) == {"LDA", "RDA", "LJ", "RJ"}
    off = {r: round(d, 2) for r, d in worst.items() if d > ON_THE_JAW_MM}
    assert not off, f"{run}, --point {point}: drawn points over {ON_THE_JAW_MM} mm from their surface: {off}"


def test_the_seeds_action_point_is_not_on_the_jaw(real_runs):
    worst = farthest_drawn_points(real_runs["goat"], "seed")
    assert max(worst.values()) > 10 * ON_THE_JAW_MM, worst


def test_the_real_runs_figures_are_drawn(real_runs):
    for run_dir in real_runs.values():
        proc = run_plot(run_dir)
        assert proc.returncode == 0, proc.stderr
        assert_png(os.path.join(run_dir, "fig4_action_points.png"), run_dir)
