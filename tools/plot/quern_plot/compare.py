"""--compare (`quern compare`): cases overlaid, the first the reference. Regions keep their
colours of the single-run figures; each case has its line style (solid: the reference)."""

import math
import os

import numpy as np

from .errors import RunFolderError, warn
from .fig5 import end_of_phase_share
from .fig6 import reference_point
from .frame import COORDS
from .points import POINT_NAMES
from .regions import MAIN_REGIONS, MAX_PLOTTED_REGIONS, is_joint, region_colours
from .run_folder import Run
from .tables import force_magnitude
from .style import (bottom_margin, case_style, draw_phase_lines, finish_figure, label_phase_ends,
                    legend_height, legend_row, ordered_unique, pyplot, style_share_axes)

CASE_COLOURS = ["#4a4a4a", "#2a9d8f", "#e9a23b", "#7b5ea7", "#8ab17d", "#c8553d", "#5fa8d3", "#b5838d"]


def case_colour(k):
    return CASE_COLOURS[k % len(CASE_COLOURS)]


def case_names(runs):
    """Legend names: summary.json's scenario names; where two cases share one, their folders too."""
    names = [r.name for r in runs]
    out = []
    for k, (run, name) in enumerate(zip(runs, names)):
        if names.count(name) > 1:
            name = f"{name} ({os.path.normpath(run.dir)})"
        out.append(name if name not in out else f"{name} #{k + 1}")
    return out


def compare_regions(runs):
    """The regions to overlay: all of them, the reference's order first; with per-tooth models
    (over MAX_PLOTTED_REGIONS regions) those of LDA, RDA, LJ, RJ that every case has."""
    names = []
    for run in runs:
        names += [n for n in run.order if n not in names]
    if len(names) <= MAX_PLOTTED_REGIONS:
        return names
    common = [m for m in MAIN_REGIONS if all(m in run.regions for run in runs)]
    if common:
        return common
    everywhere = [n for n in runs[0].order if all(n in run.regions for run in runs)]
    warn(f"{len(names)} regions and none of {', '.join(MAIN_REGIONS)} in every case: "
         f"overlaying the first {min(len(everywhere), MAX_PLOTTED_REGIONS)} that every case has")
    return everywhere[:MAX_PLOTTED_REGIONS]


def region_handles(colours, regions):
    from matplotlib.lines import Line2D
    return [Line2D([], [], color=colours[r], lw=2.4, label=r) for r in regions]


def case_handles(names, lw=1.8):
    from matplotlib.lines import Line2D
    return [Line2D([], [], color="k", lw=lw, ls=case_style(k),
                   label=f"{n}  (reference)" if k == 0 else n) for k, n in enumerate(names)]


def other_phase_ends(runs):
    """[(case index, phase name, end)] of the other cases' phase ends where the reference has none."""
    ref_ends = [end for _, end in runs[0].phases]
    return [(k, name, end) for k, run in enumerate(runs[1:], start=1) for name, end in run.phases
            if 0.0 < end < 0.999 and all(abs(end - e) > 1e-3 for e in ref_ends)]


def draw_case_phase_lines(ax, runs, names, label=True):
    """The reference's phase ends (named over their spans with label), then the other cases'
    where they differ, in the case's line style (with label: named at the top, inside)."""
    draw_phase_lines(ax, runs[0], label=label)
    for k, name, end in other_phase_ends(runs):
        ax.axvline(end, color="0.5", ls=case_style(k), lw=1.1, zorder=1)
        if label:
            ax.text(end, 0.98, f" {name.replace('_', ' ')} ends ({names[k]})",
                    transform=ax.get_xaxis_transform(), ha="left", va="top", fontsize=8, color="0.3")


def check_frames(runs):
    ref = runs[0].frame
    for run in runs[1:]:
        f = run.frame
        if (f.vertical, f.lateral, f.ap, f.vertical_sign, f.lateral_sign, f.ap_sign) != \
                (ref.vertical, ref.lateral, ref.ap, ref.vertical_sign, ref.lateral_sign, ref.ap_sign):
            warn(f"{run.dir}: not in the frame of {runs[0].dir}; coordinates are labelled in the "
                 f"reference's frame")


def compare_fig5_vertical_shares(runs, names, plt, colours, regions, out_path):
    legends = [("region (colour)", region_handles(colours, regions), len(regions)),
               ("case (line style)", case_handles(names), 1)]
    fig = plt.figure(figsize=(12, 6.6 + legend_height(legends, 12)), dpi=110)
    fig.subplots_adjust(left=0.08, right=0.97, top=1 - 0.75 / fig.get_figheight(),
                        bottom=bottom_margin(fig, legends))
    ax = fig.add_subplot()
    for k, run in enumerate(runs):
        for r in regions:
            s = run.regions.get(r)
            if s is not None:
                ax.plot(s["t_dimless"], s["vertical_share_pct"], color=colours[r], ls=case_style(k),
                        lw=2.1 if k == 0 else 1.8, zorder=3 if k == 0 else 2)
    draw_case_phase_lines(ax, runs, names)
    style_share_axes(ax)
    ax.set_title(f"{len(runs)} cases: percentage distribution of the vertical components "
                 f"(seed Fig. 5)", fontsize=12, pad=22)
    legend_row(fig, legends)
    fig.savefig(out_path)
    plt.close(fig)


