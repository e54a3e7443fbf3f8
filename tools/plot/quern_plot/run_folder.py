"""A run folder (docs/outputs.md) reshaped from tidy rows into one time series per region: Run.
resultants.csv is required; pose.csv, summary.json, teeth.csv, occlusion.csv and guidance.csv
are read when they are there."""

import math
import os

import numpy as np

from .errors import RunFolderError, warn
from .fdi import fdi_jaw, fdi_parts
from .frame import run_frame
from .guidance import load_timeline
from .points import POINT_PREFIX, point_choice
from .regions import MAIN_REGIONS, MAX_PLOTTED_REGIONS
from .tables import as_float, check_times, dig, force_magnitude, read_csv_columns, read_json_object

# Columns of resultants.csv the figures cannot do without. The contract has more (docs/outputs.md);
# the others (resultant, c*, p*, ...) are used when present.
RESULTANT_REQUIRED = ["t_dimless", "region", "Fx_N", "Fy_N", "Fz_N", "ax_mm", "ay_mm", "az_mm",
                      "vertical_share_pct", "F_over_clench"]
RESULTANT_TEXT_COLUMNS = {"region", "resultant"}
POSE_REQUIRED = ["t_dimless"]
# The virtual T-Scan's inputs; only these columns are needed for the map.
TEETH_REQUIRED = ["time_s", "tooth_fdi", "jaw", "share_pct"]
OCCLUSION_REQUIRED = ["time_s", "jaw", "left_pct", "right_pct", "anterior_pct", "posterior_pct",
                      "cofx_mm", "cofy_mm", "cofz_mm"]
JAW_TEXT_COLUMNS = {"jaw"}
JAWS = ("lower", "upper")   # the map's row order: the lower arch first, as a T-Scan reads


def read_summary(path):
    """summary.json is optional; only a file that exists but is not JSON is an error."""
    if not os.path.isfile(path):
        warn(f"{path}: not found; no scenario name, phases or clench force from it")
        return {}
    return read_json_object(path)


def incomplete_reason(summary):
    """Why summary.json says the run did not complete ("" if it did, or does not say)."""
    if not isinstance(summary, dict) or summary.get("completed", True) is not False:
        return ""
    t = as_float(dig(summary, "run", "simulated_s"))
    at = f" at t = {t:.4g} s" if t is not None else ""
    status = summary.get("status")
    if status == "stopped":
        return f"stopped by {summary.get('stopped_by', 'a signal')}{at}"
    if status == "running":
        return "did not finish: killed, or still running"
    return f"failed{at}"


def check_jaw_column(path, jaws):
    for i, j in enumerate(jaws):
        if j not in JAWS:
            raise RunFolderError(f"{path}: column 'jaw', line {i + 2}: expected 'upper' or 'lower', not {j!r}")


def read_teeth(path):
    """teeth.csv as {"time_s": sorted output times, "share": {fdi: share_pct per time (NaN = no
    row)}, "force": {fdi: F_N per time} (when the column is there)}."""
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
    out = {"path": path, "time_s": times, "share": {}, "force": {}}
    for column, key in (("share_pct", "share"), ("F_N", "force")):
        if column not in cols:
            continue
        for n in np.unique(fdi):
            rows = fdi == n
            out[key][int(n)] = np.full(len(times), math.nan)
            out[key][int(n)][k[rows]] = cols[column][rows]
    return out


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


def region_series(cols):
    """{region: {column: values in time order}} and the regions in file order. An action point
    means nothing unless the resultant is a force on a central axis: blanked otherwise."""
    regions, order = {}, []
    for name in cols["region"]:
        if name not in regions:
            regions[name] = None
            order.append(name)
    for name in order:
        idx = np.flatnonzero(cols["region"] == name)
        idx = idx[np.argsort(cols["t_dimless"][idx], kind="stable")]
        series = {k: v[idx] for k, v in cols.items() if k not in RESULTANT_TEXT_COLUMNS}
        if "resultant" in cols:
            kind = cols["resultant"][idx]
            series["resultant"] = kind
            for c in ("ax_mm", "ay_mm", "az_mm"):
                series[c] = np.where(kind != "force", np.nan, series[c])
        regions[name] = series
    return regions, order


