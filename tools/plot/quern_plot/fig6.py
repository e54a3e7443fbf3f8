"""Fig. 6 of the seed: the regions' resultant forces through time (in N and over the clench
force), their totals, where each region's contact point goes (offsets from where it starts, so
that shifts of a few mm show), the control node's motion and, with teeth, the teeth's forces."""

import numpy as np

from .fig5 import mark_losses
from .frame import COORDS
from .points import POINT_NAMES, contact_losses, last_traced_before, traced_point
from .regions import EXTRA_COLOURS, is_joint, own_regions
from .style import draw_phase_lines
from .tables import force_magnitude

TOOTH_PANEL_SHARE_PCT = 10.0   # teeth drawn in (f): at least this share of their jaw's bite
TOOTH_PANEL_MAX = 8


def summed_over_regions(run, regions, axis=(0.0, 1.0, 0.0)):
    """Per output time: sum of |F| and of F along the clench axis over the regions, in N (NaN
    fields count as 0)."""
    times = np.unique(np.concatenate([run.regions[r]["t_dimless"] for r in regions]))
    times = times[np.isfinite(times)]
    mag, vert = np.zeros_like(times), np.zeros_like(times)
    for r in regions:
        s = run.regions[r]
        i = np.searchsorted(times, s["t_dimless"])
        ok = np.isfinite(s["t_dimless"])
        F = force_magnitude(s)
        np.add.at(mag, i[ok], np.nan_to_num(F[ok]))
        along = axis[0] * s["Fx_N"] + axis[1] * s["Fy_N"] + axis[2] * s["Fz_N"]
        np.add.at(vert, i[ok], np.nan_to_num(along[ok]))
    return times, mag, vert


def panel_forces(ax, run, colours, regions):
    """(a) |F| per region in N, with |F| / clench on the right axis; × where contact is lost."""
    for r in regions:
        s = run.regions[r]
        F = force_magnitude(s)
        ax.plot(s["t_dimless"], F, color=colours[r], lw=2, label=r)
        mark_losses(ax, run, r, colours[r], F)
    ax.set_ylabel("|F|  [N]")
    ax.set_title("(a) resultant contact force per region, joints and arches", fontsize=11, loc="left")
    ax.legend(fontsize=9, ncol=2)
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, 0), hi * 1.08)
    if run.clench_N:
        right = ax.twinx()
        right.set_ylim(*(np.array(ax.get_ylim()) / run.clench_N))
        right.set_ylabel("|F| / clench force  [-]")


def panel_totals(ax, run, frame):
    """(b) totals over the own regions (no union of teeth counted on top of its teeth): the sum
    of magnitudes and the sum along the clench axis; with pose.csv also |sum F|, which shows how
    much the regions' lateral components cancel. Over the clench force, or in N without clench
    springs (a muscle-driven run)."""
    own, own_note = own_regions(run.order)
    t, mag, vert = summed_over_regions(run, own, frame.axis)
    scale, unit = (run.clench_N, " / clench") if run.clench_N else (1.0, "")
    ax.plot(t, mag / scale, color="k", lw=2, label=f"Σ |F|{unit}")
    ax.plot(t, vert / scale, color="k", lw=1.5, ls="--", label=f"Σ {frame.vertical_name()}{unit}")
    if run.pose is not None and all(f"contact_F{c}_N" in run.pose for c in "xyz"):
        p = run.pose
        total = force_magnitude(p, "contact_")
        ax.plot(p["t_dimless"], total / scale, color="tab:green", lw=1.5, ls=":",
                label=f"|Σ F|{unit} (pose.csv)")
    ax.set_ylabel("total / clench force  [-]" if run.clench_N else "total  [N]  (no clench springs)")
    clench = f", clench {run.clench_N:.0f} N" if run.clench_N else ""
    where = "all regions" if own_note == "all regions" else f"own regions ({own_note.split(';')[0]})"
    ax.set_title(f"(b) total over {where}{clench}", fontsize=11, loc="left")
    ax.legend(fontsize=9)
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, 0), hi * 1.08)