def compare_fig6_forces(runs, names, plt, colours, regions, out_path):
    ref = runs[0]
    frame = ref.frame
    check_frames(runs)
    joints = []
    for run in runs:
        joints += [r for r in run.order if is_joint(r) and r not in joints]
    prefix = ref.point_prefix
    point_name = POINT_NAMES[ref.point_name]
    shown = regions + [j for j in joints if j not in regions]
    legends = [("region (colour)", region_handles(colours, shown), len(shown)),
               ("case (line style)", case_handles(names), 1)]
    fig = plt.figure(figsize=(12, 11.4 + legend_height(legends, 12)), dpi=100)
    gs = fig.add_gridspec(2, 1, height_ratios=[3.6, 6.6], hspace=0.16, left=0.09, right=0.97,
                          top=1 - 0.8 / fig.get_figheight(), bottom=bottom_margin(fig, legends))

    ax_a = fig.add_subplot(gs[0])
    # Over each case's clench force; in N when a case has no clench springs (muscle-driven).
    over_clench = all(run.clench_N for run in runs)
    for k, run in enumerate(runs):
        for r in regions:
            s = run.regions.get(r)
            if s is not None:
                F = s["F_over_clench"] if over_clench else force_magnitude(s)
                ax_a.plot(s["t_dimless"], F, color=colours[r], ls=case_style(k),
                          lw=2.1 if k == 0 else 1.8, zorder=3 if k == 0 else 2)
    ax_a.set_ylabel("|F| / clench force  [-]" if over_clench else "|F|  [N]  (no clench springs)")
    ax_a.set_title("(a) resultant contact force per region", fontsize=11, loc="left")
    lo, hi = ax_a.get_ylim()
    ax_a.set_ylim(min(lo, 0), hi * 1.08)

    # (b) each joint's point as an offset from where it starts in the reference: the cases'
    # shifts of a few mm stay visible beside the joints' far-apart positions.
    starts = {r: reference_point(ref, r, ref.point(r)) if r in ref.regions else None for r in joints}
    block = gs[1].subgridspec(3, 1, hspace=0.1)
    axes = [ax_a]
    for row, coord in enumerate(COORDS):
        ax = fig.add_subplot(block[row], sharex=ax_a)
        axes.append(ax)
        for k, run in enumerate(runs):
            for r in joints:
                s = run.regions.get(r)
                if s is not None and starts[r] is not None:
                    ax.plot(s["t_dimless"], s[f"{prefix}{coord}_mm"] - starts[r][row], color=colours[r],
                            ls=case_style(k), lw=2.1 if k == 0 else 1.8, zorder=3 if k == 0 else 2)
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_ylabel(f"Δ{prefix}{coord}  [mm]\n{frame.short(row)}", fontsize=9.5)
        if row == 0:
            where = "; ".join(f"{r} ({', '.join(f'{v:.1f}' for v in p[:3])}) mm"
                              for r, p in starts.items() if p is not None)
            when = next((p[3] for p in starts.values() if p is not None), "")
            ax.set_title(f"(b) joints' {point_name}s: offset from {names[0]} {when}"
                         + (f": {where}" if where else ""), fontsize=10.5, loc="left")
            if not joints:
                ax.text(0.5, 0.5, "no joint regions", transform=ax.transAxes, ha="center",
                        va="center", color="0.4")
        if row < 2:
            ax.tick_params(labelbottom=False)
        else:
            ax.set_xlabel("dimensionless time t / T  [-]")
    for ax in axes:
        draw_case_phase_lines(ax, runs, names, label=False)
        ax.grid(True, alpha=0.3)
        ax.set_xlim(0, 1)
    label_phase_ends(ax_a, ref)
    for k, name, end in other_phase_ends(runs):
        ax_a.text(end, 0.98, f" {name.replace('_', ' ')} ends ({names[k]})",
                  transform=ax_a.get_xaxis_transform(), ha="left", va="top", fontsize=8, color="0.3")
    finish_figure(plt, fig, legends, f"{len(runs)} cases: dimensionless resultant contact forces and the "
                  f"joints' {point_name}s (seed Fig. 6; --point {ref.point_name})", out_path, 13)


def phase_share(run, phase, region):
    """The region's share at the end of the phase named `phase` (end_of_phase_share), or None if the
    run has no such phase or region."""
    for record in run.phase_records:
        if record[0] == phase and region in run.regions:
            return end_of_phase_share(run, record, region)
    return None


