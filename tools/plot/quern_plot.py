#!/usr/bin/python3
"""Turn a Quern run folder into PNG equivalents of the seed paper's Figs 4, 5 and 6; overlay
cases; plot a parameter sweep.

    /usr/bin/python3 tools/plot/quern_plot.py RUN_DIR [--out OUT_DIR] [--times T1,T2 ...]
    /usr/bin/python3 tools/plot/quern_plot.py --compare RUN_DIR RUN_DIR [...] --out OUT_DIR
    /usr/bin/python3 tools/plot/quern_plot.py --sweep SWEEP_DIR [--out OUT_DIR]

Reads RUN_DIR/resultants.csv (required), RUN_DIR/pose.csv and RUN_DIR/summary.json (optional),
following docs/outputs.md, and writes
    fig4_action_points.png      traces of the regions' action points with force arrows (Fig. 4),
                                in the occlusal and frontal views of the run's clench axis
    fig5_vertical_shares.png    vertical share of each region against t_dimless (Fig. 5)
    fig6_forces_and_points.png  |F|/clench, totals over the own regions, action point
                                coordinates (Fig. 6)
    fig_occlusal_map.png        per-tooth force shares on an occlusal view of both arches, a
                                "virtual T-Scan" (only when RUN_DIR/teeth.csv exists)
With --times, also prints each region's vertical share at those t_dimless values to stdout (the
sum over the own regions: no union of teeth on top of its teeth), and (with teeth.csv) each
tooth's share of its jaw's bite; the occlusal map is then drawn at those times too (default: the
end of each phase).

--compare (`quern compare`) overlays cases, the first the reference, each needing resultants.csv
and summary.json: OUT_DIR/compare_fig5_vertical_shares.png, compare_fig6_forces.png and
compare_shares_by_phase.png. --sweep (`quern sweep`) reads SWEEP_DIR/sweep.json and sweep.csv and
writes sweep_shares.png and sweep_forces.png (against the first swept parameter).

Needs Debian's python3 (python3-matplotlib, numpy); no pandas. A malformed run or sweep folder
gives exit code 1 and one error line on stderr naming the file (and the column); a command line
asking for two modes at once, exit code 2 and one line.
"""

import argparse
import csv
import json
import math
import os
import sys
import textwrap

import numpy as np

# Columns of resultants.csv the figures cannot do without. The contract has more (docs/outputs.md);
# the others (resultant, c*, p*, ...) are used when present.
RESULTANT_REQUIRED = ["t_dimless", "region", "Fx_N", "Fy_N", "Fz_N", "ax_mm", "ay_mm", "az_mm",
                      "vertical_share_pct", "F_over_clench"]
RESULTANT_TEXT_COLUMNS = {"region", "resultant"}
POSE_REQUIRED = ["t_dimless"]
# The virtual T-Scan's inputs (docs/outputs.md); only these columns are needed for the map.
TEETH_REQUIRED = ["time_s", "tooth_fdi", "jaw", "share_pct"]
OCCLUSION_REQUIRED = ["time_s", "jaw", "left_pct", "right_pct", "anterior_pct", "posterior_pct",
                      "cofx_mm", "cofy_mm", "cofz_mm"]
JAW_TEXT_COLUMNS = {"jaw"}
JAWS = ("lower", "upper")   # the map's row order: the lower arch first, as a T-Scan reads
NEIGHBOUR_GAP_MM = 25.0     # neighbouring crowns' centroids further apart than this: not an arch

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


def read_json_object(path):
    """A JSON file whose top level is an object; anything else is a RunFolderError naming it."""
    try:
        with open(path, encoding="utf-8") as f:
            value = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise RunFolderError(f"{path}: not valid JSON: {e}") from None
    if not isinstance(value, dict):
        raise RunFolderError(f"{path}: expected a JSON object at the top level")
    return value


def read_summary(path):
    """summary.json is optional; only a file that exists but is not JSON is an error."""
    if not os.path.isfile(path):
        warn(f"{path}: not found; no scenario name, phases or clench force from it")
        return {}
    return read_json_object(path)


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

    def __init__(self, run_dir, point="action", case=False):
        """case=True: one case of --compare, which needs summary.json (the case's name and phases)
        and neither pose.csv nor the T-Scan files."""
        self.dir = run_dir
        res_path = os.path.join(run_dir, "resultants.csv")
        # resultants.csv first: a malformed folder then fails before anything else is said.
        cols = read_csv_columns(res_path, RESULTANT_REQUIRED, RESULTANT_TEXT_COLUMNS)
        self.point_prefix = "a" if point == "action" else "p"
        if point == "pierce":
            missing = [c for c in ("px_mm", "py_mm", "pz_mm") if c not in cols]
            if missing:
                raise RunFolderError(f"{res_path}: missing column '{missing[0]}' (needed by --point pierce)")
        # teeth.csv and occlusion.csv next, so that a malformed one also fails before any warning.
        teeth_path = os.path.join(run_dir, "teeth.csv")
        occlusion_path = os.path.join(run_dir, "occlusion.csv")
        teeth = occlusion = None
        summary_path = os.path.join(run_dir, "summary.json")
        if case and not os.path.isfile(summary_path):
            raise RunFolderError(f"{summary_path}: file not found (--compare takes each case's name "
                                 f"and phases from it)")
        if os.path.isfile(teeth_path) and not case:
            teeth = read_teeth(teeth_path)
            if os.path.isfile(occlusion_path):
                occlusion = read_occlusion(occlusion_path)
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

        self.summary = read_summary(summary_path)
        self.pose = None
        pose_path = os.path.join(run_dir, "pose.csv")
        if case:
            pass
        elif os.path.isfile(pose_path):
            self.pose = read_csv_columns(pose_path, POSE_REQUIRED, set())
        else:
            warn(f"{pose_path}: not found; no control-node panel")

        self.name = dig(self.summary, "scenario", "name") or os.path.basename(os.path.normpath(run_dir))
        self.clench_N = self._clench(cols)
        self.duration_s = self._duration(cols) or as_float(dig(self.summary, "scenario", "time", "duration_s"))
        self.phases = self._phases()

        # The virtual T-Scan: per-tooth shares (teeth.csv), balance and centre of force
        # (occlusion.csv). Goat runs have no teeth and no teeth.csv: then self.teeth is None.
        self.teeth = teeth
        self.occlusion = occlusion
        if teeth is not None:
            duration = self.duration_s or float(np.max(teeth["time_s"])) or 1.0
            teeth["t_dimless"] = teeth["time_s"] / duration
            if occlusion is None:
                warn(f"{occlusion_path}: not found; no centre of force or balance on the occlusal map")
            else:
                for jaw in occlusion.values():
                    jaw["t_dimless"] = jaw["time_s"] / duration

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
        # The phases' own records too (per-tooth shares, balance, guidance), for the occlusal map.
        self.phase_records = []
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
                self.phase_records.append((out[-1][0], end, p))
        return out

    def phase_end(self, name):
        return next((end for n, end in self.phases if n == name), None)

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

    @property
    def frame(self):
        """The run's anatomical Frame (computed once)."""
        if getattr(self, "_frame", None) is None:
            self._frame = run_frame(self)
        return self._frame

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


def own_regions(names):
    """(regions, note): the regions whose vertical shares may be added up without counting a
    contact twice. Without teeth every region is a label of its own (the goat's LDA, RDA, LJ, RJ).
    With teeth (T## by FDI number) the own labels are the teeth and LJ/RJ; the rest (LDA, RDA,
    molars, ...) are unions of teeth. A tooth contact also lies in one upper and one lower tooth
    (a region holds a contact when either side's node is in it), so only one jaw's teeth are
    added up: the upper ones (the jaw the forces act on), or the lower ones if there are none."""
    teeth = [r for r in names if tooth_number(r) is not None]
    if not teeth:
        return list(names), "all regions"
    upper = [r for r in teeth if fdi_jaw(tooth_number(r)) == "upper"]
    lower = [r for r in teeth if fdi_jaw(tooth_number(r)) == "lower"]
    jaw_teeth, jaw, other = (upper, "upper", lower) if upper else (lower, "lower", upper)
    joints = [r for r in names if r in ("LJ", "RJ")]
    own = [r for r in names if r in jaw_teeth or r in joints]
    unions = [r for r in names if r not in teeth and r not in joints]
    note = f"{jaw} teeth" + (f", {', '.join(joints)}" if joints else "")
    left_out = ([f"the {'lower' if jaw == 'upper' else 'upper'} teeth (the same contacts)"] if other else [])
    left_out += [f"the unions {', '.join(unions)}"] if unions else []
    if left_out:
        note += "; leaving out " + " and ".join(left_out)
    return own, note


# ----------------------------------------------------------------------------------------------
# The run's anatomical frame

COORDS = "xyz"
# Known frames, by the coordinate along the clench axis: (lateral coordinate, +1 if + is the
# subject's right / -1 if left, antero-posterior coordinate, +1 if + is anterior / -1 posterior).
FRAME_CONVENTIONS = {1: (2, +1, 0, +1),    # the goat: x anterior, y up (clench), z right
                     2: (0, -1, 1, -1)}    # F1: x the subject's left, y posterior, z superior
FRAME_MIN_SEPARATION_MM = 5.0              # left/right or arch/joint centres closer: no evidence


