"""quern_plot.fig6: the seed's Fig. 6, forces in N (and over the clench force), their totals over
the own regions, each region's point as an offset from a reference so that shifts of a few mm
show, losses of contact marked, the control node, and with teeth the teeth's forces in N."""

import numpy as np
import pytest

from quern_plot import fig6
from quern_plot.regions import region_colours
from support import draw_figure, figure_texts
from transients import transients_run


def draw(run_dir, point="pierce"):
    return draw_figure(fig6.fig6_forces_and_points, run_dir, point, f"fig6_{point}.png")


def panel(fig, letter):
    return next(ax for ax in fig.axes if ax.get_title("left").startswith(f"({letter})"))


@pytest.mark.parametrize("frame, total, rows", [
    ("goat", "Σ F_y / clench", ["antero-post., + anterior", "vertical, + clench", "lateral, + right"]),
    ("F1", "Σ F_z / clench", ["lateral, + left", "antero-post., + posterior", "vertical, + clench"])])
def test_rows_follow_the_clench_axis_and_the_total_is_the_clench_force(frame, total, rows, goat_run, f1_run):
    fig, _ = draw(goat_run if frame == "goat" else f1_run)
    texts = figure_texts(fig)
    assert total in texts and any("total over all regions" in t for t in texts), texts
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    for k, row in enumerate(rows):
        assert f"Δp{'xyz'[k]}  [mm]\n{row}" in ylabels, (row, ylabels)
    # The clench-axis sum is the clench force (plus the synthetic run's 3 % ripple) in the clench.
    line = next(ln for ln in panel(fig, "b").get_lines() if ln.get_label() == total)
    x, y = (np.asarray(v) for v in line.get_data())
    static = (x > 0.2) & (x < 0.5)
    assert np.allclose(y[static], 1.0, atol=0.01), y[static][:5]


def test_forces_are_in_newtons_with_the_clench_ratio_beside_them(goat_run):
    fig, run = draw(goat_run)
    ax_a = panel(fig, "a")
    assert ax_a.get_ylabel() == "|F|  [N]"
    assert "|F| / clench force  [-]" in [ax.get_ylabel() for ax in fig.axes], "the twin axis"
    lj = region_colours(run.order)["LJ"]
    s = run.regions["LJ"]
    force = next(ln for ln in ax_a.get_lines() if ln.get_color() == lj).get_ydata()
    assert np.allclose(force, np.sqrt(s["Fx_N"] ** 2 + s["Fy_N"] ** 2 + s["Fz_N"] ** 2))


def test_points_are_offsets_from_the_end_of_the_first_phase(goat_run):
    # The synthetic RDA contact moves 4 mm forward (x), 1.5 mm up and 5 mm toward the midline (z)
    # over the side shift: the offsets show that, from the end of the static clench.
    fig, run = draw(goat_run)
    rda = region_colours(run.order)["RDA"]
    dx = next(ax for ax in fig.axes if ax.get_ylabel().startswith("Δpx"))
    line = next(ln for ln in dx.get_lines() if ln.get_color() == rda)
    t, d = (np.asarray(v, dtype=float) for v in line.get_data())
    assert np.allclose(d[t <= 0.5], 0.0, atol=1e-9), "zero through the clench"
    assert abs(d[-1] - 4.0) < 0.01, d[-1]
    assert "RDA from (50.0, -10.0, 24.0) mm, at the end of static clench" in line.get_label()


def test_a_fading_point_leaves_a_gap_and_its_force_stays_whole(base):
    run_dir, spiked = transients_run(base)
    for point in ("pierce", "seed"):
        fig, run = draw(run_dir, point)
        lda = region_colours(run.order)["LDA"]
        prefix = run.point_prefix
        ax_c = next(ax for ax in fig.axes if ax.get_ylabel().startswith(f"Δ{prefix}x  [mm]")
                    and any(ln.get_color() == lda for ln in ax.get_lines()))
        t, x = (np.asarray(v, dtype=float) for v in next(ln for ln in ax_c.get_lines()
                                                         if ln.get_color() == lda).get_data())
        s = run.regions["LDA"]
        at_spike = np.isin(np.round(t, 9), np.round(spiked, 9))
        assert at_spike.sum() == len(spiked) and np.all(np.isnan(x[at_spike])), \
            f"{point}: LDA's point should be masked where its force fades: {x[at_spike]}"
        assert np.all(np.isfinite(x[s["F_over_clench"] > 0.05])), f"{point}: masked where the force is solid"
        assert np.max(np.abs(np.diff(x[np.isfinite(x)]))) < 5.0, f"{point}: LDA's trace jumps"
        force = next(ln for ln in panel(fig, "a").get_lines() if ln.get_color() == lda).get_ydata()
        assert np.all(np.isfinite(force)) and len(force) == len(t), "the force curve keeps every output"


def test_losses_of_contact_are_marked_in_the_forces_and_the_points(goat_run):
    fig, run = draw(goat_run)
    colours = region_colours(run.order)
    for ax in (panel(fig, "a"), panel(fig, "c"), panel(fig, "d")):
        marked = {ln.get_markerfacecolor() for ln in ax.get_lines() if ln.get_marker() == "X"}
        drawn = {ln.get_color() for ln in ax.get_lines() if ln.get_marker() in (None, "None", "")}
        want = {colours["LDA"], colours["RJ"]} & drawn
        assert marked == want, (ax.get_title("left"), marked, want)
    assert "×: loses contact" in fig._suptitle.get_text()


def test_with_teeth_the_most_loaded_teeth_forces_are_drawn(human_run, goat_run):
    fig, run = draw(human_run)
    ax_f = panel(fig, "f")
    labels = [ln.get_label() for ln in ax_f.get_lines()]
    # The synthetic excursion ends on 43 (30 of 99), 46, 47, 48; the clench's molars 36/46, 37/47.
    assert {"T43", "T46", "T47", "T36", "T37"} <= set(labels), labels
    assert "lower bite (vertical)" in labels
    assert len([lab for lab in labels if lab.startswith("T")]) <= fig6.TOOTH_PANEL_MAX
    t43 = next(ln for ln in ax_f.get_lines() if ln.get_label() == "T43").get_ydata()
    assert np.nanmax(t43) > 50, "T43 carries its 30 % of a 360 N bite at the end, over 50 N"
    # A goat run has no teeth panel.
    goat, _ = draw(goat_run)
    assert not any(ax.get_title("left").startswith("(f)") for ax in goat.axes)