def reference_point(run, region, points=None):
    """(x, y, z, label) the offsets are taken from: the region's drawn point at the end of the
    first phase (a clench settled: the seed's shifts are from there), else its first traced
    point; None if it has none."""
    P = np.vstack(points if points is not None else traced_point(run, region))
    t = run.regions[region]["t_dimless"]
    ok = np.all(np.isfinite(P), axis=0)
    if not ok.any():
        return None
    if len(run.phases) > 1:
        name, end = run.phases[0]
        before = np.flatnonzero(ok & (t <= end + 1e-9))
        if before.size:
            return (*P[:, before[-1]], f"at the end of {name.replace('_', ' ')}")
    return (*P[:, np.flatnonzero(ok)[0]], "where it starts")


def panel_offsets(fig, cell, run, colours, group, letter, what, sharex):
    """(c), (d): each coordinate of the drawn point as an offset from reference_point, one row per
    coordinate; the legend gives each region's reference."""
    frame = run.frame
    prefix = run.point_prefix
    block = cell.subgridspec(3, 1, hspace=0.12)
    axes, refs = [], {r: reference_point(run, r) for r in group}
    for row, coord in enumerate(COORDS):
        ax = fig.add_subplot(block[row], sharex=sharex)
        axes.append(ax)
        for r in group:
            P, p0 = traced_point(run, r), refs[r]
            if p0 is None:
                ax.plot([], [], color=colours[r], lw=2, label=f"{r} (no {POINT_NAMES[run.point_name]})")
                continue
            t, d = run.regions[r]["t_dimless"], P[row] - p0[row]
            ax.plot(t, d, color=colours[r], lw=2,
                    label=f"{r} from ({', '.join(f'{v:.1f}' for v in p0[:3])}) mm, {p0[3]}")
            for k in contact_losses(run, r):
                at = last_traced_before(P, k)
                if at is not None:
                    ax.plot(t[at], d[at], "X", ms=9, color=colours[r], mfc=colours[r], mec="k", mew=0.7, zorder=5)
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_ylabel(f"Δ{prefix}{coord}  [mm]\n{frame.short(row)}", fontsize=9.5)
        if row == 0:
            ax.set_title(f"({letter}) {POINT_NAMES[run.point_name]}, {what}: offset from a reference",
                         fontsize=11, loc="left")
            if group:
                ax.legend(fontsize=8.5, ncol=1, loc="best", framealpha=0.7)
            else:
                ax.text(0.5, 0.5, f"no {what} regions", transform=ax.transAxes, ha="center",
                        va="center", color="0.4")
    return axes


def panel_control_node(ax, run, frame, half=False):
    """(e) control-node displacement: the side shift that drives the run."""
    p = run.pose
    # Lateral solid (the side shift), antero-posterior dashed, vertical dotted.
    for i, style in ((frame.lateral, "-"), (frame.ap, "--"), (frame.vertical, ":")):
        c = COORDS[i]
        if f"dNC{c}_mm" in p:
            ax.plot(p["t_dimless"], p[f"dNC{c}_mm"], color="k", ls=style, lw=1.6,
                    label=f"dNC{c} ({frame.short(i)})")
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_ylabel("displacement  [mm]")
    ax.set_title("(e) control node NC displacement (pose.csv)", fontsize=11, loc="left")
    ax.legend(fontsize=8.5 if half else 9, ncol=1 if half else 3)