class Frame:
    """Which world coordinate is vertical (the one nearest the clench axis), lateral and
    antero-posterior, and which way each points. The lateral and antero-posterior axes come from
    the regions' positions (left vs right regions, dental arches vs joints) where these tell,
    else from the known frames (FRAME_CONVENTIONS)."""

    def __init__(self, axis, positions=None):
        self.axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
        self.vertical = int(np.argmax(np.abs(self.axis)))
        self.vertical_sign = 1 if self.axis[self.vertical] > 0 else -1
        self.tilt_deg = math.degrees(math.acos(min(1.0, abs(self.axis[self.vertical]))))
        others = [i for i in range(3) if i != self.vertical]
        convention = FRAME_CONVENTIONS.get(self.vertical)
        lateral, lateral_sign, ap, ap_sign = (convention if convention else (others[1], 0, others[0], 0))
        left, right, arches, joints = positions or (None, None, None, None)
        self.from_data = []
        if left is not None and right is not None:
            d = np.asarray(left) - np.asarray(right)
            i, j = sorted(others, key=lambda k: -abs(d[k]))
            if abs(d[i]) > FRAME_MIN_SEPARATION_MM and abs(d[i]) > 2 * abs(d[j]):
                if i != lateral:    # not the known frame: its antero-posterior sign does not hold
                    ap_sign = 0
                lateral, ap = i, j
                lateral_sign = -1 if d[i] > 0 else 1
                self.from_data.append("lateral")
        if arches is not None and joints is not None:
            e = float(np.asarray(arches)[ap] - np.asarray(joints)[ap])
            if abs(e) > FRAME_MIN_SEPARATION_MM:
                ap_sign = 1 if e > 0 else -1
                self.from_data.append("antero-posterior")
        self.lateral, self.lateral_sign, self.ap, self.ap_sign = lateral, lateral_sign, ap, ap_sign

    def role(self, i):
        return {self.vertical: "vertical", self.lateral: "lateral", self.ap: "antero-posterior"}[i]

    def direction(self, i):
        """'+ left', '+ anterior', '+ clench direction', ... ('' when not known)."""
        if i == self.vertical:
            return "+ clench direction" if self.vertical_sign > 0 else "− clench direction"
        if i == self.lateral:
            return {1: "+ right", -1: "+ left"}.get(self.lateral_sign, "")
        return {1: "+ anterior", -1: "+ posterior"}.get(self.ap_sign, "")

    def label(self, i):
        """Axis label: 'x lateral [mm]  (+ left)'."""
        d = self.direction(i)
        return f"{COORDS[i]} {self.role(i)} [mm]" + (f"  ({d})" if d else "")

    def short(self, i):
        """For the coordinate rows of fig 6: 'lateral, + left'."""
        role = {"antero-posterior": "antero-post."}.get(self.role(i), self.role(i))
        d = self.direction(i).replace(" direction", "")
        return f"{role}, {d}" if d else role

    def unit(self, i):
        return np.eye(3)[i]

    def occlusal_view(self):
        """(horizontal, vertical coordinate, title) of the plane perpendicular to the clench axis:
        antero-posterior across, lateral up, a true projection (no flipped axis)."""
        h, v = self.ap, self.lateral
        toward_viewer = np.cross(self.unit(h), self.unit(v))
        side = "from below" if toward_viewer @ self.axis < 0 else "from above"
        return h, v, f"{COORDS[h]}–{COORDS[v]} plane (occlusal view, {side})"

    def frontal_view(self):
        """(horizontal, vertical, title) of the plane of the clench axis and the lateral axis."""
        h, v = self.lateral, self.vertical
        toward_viewer = np.cross(self.unit(h), self.unit(v))
        along = toward_viewer @ self.unit(self.ap) * self.ap_sign   # > 0: the viewer is in front
        side = {1: ", from the front", -1: ", from behind"}.get(int(np.sign(along)), "")
        return h, v, f"{COORDS[h]}–{COORDS[v]} plane (frontal view{side})"

    def vertical_name(self):
        """The clench-axis component's name in legends: 'F_y', or 'F·a' for a tilted axis."""
        if self.tilt_deg < 0.5:
            return f"{'' if self.vertical_sign > 0 else '−'}F_{COORDS[self.vertical]}"
        return "F·a"


def mean_position(run, names):
    """Mean contact centroid (else action point) of the regions over the run, or None."""
    points = []
    for r in names:
        s = run.regions.get(r)
        if s is None:
            continue
        for prefix in ("c", "a"):
            if all(f"{prefix}{c}_mm" in s for c in COORDS):
                P = np.vstack([s[f"{prefix}{c}_mm"] for c in COORDS])
                ok = np.all(np.isfinite(P), axis=0)
                if ok.any():
                    points.append(P[:, ok].mean(axis=1))
                    break
    return np.mean(points, axis=0) if points else None


def run_frame(run):
    """The run's Frame: the clench axis from summary.json, the rest from where its regions lie."""
    teeth = [r for r in run.order if tooth_number(r) is not None]
    left_teeth = [r for r in teeth if tooth_number(r) // 10 in (2, 3)]
    right_teeth = [r for r in teeth if tooth_number(r) // 10 in (1, 4)]
    left = right = None
    for lset, rset in ((["LJ"], ["RJ"]), (["LDA"], ["RDA"]), (left_teeth, right_teeth)):
        lp, rp = mean_position(run, lset), mean_position(run, rset)
        if lp is not None and rp is not None:
            left, right = lp, rp
            break
    joints = [r for r in run.order if is_joint(r)]
    arches = [r for r in run.order if not is_joint(r)]
    return Frame(clench_axis(run), (left, right, mean_position(run, arches), mean_position(run, joints)))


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


# The action point is F x M / |F|^2: as a region loses contact, |F| falls to nothing and the point
# swings with the last few nodes (the healthy goat's LDA jumps 30 mm in its last output, at 0.15 %
# of the clench). Below 1 % of the clench force a region's point is left out of the traces (a
# gap); 1 % keeps the traces of regions that carry a few percent and drops only the last outputs
# of a fading one. The force curves keep every output.
MIN_TRACED_FORCE_OVER_CLENCH = 0.01


def traced_point(run, region):
    """(x, y, z) of the region's plotted point (Run.point), NaN where its |F| / clench force is
    below MIN_TRACED_FORCE_OVER_CLENCH."""
    ratio = run.regions[region]["F_over_clench"]
    weak = np.isfinite(ratio) & (ratio < MIN_TRACED_FORCE_OVER_CLENCH)
    return tuple(np.where(weak, np.nan, c) for c in run.point(region))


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
        x, y, z = traced_point(run, r)   # gaps where the force is too small to place a point
        F = np.vstack([s["Fx_N"], s["Fy_N"], s["Fz_N"]])
        ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(z) & np.all(np.isfinite(F), axis=0)
        traces[r], forces[r] = (x, y, z, ok), F
        if ok.any():
            extent_pts.append(np.vstack([x[ok], y[ok], z[ok]]))
            fmax = max(fmax, float(np.max(np.linalg.norm(F[:, ok], axis=0))))
    # Views from the clench axis: the occlusal plane (perpendicular to it) and the frontal plane
    # (the clench axis and the lateral axis), each a true projection without flipped axes.
    frame = run.frame
    occ_h, occ_v, occ_title = frame.occlusal_view()
    front_h, front_v, front_title = frame.frontal_view()
    if extent_pts:
        pts = np.hstack(extent_pts)
        extent = float(max(np.ptp(pts[occ_h]), np.ptp(pts[occ_v]), 20.0))
    else:
        extent = 20.0
    n_per_mm = fmax / (0.3 * extent) if fmax > 0 else 1.0
    key_N = nice_round(0.5 * fmax) if fmax > 0 else 1.0

    views = [(ax_top, occ_h, occ_v, frame.label(occ_h), frame.label(occ_v), occ_title),
             (ax_front, front_h, front_v, frame.label(front_h), frame.label(front_v), front_title)]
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
        # "box", not "datalim": the box takes the limits' shape, so no trace or arrow is cut off.
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=11)
        ax.grid(True, alpha=0.3)
        if fmax > 0:
            kx, ky = free_corner(ax, lim_u, lim_v)
            ax.quiverkey(q, kx, ky, key_N, f"{key_N:g} N", labelpos="E", coordinates="axes",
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


def free_corner(ax, us, vs):
    """The axes corner (for the arrow key) with the fewest plotted points near it."""
    u = np.concatenate([np.ravel(a) for a in us]) if us else np.array([])
    v = np.concatenate([np.ravel(a) for a in vs]) if vs else np.array([])
    ok = np.isfinite(u) & np.isfinite(v)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    fu, fv = (u[ok] - x0) / (x1 - x0), (v[ok] - y0) / (y1 - y0)
    # Key positions (the arrow's centre) and the box the arrow and its label take.
    corners = [((0.84, 0.05), (0.74, 1.0, 0.0, 0.11)), ((0.84, 0.95), (0.74, 1.0, 0.89, 1.0)),
               ((0.1, 0.05), (0.0, 0.3, 0.0, 0.11)), ((0.1, 0.95), (0.0, 0.3, 0.89, 1.0))]

    def crowd(box):
        a, b, c, d = box
        return int(np.count_nonzero((fu >= a) & (fu <= b) & (fv >= c) & (fv <= d)))
    return min(corners, key=lambda corner: crowd(corner[1]))[0]



def style_share_axes(ax):
    """Axes of a seed Fig. 5 panel: vertical shares in % against t/T."""
    from matplotlib.ticker import PercentFormatter
    ax.set_xlim(0, 1)
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, -2), max(hi, 60))
    ax.axhline(0, color="k", lw=0.6)
    ax.yaxis.set_major_formatter(PercentFormatter(decimals=0))
    ax.set_xlabel("dimensionless time t / T  [-]")
    ax.set_ylabel("vertical share of the resultant contact force  [%]")
    ax.grid(True, alpha=0.3)