def compare_shares_by_phase(runs, names, plt, regions, out_path):
    """Grouped bars: each region's share at the end of each phase, one colour per case."""
    from matplotlib.patches import Patch
    from matplotlib.ticker import PercentFormatter

    phases = []
    for run in runs:
        phases += [name for name, _, _ in run.phase_records if name not in phases]
    if not phases:
        warn("no case has phases in its summary.json: the bar chart of shares by phase is empty")
    n = max(len(phases), 1)
    ncols = min(n, 3)
    nrows = math.ceil(n / ncols)
    K = len(runs)
    panel_w = max(4.6, 0.9 + len(regions) * (0.32 * K + 0.45))
    handles = [Patch(facecolor=case_colour(k), edgecolor="0.2", lw=0.5,
                     label=f"{nm}  (reference)" if k == 0 else nm) for k, nm in enumerate(names)]
    legends = [("case (colour)", handles, 1 if K <= 3 else 2)]
    fig_w = max(9.0, ncols * panel_w + 1.0)
    fig = plt.figure(figsize=(fig_w, nrows * 4.4 + legend_height(legends, fig_w) + 1.3), dpi=110)
    # Panel titles get a second line naming the cases without the phase.
    two_lines = any(all(name != phase for name, _, _ in run.phase_records) for run in runs for phase in phases)
    gs = fig.add_gridspec(nrows, ncols, hspace=0.5 if two_lines else 0.4, wspace=0.12, left=0.07,
                          right=0.98, top=1 - (1.0 if two_lines else 0.8) / fig.get_figheight(),
                          bottom=bottom_margin(fig, legends, below_axes=0.45))
    width = 0.8 / K
    x = np.arange(len(regions))
    values = {(p, k, r): phase_share(run, p, r)
              for p in phases for k, run in enumerate(runs) for r in regions}
    finite = [v for v in values.values() if v is not None]
    top = max(finite + [10.0])
    bottom = min(finite + [0.0])
    axes = []
    for i, phase in enumerate(phases):
        ax = fig.add_subplot(gs[i // ncols, i % ncols], sharey=axes[0] if axes else None)
        axes.append(ax)
        missing = []
        for k, run in enumerate(runs):
            if all(name != phase for name, _, _ in run.phase_records):
                missing.append(names[k])
                continue
            v = np.array([values[(phase, k, r)] if values[(phase, k, r)] is not None else math.nan
                          for r in regions])
            bars = ax.bar(x + (k - (K - 1) / 2) * width, np.nan_to_num(v), width * 0.92,
                          color=case_colour(k), edgecolor="0.2", lw=0.5, zorder=3)
            if len(regions) * K <= 24:
                labels = [f"{u:.0f}" if math.isfinite(u) else "–" for u in v]
                ax.bar_label(bars, labels=labels, padding=2, fontsize=8, color="0.2")
        ends = [run.phase_end(phase) for run in runs]
        known = ordered_unique([f"{e:.2f}" for e in ends if e is not None])
        title = phase.replace("_", " ")
        if len(known) == 1:
            title += f"  (end, t/T = {known[0]})"
        elif known:   # case by case, in the legend's order
            title += f"  (ends at t/T = {' / '.join(f'{e:.2f}' if e is not None else '–' for e in ends)})"
        if missing:
            title += "\nnot in " + ", ".join(missing)
        ax.set_title(title, fontsize=11)
        ax.set_xticks(x, regions)
        ax.set_xlim(-0.5, len(regions) - 0.5)
        ax.axhline(0, color="k", lw=0.6)
        ax.grid(True, axis="y", alpha=0.3, zorder=0)
        ax.yaxis.set_major_formatter(PercentFormatter(decimals=0))
        if i % ncols == 0:
            ax.set_ylabel("vertical share at the end of the phase  [%]")
        else:
            ax.tick_params(labelleft=False)
    if axes:
        axes[0].set_ylim(min(bottom * 1.15, 0), top * 1.15)
    else:
        ax = fig.add_subplot(gs[0, 0])
        ax.axis("off")
        ax.text(0.5, 0.5, "no phases in the cases' summary.json", ha="center", va="center",
                color="0.4", transform=ax.transAxes)
    finish_figure(plt, fig, legends, f"{K} cases: each region's share of the vertical contact force at "
                  f"the end of each phase (summary.json)", out_path)


def compare_runs(run_dirs, out_dir, point):
    """--compare: read every case first (a malformed one stops before anything is written)."""
    runs = []
    for d in run_dirs:
        if not os.path.isdir(d):
            raise RunFolderError(f"{d}: not a directory")
        runs.append(Run(d, point=point, case=True))
    os.makedirs(out_dir, exist_ok=True)
    plt = pyplot()
    names = case_names(runs)
    regions = compare_regions(runs)
    everything = []
    for run in runs:
        everything += [n for n in run.order if n not in everything]
    colours = region_colours(everything)
    written = []
    for name, draw in (("compare_fig5_vertical_shares.png", compare_fig5_vertical_shares),
                       ("compare_fig6_forces.png", compare_fig6_forces)):
        path = os.path.join(out_dir, name)
        draw(runs, names, plt, colours, regions, path)
        written.append(path)
    path = os.path.join(out_dir, "compare_shares_by_phase.png")
    compare_shares_by_phase(runs, names, plt, regions, path)
    written.append(path)
    return written
