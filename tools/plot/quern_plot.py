#!/usr/bin/python3
"""Turn a Quern run folder into PNG equivalents of the seed paper's Figs 4, 5 and 6.

    /usr/bin/python3 tools/plot/quern_plot.py RUN_DIR [--out OUT_DIR] [--times T1,T2 ...]

Reads RUN_DIR/resultants.csv (required), RUN_DIR/pose.csv and RUN_DIR/summary.json (optional),
following docs/outputs.md, and writes
    fig4_action_points.png      traces of the regions' action points with force arrows (Fig. 4)
    fig5_vertical_shares.png    vertical share of each region against t_dimless (Fig. 5)
    fig6_forces_and_points.png  |F|/clench, totals, action point coordinates (Fig. 6)
With --times, also prints each region's vertical share at those t_dimless values to stdout.

Needs Debian's python3 (python3-matplotlib, numpy); no pandas. A malformed run folder gives
exit code 1 and one error line on stderr naming the file and the column.
"""

import argparse
import csv
import json
import math
import os
import sys

import numpy as np

# Columns of resultants.csv the figures cannot do without. The contract has more (docs/outputs.md);
# the others (resultant, c*, p*, ...) are used when present.
RESULTANT_REQUIRED = ["t_dimless", "region", "Fx_N", "Fy_N", "Fz_N", "ax_mm", "ay_mm", "az_mm",
                      "vertical_share_pct", "F_over_clench"]
RESULTANT_TEXT_COLUMNS = {"region", "resultant"}
POSE_REQUIRED = ["t_dimless"]

# The seed's four regions keep fixed colours in every figure: left side cool, right side warm.
MAIN_REGIONS = ["LDA", "RDA", "LJ", "RJ"]
FIXED_COLOURS = {"LDA": "#1f77b4", "RDA": "#d62728", "LJ": "#9467bd", "RJ": "#ff7f0e"}
# Further regions (per-tooth "T36", ...) draw from what is left of tab10, then tab20's light tints.
EXTRA_COLOURS = ["#2ca02c", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f",
                 "#98df8a", "#c49c94", "#f7b6d2", "#9edae5", "#dbdb8d", "#c7c7c7",
                 "#aec7e8", "#ff9896", "#c5b0d5", "#ffbb78"]
MAX_PLOTTED_REGIONS = 8

ARROWS_PER_REGION = 15


class RunFolderError(Exception):
    """A run folder that does not follow docs/outputs.md: reported as one line, no traceback."""


def warn(message):
    print(f"quern_plot: warning: {message}", file=sys.stderr)


# ----------------------------------------------------------------------------------------------
# Reading


def read_csv_columns(path, required, text_columns):
    """Read a CSV into {column: array}. Blank fields become NaN (undefined action points etc.)."""
    if not os.path.isfile(path):
        raise RunFolderError(f"{path}: file not found")
    try:
        with open(path, newline="", encoding="utf-8-sig") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise RunFolderError(f"{path}: file is empty (no header line)")
            header = [h.strip() for h in header]
            missing = [c for c in required if c not in header]
            if missing:
                names = ", ".join(f"'{c}'" for c in missing)
                raise RunFolderError(f"{path}: missing column{'s' if len(missing) > 1 else ''} {names}")
            rows = [r for r in reader if any(field.strip() for field in r)]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise RunFolderError(f"{path}: cannot read: {e}") from None
    if not rows:
        raise RunFolderError(f"{path}: no data rows")

    columns = {}
    for j, name in enumerate(header):
        if name in columns or not name:
            continue
        cells = [r[j].strip() if j < len(r) else "" for r in rows]
        if name in text_columns:
            columns[name] = np.array(cells, dtype=object)
            continue
        values = np.empty(len(cells))
        for i, cell in enumerate(cells):
            try:
                values[i] = float(cell) if cell else math.nan
            except ValueError:
                # Line numbers count the header as line 1, as an editor shows them.
                raise RunFolderError(
                    f"{path}: column '{name}', line {i + 2}: not a number: {cell!r}") from None
        columns[name] = values
    return columns