def end_of_phase_share(run, phase, region):
    """A region's vertical share [%] at the end of a phase (a Run.phase_records entry): summary.json's
    phases[].regions, the numbers the run's table prints, else resultants.csv's last output at or
    before the phase end; None if the run never reached it."""
    _, end, record = phase
    snapshot = as_float(record.get("snapshot_s"))
    if snapshot is not None and snapshot < 0:
        return None
    share = as_float(dig(record, "regions", region, "vertical_share_pct"))
    if share is not None:
        return share
    s = run.regions[region]
    ok = np.flatnonzero(np.isfinite(s["vertical_share_pct"]) & (s["t_dimless"] <= end + 1e-9))
    return float(s["vertical_share_pct"][ok[-1]]) if ok.size else None


def fig5_vertical_shares(run, plt, colours, regions, out_path):
    fig, ax = plt.subplots(figsize=(11, 6.2), dpi=110)
    # The seed quotes the shares of the static clench. The legend gives each phase's end values,
    # as the run's table and summary.json do (a mean over the phase would take in its transients).
    shares = {r: [end_of_phase_share(run, phase, r) for phase in run.phase_records] for r in regions}
    quoted = any(v is not None for values in shares.values() for v in values)
    for r in regions:
        s = run.regions[r]
        label = r
        if quoted:
            label += "   " + " / ".join("–" if v is None else f"{v:.1f} %" for v in shares[r])
        ax.plot(s["t_dimless"], s["vertical_share_pct"], color=colours[r], lw=2, label=label)
    draw_phase_lines(ax, run)
    style_share_axes(ax)
    title = None
    if quoted:
        title = "at the end of " + " / ".join(name.replace("_", " ") for name, _, _ in run.phase_records)
    ax.legend(loc="best", fontsize=10, title=title, title_fontsize=9.5)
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

    # (b) totals over the own regions (no union of teeth counted on top of its teeth): the sum
    # of magnitudes and the sum along the clench axis; with pose.csv also |sum F|, which shows
    # how much the regions' lateral components cancel.
    frame = run.frame
    ax_b = fig.add_subplot(gs[0, 1], sharex=ax_a)
    own, own_note = own_regions(run.order)
    t, mag, vert = summed_over_regions(run, own, frame.axis)
    ax_b.plot(t, mag, color="k", lw=2, label="Σ |F| / clench")
    if run.clench_N:
        ax_b.plot(t, vert / run.clench_N, color="k", lw=1.5, ls="--",
                  label=f"Σ {frame.vertical_name()} / clench")
        if run.pose is not None and all(f"contact_F{c}_N" in run.pose for c in "xyz"):
            p = run.pose
            total = np.sqrt(p["contact_Fx_N"] ** 2 + p["contact_Fy_N"] ** 2 + p["contact_Fz_N"] ** 2)
            ax_b.plot(p["t_dimless"], total / run.clench_N, color="tab:green", lw=1.5, ls=":",
                      label="|Σ F| / clench (pose.csv)")
    ax_b.set_ylabel("total / clench force  [-]")
    clench = f", clench {run.clench_N:.0f} N" if run.clench_N else ""
    where = "all regions" if own_note == "all regions" else f"own regions ({own_note.split(';')[0]})"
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
                # Gaps where the force is too small to place a point; (a) keeps every output.
                ax.plot(run.regions[r]["t_dimless"], traced_point(run, r)[row], color=colours[r], lw=2,
                        label=r)
            ax.set_ylabel(f"{prefix}{coord}  [mm]\n{frame.short(row)}", fontsize=9.5)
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
        # Lateral solid (the side shift), antero-posterior dashed, vertical dotted.
        for i, style in ((frame.lateral, "-"), (frame.ap, "--"), (frame.vertical, ":")):
            c = COORDS[i]
            if f"dNC{c}_mm" in p:
                ax_e.plot(p["t_dimless"], p[f"dNC{c}_mm"], color="k", ls=style, lw=1.6,
                          label=f"dNC{c} ({frame.short(i)})")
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


def summed_over_regions(run, regions, axis=(0.0, 1.0, 0.0)):
    """Per output time: sum of |F|/clench and of F along the clench axis over the regions (NaN
    fields count as 0)."""
    times = np.unique(np.concatenate([run.regions[r]["t_dimless"] for r in regions]))
    times = times[np.isfinite(times)]
    mag, vert = np.zeros_like(times), np.zeros_like(times)
    for r in regions:
        s = run.regions[r]
        i = np.searchsorted(times, s["t_dimless"])
        ok = np.isfinite(s["t_dimless"])
        np.add.at(mag, i[ok], np.nan_to_num(s["F_over_clench"][ok]))
        along = axis[0] * s["Fx_N"] + axis[1] * s["Fy_N"] + axis[2] * s["Fz_N"]
        np.add.at(vert, i[ok], np.nan_to_num(along[ok]))
    return times, mag, vert


# ----------------------------------------------------------------------------------------------
# Virtual T-Scan: teeth.csv, occlusion.csv and the occlusal map


def fdi_parts(fdi):
    """(quadrant, position) of a permanent tooth's FDI number (11-18, 21-28, 31-38, 41-48), or None."""
    quadrant, position = divmod(int(fdi), 10)
    return (quadrant, position) if 1 <= quadrant <= 4 and 1 <= position <= 8 else None


def fdi_jaw(fdi):
    return "upper" if int(fdi) // 10 in (1, 2) else "lower"


def tooth_number(name):
    """36 from "T36" (a region or label name), else None."""
    if isinstance(name, str) and len(name) == 3 and name[0] == "T" and name[1:].isdigit():
        n = int(name[1:])
        return n if fdi_parts(n) else None
    return None


def arch_order(jaw):
    """FDI numbers along an arch as a dental chart lists them: the subject's right molars first."""
    right, left = (1, 2) if jaw == "upper" else (4, 3)
    return [10 * right + p for p in range(8, 0, -1)] + [10 * left + p for p in range(1, 9)]


def check_jaw_column(path, jaws):
    for i, j in enumerate(jaws):
        if j not in JAWS:
            raise RunFolderError(f"{path}: column 'jaw', line {i + 2}: expected 'upper' or 'lower', not {j!r}")


def check_times(path, t):
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        raise RunFolderError(f"{path}: column 'time_s', line {bad[0] + 2}: empty")


def read_teeth(path):
    """teeth.csv as {"time_s": sorted output times, "share": {fdi: share_pct per time (NaN = no row)}}."""
    cols = read_csv_columns(path, TEETH_REQUIRED, JAW_TEXT_COLUMNS)
    check_times(path, cols["time_s"])
    jaws = np.array([str(j).lower() for j in cols["jaw"]], dtype=object)
    check_jaw_column(path, jaws)
    fdi = cols["tooth_fdi"]
    for i, v in enumerate(fdi):
        if not (math.isfinite(v) and v == int(v) and fdi_parts(v)):
            raise RunFolderError(f"{path}: column 'tooth_fdi', line {i + 2}: not the FDI number of a "
                                 f"permanent tooth (11-18, 21-28, 31-38, 41-48): {v:g}")
        if jaws[i] != fdi_jaw(v):
            raise RunFolderError(f"{path}: column 'jaw', line {i + 2}: tooth {int(v)} is in the "
                                 f"{fdi_jaw(v)} jaw, not the {jaws[i]}")
    times = np.unique(cols["time_s"])
    k = np.searchsorted(times, cols["time_s"])
    fdi = fdi.astype(int)
    share = {}
    for n in np.unique(fdi):
        rows = fdi == n
        share[int(n)] = np.full(len(times), math.nan)
        share[int(n)][k[rows]] = cols["share_pct"][rows]
    return {"path": path, "time_s": times, "share": share}


def read_occlusion(path):
    """occlusion.csv as {jaw: {column: array over that jaw's output times}}, cof as a (3, n) array."""
    cols = read_csv_columns(path, OCCLUSION_REQUIRED, JAW_TEXT_COLUMNS)
    check_times(path, cols["time_s"])
    jaws = np.array([str(j).lower() for j in cols["jaw"]], dtype=object)
    check_jaw_column(path, jaws)
    out = {}
    for jaw in JAWS:
        idx = np.flatnonzero(jaws == jaw)
        if idx.size == 0:
            continue
        idx = idx[np.argsort(cols["time_s"][idx], kind="stable")]
        rec = {c: cols[c][idx] for c in OCCLUSION_REQUIRED if c != "jaw"}
        rec["bite_N"] = cols["bite_N"][idx] if "bite_N" in cols else np.full(idx.size, math.nan)
        rec["cof"] = np.vstack([rec["cofx_mm"], rec["cofy_mm"], rec["cofz_mm"]])
        out[jaw] = rec
    return out