class Run:
    """One run folder. point: which point of each region's resultant the figures draw
    (points.POINT_CHOICES). case=True: one case of --compare, which needs summary.json (the case's
    name and phases) and neither pose.csv nor the T-Scan files."""

    def __init__(self, run_dir, point="pierce", case=False):
        self.dir = run_dir
        self.point_name = point_choice(point)
        self.point_prefix = POINT_PREFIX[self.point_name]
        res_path = os.path.join(run_dir, "resultants.csv")
        # resultants.csv first: a malformed folder then fails before anything else is said.
        cols = read_csv_columns(res_path, RESULTANT_REQUIRED, RESULTANT_TEXT_COLUMNS)
        missing = [f"{self.point_prefix}{c}_mm" for c in "xyz" if f"{self.point_prefix}{c}_mm" not in cols]
        if missing:
            raise RunFolderError(f"{res_path}: missing column '{missing[0]}' (needed by --point "
                                 f"{self.point_name})")
        summary_path = os.path.join(run_dir, "summary.json")
        if case and not os.path.isfile(summary_path):
            raise RunFolderError(f"{summary_path}: file not found (--compare takes each case's name "
                                 f"and phases from it)")
        # The T-Scan files next, so that a malformed one also fails before any warning.
        self.teeth = self.occlusion = None
        teeth_path = os.path.join(run_dir, "teeth.csv")
        occlusion_path = os.path.join(run_dir, "occlusion.csv")
        if os.path.isfile(teeth_path) and not case:
            self.teeth = read_teeth(teeth_path)
            if os.path.isfile(occlusion_path):
                self.occlusion = read_occlusion(occlusion_path)
        self.regions, order = region_series(cols)
        # Main regions first in the seed's order, then the rest as they appear in the file.
        self.order = [r for r in MAIN_REGIONS if r in self.regions] + \
                     [r for r in order if r not in MAIN_REGIONS]

        self.summary = read_summary(summary_path)
        self.pose = None
        pose_path = os.path.join(run_dir, "pose.csv")
        if not case:
            if os.path.isfile(pose_path):
                self.pose = read_csv_columns(pose_path, POSE_REQUIRED, set())
            else:
                warn(f"{pose_path}: not found; no control-node panel")

        self.name = dig(self.summary, "scenario", "name") or os.path.basename(os.path.normpath(run_dir))
        # A run that did not complete is drawn as far as it got, and every title and legend says so.
        self.incomplete = incomplete_reason(self.summary)
        if self.incomplete:
            warn(f"{run_dir}: an incomplete run ({self.incomplete}): drawn as far as it got")
            self.name += f" [incomplete: {self.incomplete}]"
        self.clench_N = self._clench(cols)
        self.duration_s = self._duration(cols) or as_float(dig(self.summary, "scenario", "time", "duration_s"))
        self.phases = self._phases()
        self.guidance = None
        if self.teeth is not None:
            self._time_tscan(occlusion_path)
            self.guidance = load_timeline(run_dir, self.duration_s)
        self._frame = None

    def _time_tscan(self, occlusion_path):
        duration = self.duration_s or float(np.max(self.teeth["time_s"])) or 1.0
        self.teeth["t_dimless"] = self.teeth["time_s"] / duration
        if self.occlusion is None:
            warn(f"{occlusion_path}: not found; no centre of force or balance on the occlusal map")
        else:
            for jaw in self.occlusion.values():
                jaw["t_dimless"] = jaw["time_s"] / duration

    def _clench(self, cols):
        total = as_float(dig(self.summary, "clench", "total_N"))
        if total and total > 0:
            return total
        # Without summary.json the clench force follows from |F| / F_over_clench on any row.
        F = force_magnitude(cols)
        ratio = cols["F_over_clench"]
        ok = np.isfinite(F) & np.isfinite(ratio) & (ratio > 1e-9)
        return float(np.median(F[ok] / ratio[ok])) if ok.any() else None

    def _duration(self, cols):
        if "time_s" not in cols:
            return None
        ok = np.isfinite(cols["time_s"]) & np.isfinite(cols["t_dimless"]) & (cols["t_dimless"] > 0)
        return float(np.median(cols["time_s"][ok] / cols["t_dimless"][ok])) if ok.any() else None

    def _phases(self):
        """[(name, end_t_dimless)] from summary.json (end_s converted if end_t_dimless is absent);
        the phases' own records too (per-tooth shares, balance, guidance, maxima)."""
        phases = dig(self.summary, "phases")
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
        if self._frame is None:
            self._frame = run_frame(self)
        return self._frame

    def point(self, region):
        """(x, y, z) of the drawn point of a region's resultant (the point choice's columns)."""
        s = self.regions[region]
        p = self.point_prefix
        return s[f"{p}x_mm"], s[f"{p}y_mm"], s[f"{p}z_mm"]

    def first_contact_text(self):
        """'first contact T38 at 0.002 s' (with its ties) from summary.json, or ''."""
        first = dig(self.summary, "occlusion", "first_contact")
        t = as_float(first.get("time_s")) if isinstance(first, dict) else None
        if t is None:
            return ""
        ties = [str(n) for n in first.get("ties") or []]
        tied = f" (tied with {', '.join(ties)})" if ties else ""
        return f"first contact {first.get('tooth')}{tied} at {t:.3g} s"
