"""--sweep (`quern sweep`): each region's share and force at the end of each phase against the
swept parameters (sweep.json, sweep.csv)."""

import math
import os

import numpy as np

from .errors import RunFolderError
from .regions import MAIN_REGIONS, MAX_PLOTTED_REGIONS, region_colours
from .style import (MARKERS, bottom_margin, case_style, finish_figure, legend_height,
                    ordered_unique, pyplot)
from .tables import read_csv_columns, read_json_object

SWEEP_REQUIRED = ["case", "phase", "region", "vertical_share_pct", "F_over_clench"]
SWEEP_TEXT_COLUMNS = {"case", "phase", "region"}


def read_sweep(sweep_dir):
    """sweep.json (name, parameters, cases) and sweep.csv (tidy: case, parameters, phase, region, ...)."""
    json_path = os.path.join(sweep_dir, "sweep.json")
    if not os.path.isfile(json_path):
        raise RunFolderError(f"{json_path}: file not found (not a sweep folder)")
    index = read_json_object(json_path)
    params = index.get("parameters")
    if not isinstance(params, list) or not params or \
            not all(isinstance(p, str) and p.strip() for p in params):
        raise RunFolderError(f"{json_path}: 'parameters' should be a non-empty list of names")
    cases = index.get("cases", [])
    if not isinstance(cases, list):
        raise RunFolderError(f"{json_path}: 'cases' should be a list")
    csv_path = os.path.join(sweep_dir, "sweep.csv")
    # A parameter of words (orientation: vertical, incisor_axis) is a text column.
    words = {p for p in params for c in cases
             if isinstance(c, dict) and isinstance(c.get("parameters", {}).get(p), str)}
    cols = read_csv_columns(csv_path, ["case"] + params + SWEEP_REQUIRED[1:],
                            SWEEP_TEXT_COLUMNS | words)
    for p in params:
        if p in words:
            continue
        bad = np.flatnonzero(~np.isfinite(cols[p]))
        if bad.size:
            raise RunFolderError(f"{csv_path}: column '{p}', line {bad[0] + 2}: empty")
    ids = [str(c.get("id")) for c in cases if isinstance(c, dict) and "id" in c]
    present = set(cols["case"])
    return {"name": str(index.get("name") or os.path.basename(os.path.normpath(sweep_dir))),
            "parameters": params, "cols": cols, "path": csv_path,
            "plot_regions": [str(r) for r in index.get("plot_regions", [])],
            "cases": len(ids) or len(present), "missing": [i for i in ids if i not in present]}


def _text(v):
    """A parameter's value as a label: numbers short, words as written."""
    return v if isinstance(v, str) else f"{v:g}"