def vector3(value):
    """A finite 3-vector from JSON, or None."""
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        return None
    v = [as_float(x) for x in value]
    return np.array(v) if all(x is not None for x in v) else None


def read_vtp_pieces(path):
    """[(points (n, 3), region_id (n,))] of a VTK XML PolyData file with raw appended data (what
    `quern run` writes into contacts/); ValueError for anything else."""
    import re

    with open(path, "rb") as f:
        raw = f.read()
    at = raw.find(b"<AppendedData")
    if at < 0:
        raise ValueError("no raw appended data block")
    head = raw[:at].decode("latin-1")
    root = re.search(r"<VTKFile\b[^>]*>", head)
    attrs = dict(re.findall(r'(\w+)="([^"]*)"', root.group(0) if root else ""))
    if "compressor" in attrs or attrs.get("byte_order", "LittleEndian") != "LittleEndian":
        raise ValueError("compressed or big-endian data")
    header = {"UInt64": np.dtype("<u8"), "UInt32": np.dtype("<u4")}[attrs.get("header_type", "UInt32")]
    tag = raw[at:raw.index(b">", at) + 1].decode("latin-1")
    if 'encoding="raw"' not in tag:
        raise ValueError("appended data not raw")
    start = raw.index(b"_", at + len(tag)) + 1
    types = {"Float64": "<f8", "Float32": "<f4", "Int32": "<i4", "Int64": "<i8", "UInt32": "<u4"}

    def array(tag_text):
        a = dict(re.findall(r'(\w+)="([^"]*)"', tag_text))
        dtype = np.dtype(types[a["type"]])
        offset = start + int(a["offset"])
        nbytes = int(np.frombuffer(raw, header, 1, offset)[0])
        values = np.frombuffer(raw, dtype, nbytes // dtype.itemsize, offset + header.itemsize)
        return values.reshape(-1, int(a.get("NumberOfComponents", "1")))

    pieces = []
    for piece in re.findall(r"<Piece\b.*?</Piece>", head, re.S):
        point_data = re.search(r"<PointData\b.*?</PointData>", piece, re.S)
        points = re.search(r"<Points>.*?</Points>", piece, re.S)
        region = [t for t in re.findall(r"<DataArray\b[^>]*>", point_data.group(0) if point_data else "")
                  if 'Name="region_id"' in t]
        if not points or not region:
            raise ValueError("a piece without Points or point data region_id")
        P = array(re.search(r"<DataArray\b[^>]*>", points.group(0)).group(0))[:, :3]
        r = array(region[0])[:, 0]
        if len(r) != len(P):
            raise ValueError("region_id and Points differ in length")
        pieces.append((P, r))
    return pieces


def first_frame(contacts_dir):
    """The contacts/ frame with the earliest time in contacts.pvd (else frame_00000.vtp), or None."""
    import re

    pvd = os.path.join(contacts_dir, "contacts.pvd")
    if os.path.isfile(pvd):
        try:
            with open(pvd, encoding="utf-8") as f:
                text = f.read()
        except (OSError, UnicodeDecodeError):
            text = ""
        frames = []
        for tag in re.findall(r"<DataSet\b[^>]*>", text):
            a = dict(re.findall(r'(\w+)="([^"]*)"', tag))
            t = as_float(a.get("timestep"))
            if t is not None and a.get("file"):
                frames.append((t, a["file"]))
        if frames:
            return os.path.join(contacts_dir, min(frames)[1])
    path = os.path.join(contacts_dir, "frame_00000.vtp")
    return path if os.path.isfile(path) else None


def frame_tooth_centroids(run):
    """Tooth centroids (mean of each tooth's surface nodes) in the first contacts/ frame: the same
    quantity as summary.json's model.teeth, from the meshes themselves. ({fdi: xyz}, path)."""
    labels = dig(run.summary, "model", "labels")
    contacts = os.path.join(run.dir, "contacts")
    if not isinstance(labels, list) or not os.path.isdir(contacts):
        return {}, None
    path = first_frame(contacts)
    if path is None or not os.path.isfile(path):
        return {}, None
    try:
        pieces = read_vtp_pieces(path)
    except (OSError, ValueError, KeyError, IndexError, TypeError) as e:
        warn(f"{path}: cannot read the tooth positions ({e}); using summary.json's")
        return {}, None
    sums = {}
    for P, region in pieces:
        for r in np.unique(region):
            n = tooth_number(labels[r]) if 0 <= r < len(labels) else None
            if n is None:
                continue
            sel = P[region == r]
            s, c = sums.get(n, (np.zeros(3), 0))
            sums[n] = (s + sel.sum(axis=0), c + len(sel))
    return {n: s / c for n, (s, c) in sums.items() if c}, path


def drop_outliers(centroids):
    """Centroids far off their arch (an arch spans ~60 mm): {fdi: xyz} kept, [fdi] dropped."""
    kept, dropped = dict(centroids), []
    for jaw in JAWS:
        numbers = [n for n in kept if fdi_jaw(n) == jaw]
        if len(numbers) < 4:
            continue
        P = np.array([kept[n] for n in numbers])
        d = np.linalg.norm(P - np.median(P, axis=0), axis=1)
        limit = max(50.0, 4.0 * float(np.median(d)))
        for n, dist in zip(numbers, d):
            if dist > limit:
                dropped.append(n)
                del kept[n]
    return kept, sorted(dropped)


def tooth_centroids(run):
    """{fdi: crown centroid [mm], world frame at the start} for the teeth of teeth.csv.

    summary.json's model.teeth is the contract. When the run's first contacts/ frame is there,
    the centroids are recomputed from it and win where they disagree (a warning names the teeth);
    without it, implausible centroids are dropped. A tooth still without one is placed at the
    mean contact centroid of its region in resultants.csv, if it has one."""
    summary_path = os.path.join(run.dir, "summary.json")
    wanted = sorted(run.teeth["share"])
    listed = dig(run.summary, "model", "teeth")
    from_summary = {}
    if isinstance(listed, dict):
        for name, rec in listed.items():
            n = tooth_number(name)
            if n is not None:
                from_summary[n] = vector3(rec.get("centroid_mm")) if isinstance(rec, dict) else None
    from_frame, frame_path = frame_tooth_centroids(run)

    out, notes = {}, []
    if from_frame:
        off, worst = [], 0.0
        for n in wanted:
            f, s = from_frame.get(n), from_summary.get(n)
            if f is not None:
                out[n] = f
                if n in from_summary and (s is None or np.linalg.norm(s - f) > 0.5):
                    off.append(n)
                    worst = max(worst, float(np.linalg.norm(s - f)) if s is not None else 0.0)
            elif s is not None:
                out[n] = s
        if off:
            how = f" (up to {worst:.3g} mm off)" if worst else ""
            notes.append(f"{summary_path}: model.teeth centroid_mm of {fdi_list(off)} missing or "
                         f"disagreeing with the surfaces in {frame_path}{how}; using the frame's")
    else:
        bad = [n for n in wanted if n in from_summary and from_summary[n] is None]
        out, far = drop_outliers({n: from_summary[n] for n in wanted if from_summary.get(n) is not None})
        if bad or far:
            notes.append(f"{summary_path}: model.teeth centroid_mm of {fdi_list(sorted(bad + far))} "
                         f"{'missing or ' if bad else ''}implausible; not used")

    # Last resort: where the tooth's region touched during the run (resultants.csv).
    guessed, lost = [], []
    for n in wanted:
        if n in out:
            continue
        s = run.regions.get(f"T{n}")
        C = np.vstack([s[f"c{c}_mm"] for c in "xyz"]) if s and all(f"c{c}_mm" in s for c in "xyz") else None
        ok = np.all(np.isfinite(C), axis=0) if C is not None else None
        if ok is not None and ok.any():
            out[n] = C[:, ok].mean(axis=1)
            guessed.append(n)
        else:
            lost.append(n)
    if guessed:
        notes.append(f"teeth {fdi_list(guessed)} placed at their mean contact centroid (resultants.csv)")
    if lost:
        notes.append(f"teeth {fdi_list(lost)} have no position and are left off the occlusal map")
    # Neighbouring crowns are some 5-12 mm apart; far more means positions that cannot be right.
    for jaw in JAWS:
        ns = arch_order(jaw)
        far = [(a, b, float(np.linalg.norm(out[a] - out[b]))) for a, b in zip(ns, ns[1:])
               if a in out and b in out]
        far = [f for f in far if f[2] > NEIGHBOUR_GAP_MM]
        if far:
            a, b, d = max(far, key=lambda f: f[2])
            notes.append(f"the {jaw} arch's tooth positions look scrambled ({len(far)} pairs of "
                         f"neighbouring teeth over {NEIGHBOUR_GAP_MM:g} mm apart, {a}-{b} {d:.0f} mm): "
                         f"the occlusal map will not read right")
    for note in notes:
        warn(note)
    return out


def fdi_list(numbers):
    return ", ".join(str(n) for n in numbers)


def clench_axis(run):
    """summary.json scenario.clench.axis, default [0, 1, 0] (the goat's vertical)."""
    raw = dig(run.summary, "scenario", "clench", "axis")
    v = vector3(raw)
    if v is None or np.linalg.norm(v) < 1e-12:
        if raw is not None:
            warn(f"summary.json: scenario.clench.axis {raw!r} is not a 3-vector; using [0, 1, 0]")
        v = np.array([0.0, 1.0, 0.0])
    return v / np.linalg.norm(v)


def occlusal_basis(centroids, axis):
    """The occlusal map's frame: (origin, e_x, e_y), both unit vectors perpendicular to the clench
    axis. e_y is anterior (molars, FDI positions 6-8, to incisors, 1-2): the incisors at the top.
    e_x is the subject's left (quadrant 3 relative to 4, or 2 relative to 1): the subject's right
    on the viewer's left, as T-Scan and dental charts draw it. That is the occlusal plane seen from
    below: the upper arch's true view, the lower arch's view from above mirrored left to right."""
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)

    def in_plane(v):
        return v - v.dot(a) * a

    def mean_of(quadrants, positions):
        P = [c for n, c in centroids.items() if fdi_parts(n)[0] in quadrants and fdi_parts(n)[1] in positions]
        return np.mean(P, axis=0) if P else None

    anterior = None
    for quadrants in ((3, 4), (1, 2), (1, 2, 3, 4)):
        molars, incisors = mean_of(quadrants, (6, 7, 8)), mean_of(quadrants, (1, 2))
        if molars is not None and incisors is not None:
            v = in_plane(incisors - molars)
            if np.linalg.norm(v) > 1e-6:
                anterior = v / np.linalg.norm(v)
                break
    if anterior is None:
        raise ValueError("no molars (FDI positions 6-8) and incisors (1-2) to tell anterior from")
    left = None
    for lq, rq in ((3, 4), (2, 1)):
        L, R = mean_of((lq,), range(1, 9)), mean_of((rq,), range(1, 9))
        if L is not None and R is not None:
            v = in_plane(L - R)
            v -= v.dot(anterior) * anterior
            if np.linalg.norm(v) > 1e-6:
                left = v / np.linalg.norm(v)
                break
    if left is None:   # one side only: a right-handed anatomical frame has left = axis x anterior
        left = np.cross(a, anterior)
    origin = np.mean(list(centroids.values()), axis=0)
    return origin, left, anterior