def read_summary(path):
    """summary.json is optional; only a file that exists but is not JSON is an error."""
    if not os.path.isfile(path):
        warn(f"{path}: not found; no scenario name, phases or clench force from it")
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            summary = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise RunFolderError(f"{path}: not valid JSON: {e}") from None
    if not isinstance(summary, dict):
        raise RunFolderError(f"{path}: expected a JSON object at the top level")
    return summary


def dig(obj, *keys):
    """summary["a"]["b"]... or None: every key beyond the contract's core is optional."""
    for k in keys:
        if not isinstance(obj, dict) or k not in obj:
            return None
        obj = obj[k]
    return obj


def as_float(value):
    try:
        v = float(value)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


class Run:
    """One run folder, reshaped from tidy rows into one time series per region."""

    def __init__(self, run_dir, point="action"):
        self.dir = run_dir
        res_path = os.path.join(run_dir, "resultants.csv")
        # resultants.csv first: a malformed folder then fails before anything else is said.
        cols = read_csv_columns(res_path, RESULTANT_REQUIRED, RESULTANT_TEXT_COLUMNS)
        self.point_prefix = "a" if point == "action" else "p"
        if point == "pierce":
            missing = [c for c in ("px_mm", "py_mm", "pz_mm") if c not in cols]
            if missing:
                raise RunFolderError(f"{res_path}: missing column '{missing[0]}' (needed by --point pierce)")
        self.regions = {}
        order = []
        for name in cols["region"]:
            if name not in self.regions:
                self.regions[name] = None
                order.append(name)
        for name in order:
            idx = np.flatnonzero(cols["region"] == name)
            idx = idx[np.argsort(cols["t_dimless"][idx], kind="stable")]
            series = {k: v[idx] for k, v in cols.items() if k not in RESULTANT_TEXT_COLUMNS}
            if "resultant" in cols:
                kind = cols["resultant"][idx]
                series["resultant"] = kind
                # An action point means nothing unless the resultant is a force on a central axis.
                not_force = kind != "force"
                for c in ("ax_mm", "ay_mm", "az_mm"):
                    series[c] = np.where(not_force, np.nan, series[c])
            self.regions[name] = series
        # Main regions first in the seed's order, then the rest as they appear in the file.
        self.order = [r for r in MAIN_REGIONS if r in self.regions] + \
                     [r for r in order if r not in MAIN_REGIONS]

        self.summary = read_summary(os.path.join(run_dir, "summary.json"))
        self.pose = None
        pose_path = os.path.join(run_dir, "pose.csv")
        if os.path.isfile(pose_path):
            self.pose = read_csv_columns(pose_path, POSE_REQUIRED, set())
        else:
            warn(f"{pose_path}: not found; no control-node panel")

        self.name = dig(self.summary, "scenario", "name") or os.path.basename(os.path.normpath(run_dir))
        self.clench_N = self._clench(cols)
        self.duration_s = self._duration(cols)
        self.phases = self._phases()

    def _clench(self, cols):
        total = as_float(dig(self.summary, "clench", "total_N"))
        if total and total > 0:
            return total
        # Without summary.json the clench force follows from |F| / F_over_clench on any row.
        F = np.sqrt(cols["Fx_N"] ** 2 + cols["Fy_N"] ** 2 + cols["Fz_N"] ** 2)
        ratio = cols["F_over_clench"]
        ok = np.isfinite(F) & np.isfinite(ratio) & (ratio > 1e-9)
        return float(np.median(F[ok] / ratio[ok])) if ok.any() else None

    def _duration(self, cols):
        if "time_s" not in cols:
            return None
        ok = np.isfinite(cols["time_s"]) & np.isfinite(cols["t_dimless"]) & (cols["t_dimless"] > 0)
        return float(np.median(cols["time_s"][ok] / cols["t_dimless"][ok])) if ok.any() else None

    def _phases(self):
        """[(name, end_t_dimless)] from summary.json; end_s is converted if end_t_dimless is absent."""
        phases = dig(self.summary, "phases")
        if not isinstance(phases, list):
            return []
        out = []
        for i, p in enumerate(phases):
            if not isinstance(p, dict):
                continue
            end = as_float(p.get("end_t_dimless"))
            if end is None and self.duration_s:
                end_s = as_float(p.get("end_s"))
                end = end_s / self.duration_s if end_s is not None else None
            if end is not None:
                out.append((str(p.get("name", f"phase {i + 1}")), end))
        return out

    def plotted_regions(self):
        """All regions, or only the seed's four when per-tooth regions would swamp the figures."""
        if len(self.order) <= MAX_PLOTTED_REGIONS:
            return list(self.order)
        main = [r for r in MAIN_REGIONS if r in self.regions]
        if main:
            return main
        warn(f"{len(self.order)} regions and none of {', '.join(MAIN_REGIONS)}: "
             f"plotting the first {MAX_PLOTTED_REGIONS}")
        return self.order[:MAX_PLOTTED_REGIONS]

    def point(self, region):
        """(x, y, z) of the plotted point of a region's resultant: action point or pierce point."""
        s = self.regions[region]
        p = self.point_prefix
        return s[f"{p}x_mm"], s[f"{p}y_mm"], s[f"{p}z_mm"]