def sweep_figure(sweep, plt, metric, what, ylabel, out_path, percent):
    from matplotlib.lines import Line2D
    from matplotlib.ticker import PercentFormatter

    cols, params = sweep["cols"], sweep["parameters"]
    first, rest = params[0], params[1:]
    phases = ordered_unique(cols["phase"])
    names = ordered_unique(cols["region"])
    order = [r for r in MAIN_REGIONS if r in names] + [r for r in names if r not in MAIN_REGIONS]
    regions = order
    if sweep.get("plot_regions"):  # the study names the regions to draw
        regions = [r for r in sweep["plot_regions"] if r in names]
    elif len(order) > MAX_PLOTTED_REGIONS:
        regions = [r for r in MAIN_REGIONS if r in names] or order[:MAX_PLOTTED_REGIONS]
    colours = region_colours(order)
    # Lines: one per region and per combination of the other parameters' values.
    keys = np.array([tuple(cols[p][i] for p in rest) for i in range(len(cols["case"]))], dtype=object) \
        if rest else None
    groups = sorted(set(map(tuple, keys))) if rest else [()]
    xs = np.unique(cols[first])
    # Zipped parameters (each value of the first comes with one set of the others, as subjects
    # with their sizes) are one line: the others go into the tick labels, not into line styles.
    zipped = {}
    if rest:
        for x, key in zip(cols[first], map(tuple, keys)):
            zipped.setdefault(x, set()).add(key)
    tick_extra = {}
    if rest and len(groups) > 1 and all(len(v) == 1 for v in zipped.values()):
        tick_extra = {x: "\n".join(_text(v) for v in next(iter(k))) for x, k in zipped.items()}
        first_label = first + " (" + ", ".join(rest) + ")"
        rest, keys, groups = [], None, [()]
    else:
        first_label = first

    n = len(phases)
    ncols = min(n, 3)
    nrows = math.ceil(n / ncols)
    legends = [("region (colour)", [Line2D([], [], color=colours[r], lw=2.2, marker="o", ms=5.5,
                                           mec="white", label=r) for r in regions], len(regions))]
    if rest:
        handles = [Line2D([], [], color="k", lw=1.6, ls=case_style(g), marker=MARKERS[g % len(MARKERS)],
                          ms=5.5, mec="white" if g == 0 else "k",
                          label=", ".join(f"{p} = {_text(v)}" for p, v in zip(rest, key)))
                   for g, key in enumerate(groups)]
        legends.append((", ".join(rest) + " (line style)", handles, min(3, len(handles))))
    width = max(9.0, 5.4 * ncols + 1.0)
    fig = plt.figure(figsize=(width, 4.4 * nrows + legend_height(legends, width) + 1.5), dpi=110)
    gs = fig.add_gridspec(nrows, ncols, hspace=0.42, wspace=0.1, left=0.08, right=0.98,
                          top=1 - 0.8 / fig.get_figheight(), bottom=bottom_margin(fig, legends))
    axes = []
    for i, phase in enumerate(phases):
        ax = fig.add_subplot(gs[i // ncols, i % ncols], sharey=axes[0] if axes else None)
        axes.append(ax)
        in_phase = cols["phase"] == phase
        for r in regions:
            for g, key in enumerate(groups):
                sel = in_phase & (cols["region"] == r)
                if rest:
                    sel &= np.array([k == key for k in map(tuple, keys)])
                if not sel.any():
                    continue
                x, y = cols[first][sel], cols[metric][sel]
                o = np.argsort(x, kind="stable")
                ax.plot(x[o], y[o], color=colours[r], ls=case_style(g), marker=MARKERS[g % len(MARKERS)],
                        ms=5.5, lw=1.8, mec="white" if g == 0 else colours[r], mew=0.8)
        ax.set_title(phase.replace("_", " ") + " (end)", fontsize=11)
        ax.set_xlabel(first_label)
        if len(xs) <= 12:
            ax.set_xticks(xs)
            ax.set_xticklabels([f"{v:g}" + ("\n" + tick_extra[v] if v in tick_extra else "") for v in xs],
                               fontsize=8 if tick_extra else None)
        ax.grid(True, alpha=0.3)
        ax.axhline(0, color="k", lw=0.6)
        if percent:
            ax.yaxis.set_major_formatter(PercentFormatter(decimals=0))
        if i % ncols == 0:
            ax.set_ylabel(ylabel)
        else:
            ax.tick_params(labelleft=False)
    if axes:
        lo, hi = axes[0].get_ylim()
        axes[0].set_ylim(min(lo, 0), hi + 0.04 * (hi - min(lo, 0)))
    cases = f"{sweep['cases']} cases"
    if sweep["missing"]:
        m = sweep["missing"]
        cases += f", {len(m)} without results ({', '.join(m[:6])}{', ...' if len(m) > 6 else ''})"
    finish_figure(plt, fig, legends, f"{sweep['name']}: {what} at the end of each phase against {first}  ({cases})",
                  out_path)


def plot_sweep(sweep_dir, out_dir):
    if not os.path.isdir(sweep_dir):
        raise RunFolderError(f"{sweep_dir}: not a directory")
    sweep = read_sweep(sweep_dir)
    os.makedirs(out_dir, exist_ok=True)
    plt = pyplot()
    written = []
    for name, metric, what, ylabel, percent in (
            ("sweep_shares.png", "vertical_share_pct", "each region's vertical share",
             "vertical share of the resultant contact force  [%]", True),
            ("sweep_forces.png", "F_over_clench", "each region's resultant contact force",
             "|F| / clench force  [-]", False),
            ("sweep_newtons.png", "F_N", "|F| in N",
             "|F|  [N]", False)):
        if metric not in sweep["cols"]:  # a sweep collected before sweep.csv had F_N
            continue
        if not np.isfinite(sweep["cols"][metric]).any():  # F_over_clench without clench springs
            continue
        path = os.path.join(out_dir, name)
        sweep_figure(sweep, plt, metric, what, ylabel, path, percent)
        written.append(path)
    return written