def map_times(run, requested):
    """[(index into teeth.csv's times, phase name or None)]: the output times nearest the requested
    t_dimless values, else nearest each phase's end, else the last output time; no repeats."""
    t = run.teeth["t_dimless"]
    if requested:
        wanted = [(v, None) for v in requested]
    else:
        wanted = [(end, name) for name, end in run.phases] or [(float(t[-1]), None)]
    chosen = []
    for value, phase in wanted:
        k = int(np.argmin(np.abs(t - value)))
        if all(k != c[0] for c in chosen):
            chosen.append((k, phase))
    return chosen


def phase_nearest(run, t_dimless):
    """(name, record) of the phase whose end is nearest t_dimless, or (None, None)."""
    if not run.phase_records:
        return None, None
    name, _, record = min(run.phase_records, key=lambda p: abs(p[1] - t_dimless))
    return name, record


# The engine's guidance rule (engine/analysis/occlusion_report.h/.cpp, classifyGuidance, and the
# summary's "no excursion" in engine/io/run_recorder.cpp), for the map's chosen times.
EXCURSION_MM = 0.1        # kExcursion_m: less sideways motion of the control node is no excursion
GUIDING_SHARE = 0.10      # kGuidingShare: a guiding tooth carries this part of the working side
CANINE_DOMINANCE = 0.5    # kCanineDominance: canine guidance when the canine carries half


def read_tooth_vertical(run, axis):
    """{fdi: force along the clench axis [N] per teeth.csv output time} (NaN = no row), or None
    when teeth.csv lacks the force columns."""
    path = run.teeth["path"]
    cols = read_csv_columns(path, TEETH_REQUIRED, JAW_TEXT_COLUMNS)
    missing = [c for c in ("Fx_N", "Fy_N", "Fz_N") if c not in cols]
    if missing:
        warn(f"{path}: no column '{missing[0]}': the map's guidance is the nearest phase end's")
        return None
    times = run.teeth["time_s"]
    k = np.searchsorted(times, cols["time_s"])
    F = np.vstack([cols["Fx_N"], cols["Fy_N"], cols["Fz_N"]])
    vertical = np.nan_to_num(axis @ F)
    fdi = cols["tooth_fdi"].astype(int)
    out = {}
    for n in np.unique(fdi):
        rows = fdi == n
        out[int(n)] = np.full(len(times), math.nan)
        out[int(n)][k[rows]] = vertical[rows]
    return out