def loaded_teeth(run):
    """The lower teeth whose share reaches TOOTH_PANEL_SHARE_PCT, largest peak first (at most
    TOOTH_PANEL_MAX), or the upper ones when the run has no lower teeth."""
    share = run.teeth["share"]
    lower = [n for n in share if n // 10 in (3, 4)] or list(share)
    # Shares of a bite under 1 % of the clench force are of nothing (the engine's kFindingLoad):
    # the first output, when an incisor may carry a tenth of a newton's worth.
    loaded = np.ones(len(run.teeth["time_s"]), dtype=bool)
    rec = (run.occlusion or {}).get("lower")
    if rec is not None and run.clench_N:
        bite = np.interp(run.teeth["time_s"], rec["time_s"], np.nan_to_num(rec["bite_N"]))
        loaded = bite >= 0.01 * run.clench_N
    peaks = {n: float(np.nanmax(np.where(loaded, share[n], np.nan))) if np.isfinite(share[n][loaded]).any()
             else 0.0 for n in lower}
    chosen = [n for n in sorted(peaks, key=lambda n: -peaks[n]) if peaks[n] >= TOOTH_PANEL_SHARE_PCT]
    return chosen[:TOOTH_PANEL_MAX]


def panel_teeth(ax, run):
    """(f) the most loaded teeth's |F| in N (teeth.csv), and the lower bite (occlusion.csv)."""
    teeth = loaded_teeth(run)
    t = run.teeth["t_dimless"]
    for k, n in enumerate(sorted(teeth)):
        F = run.teeth["force"].get(n)
        if F is not None:
            ax.plot(t, F, color=EXTRA_COLOURS[k % len(EXTRA_COLOURS)], lw=1.8, label=f"T{n}")
    rec = (run.occlusion or {}).get("lower")
    if rec is not None:
        ax.plot(rec["t_dimless"], rec["bite_N"], color="k", lw=1.4, ls="--", label="lower bite (vertical)")
    ax.set_ylabel("force  [N]")
    ax.set_title(f"(f) tooth forces |F| (teeth.csv): teeth reaching {TOOTH_PANEL_SHARE_PCT:g} % of the bite",
                 fontsize=11, loc="left")
    if teeth or rec is not None:
        lo, hi = ax.get_ylim()
        ax.set_ylim(min(lo, 0), hi * 1.4)   # headroom for the legend above the curves
        ax.legend(fontsize=8, ncol=5, loc="upper center", columnspacing=1.0, handlelength=1.6)
    else:
        ax.text(0.5, 0.5, "no tooth carries 10 % of the bite", transform=ax.transAxes,
                ha="center", va="center", color="0.4")


def fig6_forces_and_points(run, plt, colours, regions, out_path):
    have_pose = run.pose is not None and any(f"dNC{c}_mm" in run.pose for c in "xyz")
    have_teeth = run.teeth is not None and bool(run.teeth["force"])
    rows = [1.4, 2.4] + ([0.9] if have_pose or have_teeth else [])
    fig = plt.figure(figsize=(13, 3.0 * sum(rows) + 1.2), dpi=100)
    gs = fig.add_gridspec(len(rows), 2, height_ratios=rows, hspace=0.28, wspace=0.22)
    frame = run.frame
    ax_a = fig.add_subplot(gs[0, 0])
    panel_forces(ax_a, run, colours, regions)
    ax_b = fig.add_subplot(gs[0, 1], sharex=ax_a)
    panel_totals(ax_b, run, frame)
    arches = [r for r in regions if not is_joint(r)]
    joints = [r for r in regions if is_joint(r)]
    axes_cd = panel_offsets(fig, gs[1, 0], run, colours, arches, "c", "dental arches", ax_a) + \
        panel_offsets(fig, gs[1, 1], run, colours, joints, "d", "joints", ax_a)
    bottom = []
    if have_pose:
        bottom.append(fig.add_subplot(gs[2, :] if not have_teeth else gs[2, 0], sharex=ax_a))
        panel_control_node(bottom[-1], run, frame, half=have_teeth)
    if have_teeth:
        bottom.append(fig.add_subplot(gs[2, 1] if have_pose else gs[2, :], sharex=ax_a))
        panel_teeth(bottom[-1], run)
    bottom_row = set(axes_cd[2::3]) | set(bottom)
    for ax in [ax_a, ax_b] + axes_cd + bottom:
        draw_phase_lines(ax, run, label=False)
        ax.grid(True, alpha=0.3)
        ax.set_xlim(0, 1)
        if ax in bottom_row:
            ax.set_xlabel("dimensionless time t / T  [-]")
        elif ax not in (ax_a, ax_b):   # (a, b) keep tick labels: the gap below them is free
            ax.tick_params(labelbottom=False)
    # Phase names once, over the two top panels.
    for ax in (ax_a, ax_b):
        for name, end in run.phases:
            if 0 < end < 0.999:
                ax.text(end, 0.98, f" {name.replace('_', ' ')} ends", transform=ax.get_xaxis_transform(),
                        ha="left", va="top", fontsize=8, color="0.3")
    fig.suptitle(f"{run.name}: resultant contact forces and where each region's "
                 f"{POINT_NAMES[run.point_name]} goes (seed Fig. 6; --point {run.point_name}; "
                 f"×: loses contact)", fontsize=13)
    fig.subplots_adjust(left=0.07, right=0.94, top=1 - 0.9 / fig.get_figheight(),
                        bottom=0.55 / fig.get_figheight())
    fig.savefig(out_path)
    plt.close(fig)