def region_colours(names):
    colours = {}
    extra = iter(EXTRA_COLOURS * (len(names) // len(EXTRA_COLOURS) + 1))
    for n in names:
        colours[n] = FIXED_COLOURS.get(n) or next(extra)
    return colours


def is_joint(region):
    # LJ/RJ, or names such as "TMJ_L", "left_joint": everything else is a dental arch or a tooth.
    r = region.upper()
    return r in ("LJ", "RJ") or "TMJ" in r or "JOINT" in r


# ----------------------------------------------------------------------------------------------
# Figures


def nice_round(x):
    """1, 2 or 5 times a power of ten, not above x (the arrow-scale key)."""
    if not x or x <= 0 or not math.isfinite(x):
        return 1.0
    e = math.floor(math.log10(x))
    for m in (5, 2, 1):
        if m * 10 ** e <= x:
            return m * 10 ** e
    return 10 ** e


def subsample(mask, n):
    idx = np.flatnonzero(mask)
    if len(idx) <= n:
        return idx
    return idx[np.unique(np.round(np.linspace(0, len(idx) - 1, n)).astype(int))]


def padded_limits(values, pad=0.08, minimum_span=10.0):
    v = np.concatenate([np.ravel(a) for a in values]) if values else np.array([])
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (-minimum_span / 2, minimum_span / 2)
    lo, hi = float(v.min()), float(v.max())
    span = max(hi - lo, minimum_span)
    mid = (lo + hi) / 2
    return (mid - span / 2 * (1 + 2 * pad), mid + span / 2 * (1 + 2 * pad))


def draw_phase_lines(ax, run, label=True):
    """Dashed lines at phase ends inside the plotted time, phase names centred over their spans."""
    start = 0.0
    for name, end in run.phases:
        if 0.0 < end < 0.999:
            ax.axvline(end, color="0.35", ls="--", lw=1.0, zorder=1)
        if label:
            mid = (max(start, 0.0) + min(end, 1.0)) / 2
            if 0.0 <= mid <= 1.0:
                ax.text(mid, 1.01, name.replace("_", " "), transform=ax.get_xaxis_transform(),
                        ha="center", va="bottom", fontsize=9, color="0.25")
        start = end


def fig4_action_points(run, plt, colours, regions, out_path):
    from matplotlib.lines import Line2D

    fig, (ax_top, ax_front) = plt.subplots(1, 2, figsize=(15, 7.2), dpi=110,
                                           gridspec_kw={"width_ratios": [1.25, 1]})
    point_name = "action point" if run.point_prefix == "a" else "pierce point"

    # One arrow scale for both views, so the key reads the same in each: the largest arrow is
    # about a quarter of the traces' extent.
    traces, forces = {}, {}
    extent_pts, fmax = [], 0.0
    for r in regions:
        s = run.regions[r]
        x, y, z = run.point(r)
        F = np.vstack([s["Fx_N"], s["Fy_N"], s["Fz_N"]])
        ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(z) & np.all(np.isfinite(F), axis=0)
        traces[r], forces[r] = (x, y, z, ok), F
        if ok.any():
            extent_pts.append(np.vstack([x[ok], y[ok], z[ok]]))
            fmax = max(fmax, float(np.max(np.linalg.norm(F[:, ok], axis=0))))
    if extent_pts:
        pts = np.hstack(extent_pts)
        extent = float(max(np.ptp(pts[0]), np.ptp(pts[2]), 20.0))
    else:
        extent = 20.0
    n_per_mm = fmax / (0.3 * extent) if fmax > 0 else 1.0
    key_N = nice_round(0.5 * fmax) if fmax > 0 else 1.0

    # Top view: x right, z up = the upper jaw seen from below (its occlusal view), a true
    # projection without flipped axes. Frontal: z right, y up = seen from behind.
    views = [(ax_top, 0, 2, "x antero-posterior [mm]  (+ anterior)", "z lateral [mm]  (+ right)",
              "x–z plane (occlusal view, from below)"),
             (ax_front, 2, 1, "z lateral [mm]  (+ right)", "y vertical [mm]  (+ clench direction)",
              "z–y plane (frontal view, from behind)")]
    for ax, i, j, xlabel, ylabel, title in views:
        lim_u, lim_v = [], []
        for r in regions:
            s = run.regions[r]
            x, y, z, ok = traces[r]
            P = (x, y, z)
            c = colours[r]
            # The contact centroid shows where the region is actually touching: a faint guide.
            if all(k in s for k in ("cx_mm", "cy_mm", "cz_mm")):
                C = (s["cx_mm"], s["cy_mm"], s["cz_mm"])
                ax.plot(C[i], C[j], color=c, lw=1.3, alpha=0.5, ls=(0, (2, 2)), zorder=2)
                lim_u.append(C[i]), lim_v.append(C[j])
            if not ok.any():
                continue
            ax.plot(P[i], P[j], color=c, lw=1.8, zorder=3)
            first, last = np.flatnonzero(ok)[[0, -1]]
            ax.plot(P[i][first], P[j][first], "o", ms=8, mfc=c, mec="k", zorder=5)
            ax.plot(P[i][last], P[j][last], "s", ms=8, mfc="white", mec=c, mew=2, zorder=5)
            k = subsample(ok, ARROWS_PER_REGION)
            F = forces[r]
            q = ax.quiver(P[i][k], P[j][k], F[i][k], F[j][k], color=c, angles="xy",
                          scale_units="xy", scale=n_per_mm, width=0.0035, alpha=0.85, zorder=4)
            # quiver does not widen the view to its arrow tips; do it by hand.
            # Limits ignore near-zero forces: their action points can lie far off along the axis.
            solid = ok & (np.linalg.norm(F, axis=0) >= 0.01 * fmax)
            lim_u += [P[i][solid], P[i][k] + F[i][k] / n_per_mm]
            lim_v += [P[j][solid], P[j][k] + F[j][k] / n_per_mm]
        xlim, ylim = padded_limits(lim_u), padded_limits(lim_v)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        # The action point is the axis point nearest the origin, so show where that is.
        if xlim[0] < 0 < xlim[1] and ylim[0] < 0 < ylim[1]:
            ax.plot(0, 0, "+", color="0.3", ms=12, mew=1.2, zorder=2)
            ax.annotate("origin", (0, 0), xytext=(4, 4), textcoords="offset points", fontsize=8,
                        color="0.3")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=11)
        ax.grid(True, alpha=0.3)
        if fmax > 0:
            ax.quiverkey(q, 0.84, 0.05, key_N, f"{key_N:g} N", labelpos="E", coordinates="axes",
                         color="k", fontproperties={"size": 9})

    handles = [Line2D([], [], color=colours[r], lw=1.8,
                      label=r if traces[r][3].any() else f"{r} (no {point_name})") for r in regions]
    handles += [Line2D([], [], color="0.4", lw=1.0, alpha=0.5, ls=(0, (2, 2)), label="contact centroid"),
                Line2D([], [], ls="", marker="o", ms=8, mfc="0.5", mec="k", label="start"),
                Line2D([], [], ls="", marker="s", ms=8, mfc="white", mec="0.3", mew=2, label="end")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False, fontsize=10)
    where = ("the point of the central axis nearest the origin" if run.point_prefix == "a"
             else "where the central axis meets the upper surface")
    fig.suptitle(f"{run.name}: traces of the {point_name}s of the resultant contact forces (seed Fig. 4)\n"
                 f"{point_name}: {where}; arrows: force on the upper jaw by the lower jaw, "
                 f"up to {ARROWS_PER_REGION} per region at even times, same scale in both views",
                 fontsize=12)
    fig.tight_layout(rect=(0, 0.06, 1, 0.98))
    fig.savefig(out_path)
    plt.close(fig)


def fig5_vertical_shares(run, plt, colours, regions, out_path):
    from matplotlib.ticker import PercentFormatter

    fig, ax = plt.subplots(figsize=(11, 6.2), dpi=110)
    static = run.phases[0][1] if run.phases else None
    for r in regions:
        s = run.regions[r]
        label = r
        # The seed quotes the shares during the static clench; put them in the legend.
        if static is not None:
            in_static = (s["t_dimless"] <= static) & np.isfinite(s["vertical_share_pct"])
            if in_static.any():
                label = f"{r}  ({run.phases[0][0].replace('_', ' ')}: " \
                        f"{np.mean(s['vertical_share_pct'][in_static]):.0f} %)"
        ax.plot(s["t_dimless"], s["vertical_share_pct"], color=colours[r], lw=2, label=label)
    draw_phase_lines(ax, run)
    ax.set_xlim(0, 1)
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, -2), max(hi, 60))
    ax.axhline(0, color="k", lw=0.6)
    ax.yaxis.set_major_formatter(PercentFormatter(decimals=0))
    ax.set_xlabel("dimensionless time t / T  [-]")
    ax.set_ylabel("vertical share of the resultant contact force  [%]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=10)
    ax.set_title(f"{run.name}: percentage distribution of the vertical components (seed Fig. 5)",
                 fontsize=12, pad=22)
    fig.tight_layout()
    fig.savefig(out_path)
    plt.close(fig)


def fig6_forces_and_points(run, plt, colours, regions, out_path):

    have_pose = run.pose is not None and any(f"dNC{c}_mm" in run.pose for c in "xyz")
    arches = [r for r in regions if not is_joint(r)]
    joints = [r for r in regions if is_joint(r)]
    # Rows: (a, b), the coordinate block (c, d; three tight sub-rows each), then (e).
    rows = [1.4, 2.4] + ([0.9] if have_pose else [])
    fig = plt.figure(figsize=(13, 3.0 * sum(rows) + 1.2), dpi=100)
    gs = fig.add_gridspec(len(rows), 2, height_ratios=rows, hspace=0.28, wspace=0.18)

    # (a) |F| / clench per region.
    ax_a = fig.add_subplot(gs[0, 0])
    for r in regions:
        s = run.regions[r]
        ax_a.plot(s["t_dimless"], s["F_over_clench"], color=colours[r], lw=2, label=r)
    ax_a.set_ylabel("|F| / clench force  [-]")
    ax_a.set_title("(a) resultant contact force per region", fontsize=11, loc="left")
    ax_a.legend(fontsize=9, ncol=2)

    # (b) totals over the plotted regions: the sum of magnitudes and the vertical sum; with
    # pose.csv also |sum F|, which shows how much the regions' lateral components cancel.
    ax_b = fig.add_subplot(gs[0, 1], sharex=ax_a)
    t, mag, vert = summed_over_regions(run, regions)
    ax_b.plot(t, mag, color="k", lw=2, label="Σ |F| / clench")
    if run.clench_N:
        ax_b.plot(t, vert / run.clench_N, color="k", lw=1.5, ls="--", label="Σ F_y / clench")
        if run.pose is not None and all(f"contact_F{c}_N" in run.pose for c in "xyz"):
            p = run.pose
            total = np.sqrt(p["contact_Fx_N"] ** 2 + p["contact_Fy_N"] ** 2 + p["contact_Fz_N"] ** 2)
            ax_b.plot(p["t_dimless"], total / run.clench_N, color="tab:green", lw=1.5, ls=":",
                      label="|Σ F| / clench (pose.csv)")
    ax_b.set_ylabel("total / clench force  [-]")
    where = "all regions" if len(regions) == len(run.order) else f"{', '.join(regions)}"
    clench = f", clench {run.clench_N:.0f} N" if run.clench_N else ""
    ax_b.set_title(f"(b) total over {where}{clench}", fontsize=11, loc="left")
    ax_b.legend(fontsize=9)
    for ax in (ax_a, ax_b):
        lo, hi = ax.get_ylim()
        ax.set_ylim(min(lo, 0), hi * 1.08)

    # (c), (d) action point coordinates, one row per coordinate so a 3-4 mm shift stays visible
    # next to the regions' far-apart positions.
    prefix = run.point_prefix
    point_name = "action point" if prefix == "a" else "pierce point"
    axes_cd = []
    for col, (group, letter, what) in enumerate([(arches, "c", "dental arches"),
                                                 (joints, "d", "joints")]):
        block = gs[1, col].subgridspec(3, 1, hspace=0.12)
        for row, coord in enumerate("xyz"):
            ax = fig.add_subplot(block[row], sharex=ax_a)
            axes_cd.append(ax)
            for r in group:
                s = run.regions[r]
                ax.plot(s["t_dimless"], s[f"{prefix}{coord}_mm"], color=colours[r], lw=2, label=r)
            ax.set_ylabel(f"{prefix}{coord}  [mm]")
            if row == 0:
                ax.set_title(f"({letter}) {point_name} coordinates, {what}", fontsize=11, loc="left")
                if group:
                    ax.legend(fontsize=9, ncol=len(group), loc="best")
                else:
                    ax.text(0.5, 0.5, f"no {what} regions", transform=ax.transAxes, ha="center",
                            va="center", color="0.4")

    # (e) control-node displacement: the side shift that drives the run.
    axes = [ax_a, ax_b] + axes_cd
    if have_pose:
        ax_e = fig.add_subplot(gs[len(rows) - 1, :], sharex=ax_a)
        p = run.pose
        for c, style in (("z", "-"), ("x", "--"), ("y", ":")):
            if f"dNC{c}_mm" in p:
                ax_e.plot(p["t_dimless"], p[f"dNC{c}_mm"], color="k", ls=style, lw=1.6,
                          label=f"dNC{c}")
        ax_e.axhline(0, color="0.5", lw=0.6)
        ax_e.set_ylabel("displacement  [mm]")
        ax_e.set_title("(e) control node NC displacement (pose.csv)", fontsize=11, loc="left")
        ax_e.legend(fontsize=9, ncol=3)
        axes.append(ax_e)

    # (e) spans both columns, so the z rows above it keep their own time labels.
    bottom_row = set(axes_cd[2::3]) | ({axes[-1]} if have_pose else set())
    for ax in axes:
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
    fig.suptitle(f"{run.name}: dimensionless resultant contact forces and {point_name} "
                 f"coordinates (seed Fig. 6)", fontsize=13)
    fig.subplots_adjust(left=0.07, right=0.98, top=1 - 0.9 / fig.get_figheight(),
                        bottom=0.55 / fig.get_figheight())
    fig.savefig(out_path)
    plt.close(fig)


def summed_over_regions(run, regions):
    """Per output time: sum of |F|/clench and of F_y over the regions (NaN fields count as 0)."""
    times = np.unique(np.concatenate([run.regions[r]["t_dimless"] for r in regions]))
    times = times[np.isfinite(times)]
    mag, vert = np.zeros_like(times), np.zeros_like(times)
    for r in regions:
        s = run.regions[r]
        i = np.searchsorted(times, s["t_dimless"])
        ok = np.isfinite(s["t_dimless"])
        np.add.at(mag, i[ok], np.nan_to_num(s["F_over_clench"][ok]))
        np.add.at(vert, i[ok], np.nan_to_num(s["Fy_N"][ok]))
    return times, mag, vert


# ----------------------------------------------------------------------------------------------
# --times table


def print_shares(run, times):
    """Each region's vertical share at the output time nearest each requested t_dimless."""
    col_w = 9
    name_w = max(6, max(len(r) for r in run.order))
    used = []
    table = {r: [] for r in run.order}
    for t in times:
        nearest = None
        for r in run.order:
            s = run.regions[r]
            ok = np.isfinite(s["t_dimless"])
            if not ok.any():
                table[r].append(math.nan)
                continue
            k = np.flatnonzero(ok)[np.argmin(np.abs(s["t_dimless"][ok] - t))]
            table[r].append(s["vertical_share_pct"][k])
            nearest = s["t_dimless"][k] if nearest is None else nearest
        used.append(nearest if nearest is not None else math.nan)

    def fmt(v, spec):
        return f"{v:{spec}}".rjust(col_w) if math.isfinite(v) else "-".rjust(col_w)

    print(f"# {run.name}: vertical share [%] at the output time nearest each requested t_dimless")
    print("t_req".ljust(name_w) + "".join(fmt(t, ".3f") for t in times))
    print("t_used".ljust(name_w) + "".join(fmt(t, ".3f") for t in used))
    for r in run.order:
        print(r.ljust(name_w) + "".join(fmt(v, ".1f") for v in table[r]))
    sums = [sum(v for v in (table[r][k] for r in run.order) if math.isfinite(v)) for k in range(len(times))]
    print("sum".ljust(name_w) + "".join(fmt(v, ".1f") for v in sums))


def parse_times(text):
    """argparse type for one --times token: "0.25,0.75" -> [0.25, 0.75]."""
    out = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            v = float(part)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a number: {part!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"not a finite number: {part!r}")
        out.append(v)
    return out


# ----------------------------------------------------------------------------------------------


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="quern_plot", description="Plot a Quern run folder as the seed paper's Figs 4, 5 and 6.")
    parser.add_argument("run_dir", metavar="RUN_DIR", help="folder written by `quern run --out`")
    parser.add_argument("--out", metavar="OUT_DIR", help="where to write the PNGs (default RUN_DIR)")
    parser.add_argument("--times", metavar="T1,T2", type=parse_times, nargs="+",
                        help="print the regions' vertical shares at these t_dimless values")
    parser.add_argument("--point", choices=["action", "pierce"], default="action",
                        help="plot the action point a (default; nearest the origin on the central "
                             "axis) or the pierce point p (where the axis meets the upper surface)")
    args = parser.parse_args(argv)
    # "--times 0.2,0.4 0.9" gives [[0.2, 0.4], [0.9]].
    times = [t for group in args.times or [] for t in group]

    try:
        if not os.path.isdir(args.run_dir):
            raise RunFolderError(f"{args.run_dir}: not a directory")
        run = Run(args.run_dir, point=args.point)
        out_dir = args.out or args.run_dir
        os.makedirs(out_dir, exist_ok=True)

        # matplotlib only now: a malformed folder is reported without its import-time chatter.
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        regions = run.plotted_regions()
        colours = region_colours(run.order)
        written = []
        for name, draw in (("fig4_action_points.png", fig4_action_points),
                           ("fig5_vertical_shares.png", fig5_vertical_shares),
                           ("fig6_forces_and_points.png", fig6_forces_and_points)):
            path = os.path.join(out_dir, name)
            draw(run, plt, colours, regions, path)
            written.append(path)
        if times:
            print_shares(run, times)
        # With a table on stdout, the list of files goes to stderr to keep stdout parseable.
        for path in written:
            print(f"wrote {path}", file=sys.stderr if times else sys.stdout)
    except RunFolderError as e:
        print(f"quern_plot: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"quern_plot: error: {e.filename or ''}: {e.strerror or e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