def lower_left_direction(centroids, axis):
    """Toward the subject's left: from the mean of the lower right (quadrant 4) crowns' centroids
    to that of the lower left (3), as leftDirection (which weights by surface nodes); zero without
    teeth on both sides."""
    L = [c for n, c in centroids.items() if n // 10 == 3]
    R = [c for n, c in centroids.items() if n // 10 == 4]
    if not L or not R:
        return np.zeros(3)
    v = np.mean(L, axis=0) - np.mean(R, axis=0)
    return v / (np.linalg.norm(v) or 1.0)


def classify_guidance(vertical, lateral_mm):
    """classifyGuidance on {fdi: vertical N} (lower teeth used) and the control node's sideways
    motion [mm] along the subject's left: a dict as summary.json's guidance, with "excursion"
    (False: the summary writes "no excursion"; the rest then follows the heavier side)."""
    lower = {n: v for n, v in vertical.items() if n // 10 in (3, 4) and math.isfinite(v)}
    total = sum(lower.values())
    g = {"lateral_mm": lateral_mm, "excursion": abs(lateral_mm) >= EXCURSION_MM,
         "working_side": "", "guiding_teeth": [], "balancing_contacts": [], "kind": "none",
         "canine_pct": 0.0, "working_side_pct": 0.0}
    if not total > 0:
        return g
    left_pct = 100.0 * sum(v for n, v in lower.items() if n // 10 == 3) / total
    left = lateral_mm > 0 if abs(lateral_mm) > EXCURSION_MM else left_pct >= 100.0 - left_pct
    work = 3 if left else 4
    side = sum(max(0.0, v) for n, v in lower.items() if n // 10 == work)
    canine = sum(max(0.0, v) for n, v in lower.items() if n // 10 == work and n % 10 == 3)
    g["working_side"] = "left" if left else "right"
    g["guiding_teeth"] = sorted(n for n, v in lower.items()
                                if n // 10 == work and side > 0 and v >= GUIDING_SHARE * side)
    g["balancing_contacts"] = sorted(n for n, v in lower.items()
                                     if n // 10 != work and v >= GUIDING_SHARE * total)
    g["canine_pct"] = 100.0 * canine / side if side > 0 else 0.0
    g["working_side_pct"] = 100.0 * side / total
    canine_guides = any(n % 10 == 3 for n in g["guiding_teeth"])
    if not side > 0:
        g["kind"] = "none"
    elif canine >= CANINE_DOMINANCE * side:
        g["kind"] = "canine guidance"
    elif canine_guides and len(g["guiding_teeth"]) >= 2:
        g["kind"] = "group function"
    else:
        g["kind"] = "posterior contact"
    return g


class GuidanceAtTimes:
    """The guidance at any teeth.csv output time, by the engine's rule, from teeth.csv (forces),
    pose.csv (the control node's displacement) and the crowns' positions. Usable (ok) only when
    these are there and the rule gives summary.json's guidance at every phase end it reports."""

    def __init__(self, run, centroids):
        self.ok, self.why = False, ""
        if run.pose is None or not all(f"dNC{c}_mm" in run.pose for c in "xyz"):
            self.why = "no control-node displacement (pose.csv dNC*_mm)"
            return
        axis = clench_axis(run)
        self.vertical = read_tooth_vertical(run, axis)
        if self.vertical is None:
            self.why = "no tooth forces (teeth.csv Fx_N, Fy_N, Fz_N)"
            return
        self.run = run
        self.left = lower_left_direction(centroids, axis)
        self.pose_t = run.pose["t_dimless"]
        self.d = np.vstack([run.pose[f"dNC{c}_mm"] for c in "xyz"])
        self.ok = True
        for name, end, record in run.phase_records:
            expected, at = dig(record, "guidance"), as_float(dig(record, "snapshot_s"))
            if not isinstance(expected, dict) or at is None or at < 0:
                continue
            k = int(np.argmin(np.abs(run.teeth["time_s"] - at)))
            got = self.at(k)
            if expected.get("kind") == "no excursion":
                same = not got["excursion"]
            else:   # older engines classified still phases too: by the heavier side
                same = (got["kind"] == expected.get("kind")
                        and got["working_side"] == expected.get("working_side", got["working_side"])
                        and got["guiding_teeth"] == sorted(int(n) for n in expected.get("guiding_teeth") or []))
            if not same:
                self.ok = False
                self.why = (f"the engine's rule on teeth.csv and pose.csv gives {got['kind']} "
                            f"(working side {got['working_side'] or '-'}, guiding teeth "
                            f"{fdi_list(got['guiding_teeth']) or '-'}) at the end of {name}, "
                            f"summary.json {expected.get('kind')}")
                return

    def at(self, k):
        """The guidance at teeth.csv output time k."""
        t = self.run.teeth["t_dimless"][k]
        i = int(np.argmin(np.abs(self.pose_t - t)))
        d = np.nan_to_num(self.d[:, i])
        return classify_guidance({n: v[k] for n, v in self.vertical.items()}, float(self.left @ d))


def guidance_at_text(t_dimless, g):
    """A few short lines on the guidance at a chosen time (classify_guidance's dict)."""
    head = f"guidance at t/T {t_dimless:.2f}:"
    if not g["excursion"]:
        return "\n".join([head, f"no excursion (the jaw moved {abs(g['lateral_mm']):.2f} mm sideways, "
                                f"< {EXCURSION_MM:g} mm)"])
    if g["kind"] != "none":
        lines = [head, f"{g['kind']}, working side {g['working_side']}"]
    elif g["working_side"]:   # the jaw moved to a side whose teeth do not touch
        lines = [head, f"none: no contact on the working side ({g['working_side']})"]
    else:
        lines = [head, "none: no bite"]
    more = []
    if g["guiding_teeth"]:
        more.append(f"guiding teeth {fdi_list(g['guiding_teeth'])}")
    if g["working_side_pct"] > 0:
        more.append(f"canine {g['canine_pct']:.0f} % of the working side")
    if more:
        lines.append(" · ".join(more))
    if g["working_side"]:
        lines.append(f"working side {g['working_side_pct']:.0f} % of the bite"
                     + (f" · balancing contacts {fdi_list(g['balancing_contacts'])}"
                        if g["balancing_contacts"] else " · no balancing contacts"))
    return "\n".join(lines)


def split_text(shares):
    """'L 2 | R 98 % · ant 0 | post 100 %' of the lower teeth's shares at one time (teeth.csv)."""
    v = {n: max(x, 0.0) for n, x in shares.items() if n // 10 in (3, 4) and math.isfinite(x)}
    total = sum(v.values())
    if not total > 0:
        return "lower teeth: no contact"
    left = 100.0 * sum(x for n, x in v.items() if n // 10 == 3) / total
    front = 100.0 * sum(x for n, x in v.items() if n % 10 <= 3) / total
    return f"lower teeth: L {left:.0f} | R {100 - left:.0f} % · ant {front:.0f} | post {100 - front:.0f} %"


def guidance_text(name, end, guidance):
    """Two short lines on a phase's guidance (summary.json), and the guiding teeth."""
    if not isinstance(guidance, dict):
        return None, []
    teeth = [int(n) for n in guidance.get("guiding_teeth") or [] if as_float(n) is not None]
    kind = str(guidance.get("kind") or "none")
    side = guidance.get("working_side")
    canine = as_float(guidance.get("canine_pct"))
    when = f"at the end of {name.replace('_', ' ')}" + (f", t/T {end:.2f}" if end is not None else "")
    lines = [f"guidance {when}:", kind + (f", working side {side}" if side and kind != "none" else "")]
    more = ([f"guiding teeth {fdi_list(teeth)}"] if teeth else []) + \
           ([f"canines {canine:.0f} %"] if canine is not None else [])
    if more:
        lines.append(" · ".join(more))
    return "\n".join(lines), teeth


def balance_text(occlusion, jaw, time_s):
    """'bite 80 N · L 52 | R 48 % · ant 0 | post 100 %' at the occlusion.csv time nearest time_s."""
    rec = (occlusion or {}).get(jaw)
    if rec is None:
        return "", None
    i = int(np.argmin(np.abs(rec["time_s"] - time_s)))

    def pct(c):
        v = rec[c][i]
        if not math.isfinite(v):
            return "-"
        return f"{0.0 if abs(v) < 0.5 else v:.0f}"  # rounding noise is not "-0"
    bite = rec["bite_N"][i]
    parts = [f"bite {bite:.0f} N"] if math.isfinite(bite) else []
    if not math.isfinite(bite) or bite > 0:
        parts += [f"L {pct('left_pct')} | R {pct('right_pct')} %",
                  f"ant {pct('anterior_pct')} | post {pct('posterior_pct')} %"]
    else:
        parts.append("no contact")
    cof = rec["cof"][:, i]
    return " · ".join(parts), (cof if np.all(np.isfinite(cof)) else None)


def share_label(v):
    return f"{v:.0f}%" if v >= 9.5 else f"{v:.1f}%"


def fig_occlusal_map(run, plt, out_path, requested):
    """A virtual T-Scan: per-tooth share of each jaw's bite on an occlusal view of both arches.
    Returns False (and draws nothing) when no tooth has a position."""
    import matplotlib.patheffects as patheffects
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    from matplotlib.patches import Circle

    teeth = run.teeth
    centroids = tooth_centroids(run)
    try:
        origin, e_x, e_y = occlusal_basis(centroids, clench_axis(run)) if centroids else (None,) * 3
    except ValueError as e:
        warn(f"{teeth['path']}: no occlusal map: {e}")
        return False
    if origin is None:
        warn(f"{teeth['path']}: no occlusal map: no tooth has a position")
        return False

    def to_map(P):
        d = np.asarray(P, dtype=float) - (origin if np.ndim(P) == 1 else origin[:, None])
        return np.array([e_x @ d, e_y @ d])

    xy = {n: to_map(c) for n, c in centroids.items()}
    arches = {jaw: [n for n in arch_order(jaw) if n in xy] for jaw in JAWS}
    # Sizes follow the spacing of neighbouring teeth: a tooth's outline nearly touches the next;
    # a disc's area is proportional to the share, one tooth taking a quarter of the bite filling
    # its outline.
    gaps = [np.linalg.norm(xy[a] - xy[b]) for ns in arches.values() for a, b in zip(ns, ns[1:])]
    spacing = float(np.median(gaps)) if gaps else 8.0
    r_tooth = 0.42 * spacing
    r_full = 2.0 * r_tooth     # disc radius at 100 %

    # Outward normals of each arch, for the FDI numbers (outside) and the shares (inside).
    normals = {}
    for jaw, ns in arches.items():
        if not ns:
            continue
        centre = np.mean([xy[n] for n in ns], axis=0)
        for i, n in enumerate(ns):
            a, b = xy[ns[max(i - 1, 0)]], xy[ns[min(i + 1, len(ns) - 1)]]
            tangent = b - a
            nrm = np.array([-tangent[1], tangent[0]]) if np.linalg.norm(tangent) > 1e-9 else xy[n] - centre
            nrm = nrm / (np.linalg.norm(nrm) or 1.0)
            normals[n] = nrm if nrm @ (xy[n] - centre) >= 0 else -nrm

    chosen = map_times(run, requested)
    shares = {k: {n: s[k] for n, s in teeth["share"].items()} for k, _ in chosen}
    # The guidance at each chosen time by the engine's rule; where that cannot be had (or does not
    # reproduce summary.json's at the phase ends), the nearest phase end's, labelled as such, with
    # the chosen time's own split of the bite.
    guidance = GuidanceAtTimes(run, centroids)
    if not guidance.ok and run.phase_records:
        warn(f"{teeth['path']}: the map shows the guidance at the nearest phase end: {guidance.why}")
    top = max([v for d in shares.values() for v in d.values() if math.isfinite(v)] + [0.0])
    norm = Normalize(0.0, max(10.0, 10.0 * math.ceil(top / 10.0)))
    cmap = plt.get_cmap("turbo")

    pts = np.array(list(xy.values()))
    pad = 2.7 * r_tooth
    xlim = (pts[:, 0].min() - pad, pts[:, 0].max() + pad)
    ylim = (pts[:, 1].min() - pad, pts[:, 1].max() + pad)
    aspect = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])

    rows = [jaw for jaw in JAWS if arches[jaw]]   # the lower arch, then the upper
    n = len(chosen)
    blocks = math.ceil(n / 4)
    ncols = math.ceil(n / blocks)
    # Inches: the panels' width, plus room for the titles (two lines over the lower arch, one
    # over the upper), the guidance under each column, the row labels, colour bar and title.
    panel_w = 4.0
    panel_h = panel_w * aspect
    fig = plt.figure(figsize=(max(8.5, ncols * (panel_w + 0.2) + 1.7),
                              blocks * (len(rows) * (panel_h + 0.35) + 0.9) + 0.8),
                     dpi=110, layout="constrained")
    # A thin empty row between blocks of panels keeps one block's guidance off the next's titles.
    per_block = len(rows) + 1
    grid = fig.add_gridspec(per_block * blocks - 1, ncols,
                            height_ratios=([1.0] * len(rows) + [0.06]) * (blocks - 1) + [1.0] * len(rows))
    stroke = [patheffects.withStroke(linewidth=2.5, foreground="white")]
    all_axes = []
    for c, (k, phase) in enumerate(chosen):
        t_dimless, time_s = teeth["t_dimless"][k], teeth["time_s"][k]
        balancing = []
        if guidance.ok:
            g = guidance.at(k)
            guide = guidance_at_text(t_dimless, g)
            guiding, balancing = (g["guiding_teeth"], g["balancing_contacts"]) if g["excursion"] else ([], [])
        else:
            guide_phase, record = phase_nearest(run, t_dimless)
            guide, guiding = guidance_text(guide_phase, run.phase_end(guide_phase), dig(record, "guidance")) \
                if record else (None, [])
            if guide:
                guide += f"\nat t/T {t_dimless:.2f}, {split_text(shares[k])}"
        phase = phase or next((name for name, end in run.phases if abs(end - t_dimless) < 2e-3), None)
        when = f"t/T = {t_dimless:.2f}  ({time_s:.3g} s)"
        if phase:
            when += f", end of {phase.replace('_', ' ')}"
        for row, jaw in enumerate(rows):
            ax = fig.add_subplot(grid[per_block * (c // ncols) + row, c % ncols])
            all_axes.append(ax)
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            for spine in ax.spines.values():
                spine.set_color("0.8")
            for x, letter in ((0.015, "R"), (0.985, "L")):
                ax.text(x, 0.5, letter, transform=ax.transAxes, ha="left" if x < 0.5 else "right",
                        va="center", fontsize=15, color="0.7", fontweight="bold")
            balance, cof = balance_text(run.occlusion, jaw, time_s)
            what = f"{jaw} arch: {balance}" if balance else f"{jaw} arch"
            ax.set_title(f"{when}\n{what}" if row == 0 else what, fontsize=9.5)
            if c % ncols == 0:
                ax.set_ylabel(f"{jaw} arch", fontsize=11, fontweight="bold")
            if row == len(rows) - 1 and guide:   # under the column: it holds for both arches
                ax.set_xlabel(guide, fontsize=9, color="0.15")

            ns = arches[jaw]
            # share_pct <= 0 (or no row) is no contact: the force along the clench axis may
            # come out a hair negative on a tooth that only grazes.
            values = {m: shares[k].get(m, math.nan) for m in ns}
            loaded = sorted((v, m) for m, v in values.items() if math.isfinite(v) and v > 0)
            for v, m in reversed(loaded):   # largest first, so small discs stay on top
                r = max(r_full * math.sqrt(v / 100.0), 0.22 * r_tooth)
                ax.add_patch(Circle(xy[m], r, facecolor=cmap(norm(v)), edgecolor="0.15", lw=0.6,
                                    alpha=0.9, zorder=3))
            for m in ns:
                ring = m in guiding or m in balancing
                ax.add_patch(Circle(xy[m], r_tooth, fill=False, edgecolor="k" if ring else "0.55",
                                    lw=2.2 if ring else 0.9, ls="--" if m in balancing else "-", zorder=4))
                v = values[m]
                r = max(r_full * math.sqrt(v / 100.0), r_tooth) if math.isfinite(v) and v > 0 else r_tooth
                ax.text(*(xy[m] + normals[m] * (r + 0.75 * r_tooth)), str(m), ha="center", va="center",
                        fontsize=7.5, color="0.3", zorder=6, path_effects=stroke)
            for v, m in loaded:
                r = max(r_full * math.sqrt(v / 100.0), r_tooth)
                ax.text(*(xy[m] - normals[m] * (r + 0.8 * r_tooth)), share_label(v), ha="center",
                        va="center", fontsize=8, fontweight="bold", color="k", zorder=7,
                        path_effects=stroke)
            rec = (run.occlusion or {}).get(jaw)
            if rec is not None:
                path = to_map(rec["cof"])
                ax.plot(path[0], path[1], color="0.35", lw=1.1, alpha=0.45, zorder=5)
                if cof is not None:
                    p = to_map(cof)
                    ax.plot(p[0], p[1], marker="X", ms=12, mfc="k", mec="white", mew=1.2, ls="",
                            zorder=8)
    colourbar = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=all_axes,
                             shrink=0.5 if blocks == 1 else 0.35, aspect=25, pad=0.02)
    colourbar.set_label("tooth's share of its jaw's bite  [%]")
    first = dig(run.summary, "occlusion", "first_contact")
    first = (f"; first contact {first.get('tooth')} at {as_float(first.get('time_s')):.3g} s"
             if isinstance(first, dict) and as_float(first.get("time_s")) is not None else "")
    key = ("incisors up, subject's right on the left · disc area and colour: the tooth's share "
           "(teeth.csv) · hollow: no contact · bold ring: guiding tooth, dashed: balancing contact · "
           "×: centre of force "
           "(occlusion.csv), grey: its path over the run")
    fig.suptitle(f"{run.name}: per-tooth share of the bite, occlusal view (virtual T-Scan){first}\n"
                 + textwrap.fill(key, int(13 * fig.get_figwidth())), fontsize=10.5)
    # "tight": the guidance under the bottom panels is never cut off, whatever the arch's shape.
    fig.savefig(out_path, bbox_inches="tight", pad_inches=0.15)
    plt.close(fig)
    return True


def table_cell(v, spec, width=9):
    return f"{v:{spec}}".rjust(width) if math.isfinite(v) else "-".rjust(width)


def print_tooth_shares(run, times):
    """Each tooth's share of its jaw's bite (and the jaw's balance) at the teeth.csv output time
    nearest each requested t_dimless; '-' = no contact."""
    teeth = run.teeth
    t = teeth["t_dimless"]
    ks = [int(np.argmin(np.abs(t - v))) for v in times]
    name_w = 20
    print()
    print(f"# {run.name}: each tooth's share [%] of its jaw's bite (teeth.csv) at the output time "
          f"nearest each requested t_dimless; - = no contact")
    print("t_req".ljust(name_w) + "".join(table_cell(v, ".3f") for v in times))
    print("t_used".ljust(name_w) + "".join(table_cell(t[k], ".3f") for k in ks))
    for jaw in JAWS:
        numbers = [n for n in arch_order(jaw) if n in teeth["share"]]
        if not numbers:
            continue
        print(f"# {jaw} arch, from the subject's right molars to the left")
        total = np.zeros(len(ks))
        for n in numbers:
            values = np.array([teeth["share"][n][k] for k in ks])
            values = np.where(values > 0, values, math.nan)
            total += np.nan_to_num(values)
            print(str(n).ljust(name_w) + "".join(table_cell(v, ".1f") for v in values))
        print(f"{jaw}_sum".ljust(name_w) + "".join(table_cell(v, ".1f") for v in total))
        rec = (run.occlusion or {}).get(jaw)
        if rec is not None:
            at = [int(np.argmin(np.abs(rec["time_s"] - teeth["time_s"][k]))) for k in ks]
            for column in ("bite_N", "left_pct", "right_pct", "anterior_pct", "posterior_pct"):
                print(f"{jaw}_{column}".ljust(name_w) + "".join(table_cell(rec[column][i], ".1f") for i in at))


# ----------------------------------------------------------------------------------------------
# --compare: cases overlaid (quern compare)

# One line style per case (the first, the reference, solid) and, where colour means the case
# (the bar chart), one colour per case: greys and earth tones, apart from the regions' colours.
CASE_STYLES = ["-", "--", ":", "-.", (0, (6, 1.5, 1, 1.5, 1, 1.5)), (0, (9, 3)), (0, (1, 3)),
               (0, (4, 1.5, 1, 1.5))]
CASE_COLOURS = ["#4a4a4a", "#2a9d8f", "#e9a23b", "#7b5ea7", "#8ab17d", "#c8553d", "#5fa8d3", "#b5838d"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "<"]


def case_style(k):
    return CASE_STYLES[k % len(CASE_STYLES)]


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


def legend_size(title, handles, ncol):
    """(width, height) in inches of one legend, estimated (9.5 pt labels, 3.2 em handles)."""
    ncol = max(1, min(ncol, len(handles)))
    widest = max([len(h.get_label()) for h in handles] + [1])
    width = max(ncol * (0.075 * widest + 0.75), 0.08 * len(title))
    return width, 0.38 + 0.25 * math.ceil(len(handles) / ncol)


def legend_layout(groups, fig_width):
    """'row' (side by side) when the legends fit across the figure, else 'stack'; and the
    inches the legends take at the bottom of the figure."""
    sizes = [legend_size(*g) for g in groups]
    if sum(w for w, _ in sizes) + 0.5 * len(sizes) <= 0.95 * fig_width:
        return "row", 0.15 + max(h for _, h in sizes)
    return "stack", 0.15 + sum(h + 0.05 for _, h in sizes)


def legend_height(groups, fig_width):
    return legend_layout(groups, fig_width)[1]


def finish_figure(plt, fig, legends, title, out_path, fontsize=12.5):
    """The legends under the panels, the title over them, and the PNG."""
    legend_row(fig, legends)
    fig.suptitle(title, fontsize=fontsize)
    fig.savefig(out_path)
    plt.close(fig)


def legend_row(fig, groups):
    """Legends along the bottom of the figure, side by side if they fit, else one above the
    other: [(title, handles, ncol)]."""
    H = fig.get_figheight()
    mode, height = legend_layout(groups, fig.get_figwidth())
    n = len(groups)
    top = height - 0.05
    for k, (title, handles, ncol) in enumerate(groups):
        x = (k + 0.5) / n if mode == "row" else 0.5
        fig.legend(handles=handles, title=title, loc="upper center", bbox_to_anchor=(x, top / H),
                   ncol=ncol, frameon=False, fontsize=9.5, title_fontsize=10, handlelength=3.2)
        if mode == "stack":
            top -= legend_size(title, handles, ncol)[1] + 0.05


def bottom_margin(fig, groups, below_axes=0.62):
    """subplots' bottom (figure fraction): the legends plus the x tick labels and axis label."""
    return (legend_height(groups, fig.get_figwidth()) + below_axes) / fig.get_figheight()


def label_phase_ends(ax, run):
    """' clench ends' at the top of a panel, inside it (the panel's title stays clear)."""
    for name, end in run.phases:
        if 0 < end < 0.999:
            ax.text(end, 0.98, f" {name.replace('_', ' ')} ends", transform=ax.get_xaxis_transform(),
                    ha="left", va="top", fontsize=8, color="0.3")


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
    from matplotlib.ticker import PercentFormatter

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
    point_name = "action point" if prefix == "a" else "pierce point"
    shown = regions + [j for j in joints if j not in regions]
    legends = [("region (colour)", region_handles(colours, shown), len(shown)),
               ("case (line style)", case_handles(names), 1)]
    fig = plt.figure(figsize=(12, 11.4 + legend_height(legends, 12)), dpi=100)
    gs = fig.add_gridspec(2, 1, height_ratios=[3.6, 6.6], hspace=0.16, left=0.09, right=0.97,
                          top=1 - 0.8 / fig.get_figheight(), bottom=bottom_margin(fig, legends))

    ax_a = fig.add_subplot(gs[0])
    for k, run in enumerate(runs):
        for r in regions:
            s = run.regions.get(r)
            if s is not None:
                ax_a.plot(s["t_dimless"], s["F_over_clench"], color=colours[r], ls=case_style(k),
                          lw=2.1 if k == 0 else 1.8, zorder=3 if k == 0 else 2)
    ax_a.set_ylabel("|F| / clench force  [-]")
    ax_a.set_title("(a) resultant contact force per region", fontsize=11, loc="left")
    lo, hi = ax_a.get_ylim()
    ax_a.set_ylim(min(lo, 0), hi * 1.08)

    block = gs[1].subgridspec(3, 1, hspace=0.1)
    axes = [ax_a]
    for row, coord in enumerate(COORDS):
        ax = fig.add_subplot(block[row], sharex=ax_a)
        axes.append(ax)
        for k, run in enumerate(runs):
            for r in joints:
                s = run.regions.get(r)
                if s is not None:
                    ax.plot(s["t_dimless"], s[f"{prefix}{coord}_mm"], color=colours[r],
                            ls=case_style(k), lw=2.1 if k == 0 else 1.8, zorder=3 if k == 0 else 2)
        ax.set_ylabel(f"{prefix}{coord}  [mm]\n{frame.short(row)}", fontsize=9.5)
        if row == 0:
            ax.set_title(f"(b) {point_name} coordinates, joints", fontsize=11, loc="left")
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
                  f"joints' {point_name}s (seed Fig. 6)", out_path, 13)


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


# ----------------------------------------------------------------------------------------------
# --sweep: results against the swept parameters (quern sweep)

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
    cols = read_csv_columns(csv_path, ["case"] + params + SWEEP_REQUIRED[1:], SWEEP_TEXT_COLUMNS)
    for p in params:
        bad = np.flatnonzero(~np.isfinite(cols[p]))
        if bad.size:
            raise RunFolderError(f"{csv_path}: column '{p}', line {bad[0] + 2}: empty")
    ids = [str(c.get("id")) for c in cases if isinstance(c, dict) and "id" in c]
    present = set(cols["case"])
    return {"name": str(index.get("name") or os.path.basename(os.path.normpath(sweep_dir))),
            "parameters": params, "cols": cols, "path": csv_path,
            "cases": len(ids) or len(present), "missing": [i for i in ids if i not in present]}


def ordered_unique(values):
    out = []
    for v in values:
        if v not in out:
            out.append(v)
    return out


def sweep_figure(sweep, plt, metric, what, ylabel, out_path, percent):
    from matplotlib.lines import Line2D
    from matplotlib.ticker import PercentFormatter

    cols, params = sweep["cols"], sweep["parameters"]
    first, rest = params[0], params[1:]
    phases = ordered_unique(cols["phase"])
    names = ordered_unique(cols["region"])
    order = [r for r in MAIN_REGIONS if r in names] + [r for r in names if r not in MAIN_REGIONS]
    regions = order
    if len(order) > MAX_PLOTTED_REGIONS:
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
        tick_extra = {x: "\n".join(f"{v:g}" for v in next(iter(k))) for x, k in zipped.items()}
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
                          label=", ".join(f"{p} = {v:g}" for p, v in zip(rest, key)))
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
             "|F| / clench force  [-]", False)):
        path = os.path.join(out_dir, name)
        sweep_figure(sweep, plt, metric, what, ylabel, path, percent)
        written.append(path)
    return written


def pyplot():
    """matplotlib only once the inputs are read: a malformed folder is reported without its
    import-time chatter."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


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

    own, note = own_regions(run.order)
    print(f"# {run.name}: vertical share [%] at the output time nearest each requested t_dimless")
    print(f"# sum: sum over own regions ({note})")
    print("t_req".ljust(name_w) + "".join(fmt(t, ".3f") for t in times))
    print("t_used".ljust(name_w) + "".join(fmt(t, ".3f") for t in used))
    for r in run.order:
        print(r.ljust(name_w) + "".join(fmt(v, ".1f") for v in table[r]))
    sums = [sum(v for v in (table[r][k] for r in own) if math.isfinite(v)) for k in range(len(times))]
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


class UsageError(Exception):
    """A command line that asks for two things at once, or for nothing: one line, exit code 2."""


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="quern_plot",
        description="Plot a Quern run folder as the seed paper's Figs 4, 5 and 6; overlay cases "
                    "(--compare) or plot a parameter sweep (--sweep).")
    parser.add_argument("run_dir", metavar="RUN_DIR", nargs="?",
                        help="folder written by `quern run --out`")
    parser.add_argument("--compare", metavar="RUN_DIR", nargs="+",
                        help="overlay these run folders (the first is the reference) into "
                             "OUT_DIR/compare_*.png; needs --out")
    parser.add_argument("--sweep", metavar="SWEEP_DIR",
                        help="plot a sweep folder (sweep.json, sweep.csv) into "
                             "SWEEP_DIR/sweep_shares.png and sweep_forces.png")
    parser.add_argument("--out", metavar="OUT_DIR",
                        help="where to write the PNGs (default RUN_DIR or SWEEP_DIR)")
    parser.add_argument("--times", metavar="T1,T2", type=parse_times, nargs="+",
                        help="print the regions' vertical shares (and, with teeth.csv, the teeth's "
                             "shares) at these t_dimless values, and draw the occlusal map at them "
                             "(default: at the end of each phase)")
    parser.add_argument("--point", choices=["action", "pierce"], default="action",
                        help="plot the action point a (default; nearest the origin on the central "
                             "axis) or the pierce point p (where the axis meets the upper surface)")
    args = parser.parse_args(argv)
    # "--times 0.2,0.4 0.9" gives [[0.2, 0.4], [0.9]].
    times = [t for group in args.times or [] for t in group]

    try:
        modes = [m for m, given in (("RUN_DIR", args.run_dir), ("--compare", args.compare),
                                    ("--sweep", args.sweep)) if given]
        if len(modes) != 1:
            raise UsageError("give one of RUN_DIR, --compare RUN_DIR RUN_DIR ... or --sweep SWEEP_DIR"
                             + (f", not {' and '.join(modes)}" if modes else ""))
        if times and not args.run_dir:
            raise UsageError(f"--times applies to a single run folder, not to {modes[0]}")
        if args.compare is not None:
            if len(args.compare) < 2:
                raise UsageError("--compare needs at least two run folders")
            if not args.out:
                raise UsageError("--compare needs --out OUT_DIR")
            written = compare_runs(args.compare, args.out, args.point)
        elif args.sweep is not None:
            written = plot_sweep(args.sweep, args.out or args.sweep)
        else:
            written = plot_run(args.run_dir, args.out or args.run_dir, args.point, times)
        # With a table on stdout, the list of files goes to stderr to keep stdout parseable.
        for path in written:
            print(f"wrote {path}", file=sys.stderr if times else sys.stdout)
    except UsageError as e:
        print(f"quern_plot: error: {e}", file=sys.stderr)
        return 2
    except RunFolderError as e:
        print(f"quern_plot: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"quern_plot: error: {e.filename or ''}: {e.strerror or e}", file=sys.stderr)
        return 1
    return 0


def plot_run(run_dir, out_dir, point, times):
    """The single-run mode: figs 4-6, the occlusal map (with teeth.csv) and the --times tables."""
    if not os.path.isdir(run_dir):
        raise RunFolderError(f"{run_dir}: not a directory")
    run = Run(run_dir, point=point)
    os.makedirs(out_dir, exist_ok=True)
    plt = pyplot()

    regions = run.plotted_regions()
    colours = region_colours(run.order)
    written = []
    for name, draw in (("fig4_action_points.png", fig4_action_points),
                       ("fig5_vertical_shares.png", fig5_vertical_shares),
                       ("fig6_forces_and_points.png", fig6_forces_and_points)):
        path = os.path.join(out_dir, name)
        draw(run, plt, colours, regions, path)
        written.append(path)
    # The virtual T-Scan needs teeth: goat runs have no teeth.csv and get no occlusal map.
    if run.teeth is not None:
        path = os.path.join(out_dir, "fig_occlusal_map.png")
        if fig_occlusal_map(run, plt, path, times):
            written.append(path)
    if times:
        print_shares(run, times)
        if run.teeth is not None:
            print_tooth_shares(run, times)
    return written


if __name__ == "__main__":
    sys.exit(main())
