#!/usr/bin/python3
"""Test of tools/plot/quern_plot.py on synthetic run folders (exit code 0 = pass).

    /usr/bin/python3 tests/tools/plot_test.py [PATH/TO/quern_plot.py] [--keep DIR]

The synthetic run follows docs/outputs.md: four regions LDA, RDA, LJ, RJ over t_dimless 0..1,
a static clench with the seed's shares (18/14/32/36 %) until 0.5, then a shift of the load to
RDA + LJ while LDA and RJ lose contact (blank action points and centroids): a goat-style run,
without teeth.csv, so without an occlusal map.

The synthetic human run adds the virtual T-Scan outputs (teeth.csv, occlusion.csv, summary.json's
model.teeth, guidance): 32 FDI teeth on a parabolic arch in the F1 frame, a clench in which the
molars carry most, then an excursion to the right in which the left teeth drop out. Its
fig_occlusal_map.png, the per-tooth --times table, the map's orientation, tooth positions from a
contacts/ frame and malformed teeth.csv/occlusion.csv are checked.

The same run in the human F1 frame (clench axis +z) checks that fig 4's views and axis names and
fig 6's clench-axis total follow summary.json's clench axis (the labels are read back from the
matplotlib figures). A run with unions of teeth checks that the --times sum and fig 6(b) add up
only the own regions. --compare is run on two goat-style cases (and a per-tooth third), --sweep on
synthetic sweep folders (9 cases of one parameter, a 3 x 3 grid of two, a 2 x 2 x 2 grid of
three); malformed case and sweep folders must give one error line.

--keep DIR writes the synthetic runs and their PNGs into DIR and leaves them there, for looking at.
"""

import argparse
import contextlib
import csv
import io
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "tools", "plot", "quern_plot.py"))
FIGURES = ["fig4_action_points.png", "fig5_vertical_shares.png", "fig6_forces_and_points.png"]

CLENCH_N = 659.0      # the seed's total clench force
DURATION_S = 0.4
RESULTANT_COLUMNS = ["time_s", "t_dimless", "region", "resultant", "Fx_N", "Fy_N", "Fz_N",
                     "Mx_Nm", "My_Nm", "Mz_Nm", "ax_mm", "ay_mm", "az_mm", "cx_mm", "cy_mm", "cz_mm",
                     "px_mm", "py_mm", "pz_mm", "Mcx_Nm", "Mcy_Nm", "Mcz_Nm", "contact_nodes",
                     "area_mm2", "max_pen_mm", "vertical_share_pct", "F_over_clench"]
STATIC_SHARES = {"LDA": 18.0, "RDA": 14.0, "LJ": 32.0, "RJ": 36.0}

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAIL: {message}")
    return condition


# ----------------------------------------------------------------------------------------------
# Synthetic run folder


def smoothstep(u):
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3 - 2 * u)


def synthetic_series(t):
    """Per region: vertical share [%] and (contact point [mm], force direction) against t."""
    s = smoothstep((t - 0.5) / 0.3)                     # the side shift, 0.5 -> 0.8
    lda = STATIC_SHARES["LDA"] * (1 - smoothstep((t - 0.5) / 0.12))
    rj = STATIC_SHARES["RJ"] * (1 - smoothstep((t - 0.5) / 0.2))
    rest = 100.0 - lda - rj
    w = 14.0 / 46.0 + (0.55 - 14.0 / 46.0) * s         # RDA's part of what is left
    shares = {"LDA": lda, "RDA": rest * w, "LJ": rest * (1 - w), "RJ": rj}
    # Contact points move a few mm as the lower jaw slides to the right (+z).
    points = {"LDA": (np.full_like(t, 50.0) - 3 * s, np.full_like(t, -10.0), -24.0 + 4 * s),
              "RDA": (50.0 + 4 * s, -10.0 + 1.5 * s, 24.0 - 5 * s),
              "LJ": (-38.0 + 3 * s, np.full_like(t, 14.0), -42.0 + 3 * s),
              "RJ": (-38.0 + 2 * s, np.full_like(t, 14.0), 42.0 + 2 * s)}
    # Mostly vertical forces on the upper jaw, with lateral parts growing on the working side.
    lateral = {"LDA": (0.04, -0.05 + 0 * s), "RDA": (0.05, 0.05 + 0.30 * s),
               "LJ": (-0.04, -0.03 + 0.15 * s), "RJ": (-0.04, 0.03 + 0 * s)}
    total_y = CLENCH_N * (1 + 0.15 * s + 0.03 * np.exp(-t / 0.03) * np.cos(2 * np.pi * t / 0.04))
    return shares, points, lateral, total_y, s


def fmt(v):
    return "" if v is None or not np.isfinite(v) else f"{v:.6g}"


# The goat frame (x anterior, y up = the clench axis, z right) to F1's (x the subject's left,
# y posterior, z superior = the clench axis): a proper rotation, so moments transform alike.
GOAT_TO_F1 = np.array([[0, 0, -1], [-1, 0, 0], [0, 1, 0]], dtype=float)


def write_run(run_dir, extra_regions=0, steps=200, frame="goat"):
    """Write resultants.csv, pose.csv and summary.json; extra_regions adds per-tooth regions.
    frame="F1" writes the same run in the human F1 frame (clench axis +z in summary.json)."""
    os.makedirs(run_dir, exist_ok=True)
    R = GOAT_TO_F1 if frame == "F1" else np.eye(3)
    t = np.linspace(0.0, 1.0, steps + 1)
    shares, points, lateral, total_y, s = synthetic_series(t)
    rows, sum_F = [], np.zeros((3, len(t)))
    for r in STATIC_SHARES:
        Fy = shares[r] / 100 * total_y
        F = R @ np.vstack([lateral[r][0] * Fy, Fy, lateral[r][1] * Fy])
        P = R @ np.vstack(points[r])
        sum_F += F
        last_contact = np.flatnonzero(Fy > 1e-6)
        for i in range(len(t)):
            f, p = F[:, i], P[:, i]
            row = {"time_s": t[i] * DURATION_S, "t_dimless": t[i], "region": r}
            if Fy[i] <= 1e-6:
                row.update(resultant="none", Fx_N=0, Fy_N=0, Fz_N=0, Mx_Nm=0, My_Nm=0, Mz_Nm=0,
                           Mcx_Nm=0, Mcy_Nm=0, Mcz_Nm=0, contact_nodes=0, area_mm2=0, max_pen_mm=0,
                           vertical_share_pct=0, F_over_clench=0)
            else:
                M = np.cross(p / 1000.0, f)
                couple_only = i == last_contact[-1] and len(last_contact) < len(t)
                a = np.cross(f, M) / f.dot(f) * 1000.0
                row.update(resultant="couple" if couple_only else "force",
                           Fx_N=f[0], Fy_N=f[1], Fz_N=f[2], Mx_Nm=M[0], My_Nm=M[1], Mz_Nm=M[2],
                           cx_mm=p[0], cy_mm=p[1], cz_mm=p[2], Mcx_Nm=0, Mcy_Nm=0, Mcz_Nm=0,
                           contact_nodes=int(3 + shares[r][i] * 4), area_mm2=shares[r][i] * 1.7,
                           max_pen_mm=0.02 + 0.0004 * shares[r][i], vertical_share_pct=shares[r][i],
                           F_over_clench=np.linalg.norm(f) / CLENCH_N)
                if not couple_only:   # a pure couple has no action point and no pierce point
                    row.update(ax_mm=a[0], ay_mm=a[1], az_mm=a[2], px_mm=p[0], py_mm=p[1], pz_mm=p[2])
            rows.append(row)
    # Per-tooth regions that never touch: all-blank geometry, to exercise the >8-region path.
    for k in range(extra_regions):
        for i in range(len(t)):
            rows.append({"time_s": t[i] * DURATION_S, "t_dimless": t[i], "region": f"T{31 + k}",
                         "resultant": "none", "Fx_N": 0, "Fy_N": 0, "Fz_N": 0, "Mx_Nm": 0,
                         "My_Nm": 0, "Mz_Nm": 0, "Mcx_Nm": 0, "Mcy_Nm": 0, "Mcz_Nm": 0,
                         "contact_nodes": 0, "area_mm2": 0, "max_pen_mm": 0,
                         "vertical_share_pct": 0, "F_over_clench": 0})
    rows.sort(key=lambda row: (row["t_dimless"], row["region"]))
    with open(os.path.join(run_dir, "resultants.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(RESULTANT_COLUMNS)
        for row in rows:
            w.writerow([row[c] if c in ("region", "resultant") else fmt(row.get(c))
                        for c in RESULTANT_COLUMNS])

    # pose.csv: the control node slides right and a little back; the jaw turns about y.
    d = np.vstack([-0.6 * s, -0.2 * s, 3.2 * s])
    angle = np.radians(4.0) * s
    pose_cols = ["time_s", "t_dimless", "NCx_mm", "NCy_mm", "NCz_mm", "dNCx_mm", "dNCy_mm", "dNCz_mm",
                 "qw", "qx", "qy", "qz", "rx_deg", "ry_deg", "rz_deg"]
    springs = ["NC", "NR", "NL"]
    pose_cols += [f"spring_{n}_F{c}_N" for n in springs for c in "xyz"]
    pose_cols += [f"load_NC_F{c}_N" for c in "xyz"]
    pose_cols += ["contact_Fx_N", "contact_Fy_N", "contact_Fz_N", "kinetic_J"]
    with open(os.path.join(run_dir, "pose.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(pose_cols)
        nc = R @ np.array([20.0, -30.0, 0.0])
        d = R @ d
        turn = R @ np.array([0.0, 1.0, 0.0])    # the jaw turns about the clench axis
        for i in range(len(t)):
            q = math.sin(angle[i] / 2) * turn
            row = [t[i] * DURATION_S, t[i], *(nc + d[:, i]), *d[:, i], math.cos(angle[i] / 2), *q,
                   *(math.degrees(angle[i]) * turn)]
            for _ in springs:
                row += list(R @ np.array([0, total_y[i] / 3, -8 * s[i]]))
            row += list(R @ np.array([0, 0, 40.0 if t[i] >= 0.5 else 0.0]))
            row += list(-sum_F[:, i]) + [1e-4 * math.exp(-t[i] / 0.05)]
            w.writerow([fmt(v) for v in row])

    static_end = 0.5
    k = np.searchsorted(t, static_end)
    summary = {
        "scenario": {"name": "synthetic goat side shift", "duration_s": DURATION_S},
        "clench": {"total_N": CLENCH_N, "springs": {n: CLENCH_N / 3 for n in springs}},
        "phases": [
            {"name": "static_clench", "end_s": static_end * DURATION_S, "end_t_dimless": static_end,
             "regions": {r: {"vertical_share_pct": float(shares[r][k]),
                             "F_over_clench": float(shares[r][k] / 100 * total_y[k] / CLENCH_N)}
                         for r in STATIC_SHARES}},
            # No end_t_dimless here: the script must convert end_s itself.
            {"name": "side_shift_right", "end_s": DURATION_S, "regions": {}},
        ],
        "run": {"steps": 8000},
    }
    if frame == "F1":
        summary["scenario"].update(name="synthetic F1 side shift", clench={"axis": [0.0, 0.0, 1.0]})
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    return run_dir


# ----------------------------------------------------------------------------------------------
# Synthetic human run: 32 FDI teeth (virtual T-Scan outputs)

# F1 anatomy frame: x to the subject's left, y posterior, z superior; the clench axis is +z.
# Half-widths of the crowns' centroids by FDI position 1..8 on a parabolic arch y = y0 + k x^2.
LOWER_X = [2.7, 8.2, 13.2, 16.8, 19.6, 22.6, 25.2, 27.3]
CLENCH_WEIGHTS = {1: 0.0, 2: 0.0, 3: 1.0, 4: 3.0, 5: 5.0, 6: 14.0, 7: 13.0, 8: 8.0}   # molars carry most
# Working side (right) at the end of the excursion: the canine leads, the molars still help.
# (No tooth at exactly 10 % of the working side, the guiding threshold: 44 has 9 of 99.)
EXCURSION_WEIGHTS = {1: 0.0, 2: 0.0, 3: 30.0, 4: 9.0, 5: 8.0, 6: 22.0, 7: 18.0, 8: 12.0}
TEETH_COLUMNS = ["time_s", "tooth_fdi", "jaw", "Fx_N", "Fy_N", "Fz_N", "F_N", "share_pct", "contact_nodes"]
OCCLUSION_COLUMNS = ["time_s", "jaw", "bite_N", "left_pct", "right_pct", "anterior_pct", "posterior_pct",
                     "cofx_mm", "cofy_mm", "cofz_mm"]
HUMAN_CLENCH_END = 0.5


def human_centroids():
    """{fdi: centroid [mm]} in the F1 frame; the upper arch a little wider, in front and above."""
    out = {}
    for pos in range(1, 9):
        x = LOWER_X[pos - 1]
        for quadrant, side in ((1, -1), (2, 1), (3, 1), (4, -1)):   # quadrants 2 and 3: left, x > 0
            upper = quadrant in (1, 2)
            xx = side * x * (1.06 if upper else 1.0)
            y = (-47.5 if upper else -46.0) + 0.068 * xx * xx
            z = 48.5 + 0.1 * pos if upper else 40.0 + 0.6 * pos     # a curve of Spee, below
            out[10 * quadrant + pos] = np.array([xx, y, z])
    return out


def human_shares(t):
    """{fdi: share [%] of its jaw per time}; None entries: no row. The clench until 0.5, then the
    jaw slides right: the left teeth (quadrants 2, 3) drop out, the right canine takes over."""
    s = smoothstep((t - HUMAN_CLENCH_END) / 0.3)
    weights = {}
    for quadrant in (3, 4):
        for pos in range(1, 9):
            end = EXCURSION_WEIGHTS[pos] if quadrant == 4 else 0.0
            weights[10 * quadrant + pos] = (1 - s) * CLENCH_WEIGHTS[pos] + s * end
    total = sum(weights.values())
    lower = {n: 100.0 * w / total for n, w in weights.items()}
    lower = {n: np.where(t > 0.004, v, 0.0) for n, v in lower.items()}   # no contact at the start
    upper = {(1 if n // 10 == 4 else 2) * 10 + n % 10: v for n, v in lower.items()}   # antagonists
    return {**lower, **upper}, s


def write_human_run(run_dir, steps=200):
    """A human run folder: the goat-style resultants/pose of write_run (figs 4-6 only need them)
    plus teeth.csv, occlusion.csv and the human parts of summary.json."""
    write_run(run_dir, steps=steps, frame="F1")
    t = np.linspace(0.0, 1.0, steps + 1)
    shares, s = human_shares(t)
    centroids = human_centroids()
    bite = 300.0 * (1 + 0.2 * s) * (t > 0.004)
    rows = []
    for i in range(len(t)):
        for n in sorted(shares, key=lambda m: (m // 10 not in (3, 4), m)):
            v = float(shares[n][i])
            left = n // 10 in (2, 3)
            if v < 0.2 and t[i] > HUMAN_CLENCH_END:
                if left and n % 2:
                    continue                 # a tooth without contact may have no row at all
                v = -0.05 if left else 0.0   # ... or a share a hair below zero
            Fz = max(v, 0.0) / 100 * bite[i]
            Fx = -0.3 * Fz * s[i]            # the lateral part grows with the excursion to the right
            rows.append([t[i] * DURATION_S, n, "upper" if n // 10 in (1, 2) else "lower", Fx, 0.0, Fz,
                         math.hypot(Fx, Fz), v, int(Fz > 0) * (2 + int(v / 3))])
    with open(os.path.join(run_dir, "teeth.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(TEETH_COLUMNS)
        for row in rows:
            w.writerow([row[c] if c in (1, 2) else fmt(row[c]) for c in range(len(row))])

    with open(os.path.join(run_dir, "occlusion.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(OCCLUSION_COLUMNS)
        for i in range(len(t)):
            for jaw, quadrants in (("upper", (1, 2)), ("lower", (3, 4))):
                ns = [n for n in shares if n // 10 in quadrants]
                v = np.array([max(float(shares[n][i]), 0.0) for n in ns])
                if v.sum() <= 0:
                    w.writerow([fmt(t[i] * DURATION_S), jaw, 0, 0, 0, 0, 0, "", "", ""])
                    continue
                # The lower jaw slides 1 mm to the right (-x) during the excursion.
                P = np.array([centroids[n] + (np.array([-1.0 * s[i], 0, 0]) if jaw == "lower" else 0)
                              for n in ns])
                cof = (v[:, None] * P).sum(axis=0) / v.sum()
                left = sum(x for n, x in zip(ns, v) if n // 10 in (2, 3))
                anterior = sum(x for n, x in zip(ns, v) if n % 10 <= 3)
                w.writerow([fmt(t[i] * DURATION_S), jaw, fmt(bite[i]), fmt(left), fmt(100 - left),
                            fmt(anterior), fmt(100 - anterior)] + [fmt(c) for c in cof])

    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    summary["scenario"]["name"] = "synthetic human grinding"
    summary["scenario"]["clench"] = {"axis": [0.0, 0.0, 1.0]}
    summary["model"] = {"labels": [f"T{n}" for n in sorted(centroids)] + ["LJ", "RJ"],
                        "teeth": {f"T{n}": {"jaw": "upper" if n // 10 in (1, 2) else "lower",
                                            "centroid_mm": [float(c) for c in centroids[n]]}
                                  for n, c in centroids.items()}}
    summary["occlusion"] = {"first_contact": {"tooth": "T36", "time_s": 0.005 * DURATION_S}}
    k_end = [int(np.searchsorted(t, HUMAN_CLENCH_END)), len(t) - 1]
    # What the engine's rule gives (docs/outputs.md): no sideways motion at the clench's end; at
    # the excursion's end the right teeth 43, 46, 47, 48 carry over 10 % of that side (44 9 %).
    guidance = [{"kind": "no excursion", "lateral_mm": 0.0},
                {"working_side": "right", "guiding_teeth": [43, 46, 47, 48], "balancing_contacts": [],
                 "kind": "group function", "canine_pct": 100 * 30 / 99, "working_side_pct": 100.0,
                 "lateral_mm": -3.2}]
    summary["phases"] = [{"name": "clench", "end_s": HUMAN_CLENCH_END * DURATION_S,
                          "end_t_dimless": HUMAN_CLENCH_END, "regions": {}},
                         {"name": "excursion_right", "end_s": DURATION_S, "end_t_dimless": 1.0,
                          "regions": {}}]
    for phase, k, g in zip(summary["phases"], k_end, guidance):
        phase["teeth"] = {f"T{n}": {"share_pct": float(v[k]), "vertical_N": float(v[k] / 100 * bite[k])}
                          for n, v in shares.items()}
        phase["guidance"] = g
        phase["snapshot_s"] = float(t[k] * DURATION_S)
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    return run_dir


def write_vtp_frame(path, pieces):
    """A contacts/ frame as `quern run` writes it (raw appended VTK XML PolyData, UInt64 headers),
    with only what the plot reads: Points and the point data region_id."""
    blocks, offset, xml = [], 0, []
    for points, region in pieces:
        arrays = []
        for name, values in (("region_id", np.asarray(region, dtype="<i4")),
                             ("Points", np.asarray(points, dtype="<f8"))):
            data = values.tobytes()
            blocks.append(struct.pack("<Q", len(data)) + data)
            arrays.append((name, "Int32" if name == "region_id" else "Float64",
                           3 if name == "Points" else 1, offset))
            offset += len(blocks[-1])

        def tag(a):
            return (f'        <DataArray type="{a[1]}" Name="{a[0]}" NumberOfComponents="{a[2]}" '
                    f'format="appended" offset="{a[3]}"/>\n')
        xml.append(f'    <Piece NumberOfPoints="{len(points)}" NumberOfPolys="0">\n'
                   f'      <PointData Scalars="region_id">\n{tag(arrays[0])}      </PointData>\n'
                   f'      <Points>\n{tag(arrays[1])}      </Points>\n    </Piece>\n')
    head = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n  <PolyData>\n' + "".join(xml) +
            '  </PolyData>\n  <AppendedData encoding="raw">\n   _')
    with open(path, "wb") as f:
        f.write(head.encode() + b"".join(blocks) + b"\n  </AppendedData>\n</VTKFile>\n")


def load_plot_module(script):
    import importlib.util
    spec = importlib.util.spec_from_file_location("quern_plot_under_test", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# ----------------------------------------------------------------------------------------------
# Checks


def run_plot(script, *args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True, timeout=300)


def png_size(path):
    """(width, height) from the IHDR chunk, or None if the file is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def check_png(path, label, min_size=(800, 500)):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg

    name = os.path.basename(path)
    if not check(os.path.isfile(path), f"{label}: {name} was not written"):
        return
    size = png_size(path)
    if not check(size is not None, f"{label}: {name} is not a PNG"):
        return
    check(size[0] >= min_size[0] and size[1] >= min_size[1], f"{label}: {name} is only {size[0]}x{size[1]} px")
    check(size[0] <= 6000 and size[1] <= 6000, f"{label}: {name} is {size[0]}x{size[1]} px, too large")
    pixels = mpimg.imread(path)[..., :3]
    # A blank or near-blank canvas has almost no variance; plotted lines on white give some.
    check(float(pixels.var()) > 1e-3, f"{label}: {name} looks blank (variance {pixels.var():.2e})")
    non_white = float(np.mean(np.any(pixels < 0.9, axis=-1)))
    check(non_white > 0.01, f"{label}: {name} has only {100 * non_white:.2f} % non-white pixels")


def check_figures(out_dir, label):
    for name in FIGURES:
        check_png(os.path.join(out_dir, name), label)


def check_occlusal_map(path, label):
    """A valid, non-blank PNG of sensible size, with coloured discs (the loaded teeth) on it."""
    check_png(path, label, min_size=(800, 600))
    if os.path.isfile(path) and png_size(path):
        import matplotlib.image as mpimg
        pixels = mpimg.imread(path)[..., :3]
        colourful = float(np.mean(pixels.max(axis=-1) - pixels.min(axis=-1) > 0.3))
        check(colourful > 0.002, f"{label}: {os.path.basename(path)} shows no coloured tooth discs "
                                 f"({100 * colourful:.3f} % coloured pixels)")


def split_tables(stdout):
    """(region table, tooth table) of the --times output: the tooth table starts at its '#' line."""
    lines = stdout.splitlines()
    at = next((i for i, line in enumerate(lines) if line.startswith("#") and "each tooth's share" in line),
              len(lines))
    return parse_table("\n".join(lines[:at])), parse_table("\n".join(lines[at:]))


def check_orientation(script):
    """The occlusal map's frame: incisors up, the subject's right on the viewer's left, for the
    F1 frame (x left, y posterior, z superior) and the goat's (x anterior, y up, z right)."""
    module = load_plot_module(script)
    f1 = human_centroids()
    to_goat = np.array([[0, -1, 0], [0, 0, 1], [-1, 0, 0]], dtype=float)   # F1 -> goat axes
    for frame, centroids, axis, left, anterior in (
            ("F1", f1, [0, 0, 1], [1, 0, 0], [0, -1, 0]),
            ("goat", {n: to_goat @ c for n, c in f1.items()}, [0, 1, 0], [0, 0, -1], [1, 0, 0])):
        origin, e_x, e_y = module.occlusal_basis(centroids, axis)
        check(np.allclose(e_x, left, atol=1e-9), f"{frame} frame: map x should be the subject's left "
                                                 f"{left}, got {np.round(e_x, 3)}")
        check(np.allclose(e_y, anterior, atol=1e-9), f"{frame} frame: map y should be anterior "
                                                     f"{anterior}, got {np.round(e_y, 3)}")
        X = {n: (c - origin) @ e_x for n, c in centroids.items()}
        Y = {n: (c - origin) @ e_y for n, c in centroids.items()}
        check(X[48] < 0 < X[38] and X[18] < 0 < X[28],
              f"{frame} frame: the subject's right molars should be on the viewer's left")
        check(min(Y[41], Y[31]) > max(Y[n] for n in Y if n % 10 >= 3),
              f"{frame} frame: the lower incisors should be at the top")


def map_captions(module, run_dir, times):
    """The occlusal map's caption under each column (its bottom panels' x labels), and the FDI
    numbers with a dashed (balancing) and with a bold solid (guiding) ring, per column."""
    catcher = FigureCatcher()
    warnings = io.StringIO()
    with contextlib.redirect_stderr(warnings):
        module.fig_occlusal_map(module.Run(run_dir), catcher, os.path.join(run_dir, "map.png"), times)
    fig = catcher.figures[-1]
    bottom = [ax for ax in fig.axes if ax.get_xlabel()]
    rings = []
    lower = [ax for ax in fig.axes if ax.get_title().count("\n") == 1]   # the top row: two-line titles
    for ax in lower:
        dashed, bold = set(), set()
        for patch in ax.patches:
            if patch.get_fill() or patch.get_linewidth() < 2:
                continue
            centre = np.asarray(patch.center)
            label = min((t for t in ax.texts if t.get_text().isdigit()),
                        key=lambda t: np.linalg.norm(np.asarray(t.get_position()) - centre))
            (dashed if patch.get_linestyle() in ("--", "dashed") else bold).add(int(label.get_text()))
        rings.append((sorted(dashed), sorted(bold)))
    return [ax.get_xlabel() for ax in bottom], rings, warnings.getvalue()


def check_guidance_at_times(script, human, tmp):
    """The map's guidance is that of the chosen time (the engine's rule on teeth.csv and pose.csv),
    not of the nearest phase end; without what it needs, the nearest phase end's, said so."""
    module = load_plot_module(script)
    # t/T 0.6: the jaw has slid 3.2 mm x smoothstep(1/3) = 0.83 mm right (> 0.1 mm: an
    # excursion); of the right (working) side 43 carries 14.6 %, 46 27.6, 47 24.5, 48 15.5 (44 7.8,
    # 45 9.9: below the 10 % threshold); the canine guides with others but carries under half:
    # group function. Of the whole arch the left 36 carries 11.4 %, 37 10.6 % (38 6.5): balancing
    # contacts. The nearest phase end (t/T 0.5, the clench) has no excursion at all.
    captions, rings, warned = map_captions(module, human, [0.6, 0.5])
    if not check(len(captions) == 2, f"guidance: two captions expected, got {captions}"):
        return
    at_06, at_05 = captions
    check(not warned.strip(), f"guidance: warnings on a consistent run:\n{warned}")
    check("guidance at t/T 0.60" in at_06 and "end of" not in at_06,
          f"guidance at t/T 0.6 should be of that time, not of a phase end:\n{at_06}")
    check("group function, working side right" in at_06 and "guiding teeth 43, 46, 47, 48" in at_06
          and "balancing contacts 36, 37" in at_06,
          f"guidance at t/T 0.6: group function on the right (43, 46, 47, 48), balancing 36, 37:\n{at_06}")
    check("no excursion" in at_05, f"guidance at t/T 0.5 (still a clench): no excursion:\n{at_05}")
    check(rings and rings[0] == ([36, 37], [43, 46, 47, 48]),
          f"t/T 0.6: dashed rings on 36, 37 and bold ones on 43, 46, 47, 48: {rings}")
    check(len(rings) > 1 and rings[1] == ([], []), f"t/T 0.5: no rings without an excursion: {rings}")

    # Without pose.csv (no displacement): the nearest phase end's guidance, labelled as such, and
    # the chosen time's own split of the lower bite (t/T 0.6: the left teeth 35.8 %).
    no_pose = os.path.join(tmp, "human_no_pose")
    shutil.copytree(human, no_pose, ignore=shutil.ignore_patterns("*.png"))
    os.remove(os.path.join(no_pose, "pose.csv"))
    captions, _, warned = map_captions(module, no_pose, [0.6])
    check("nearest phase end" in warned and "pose.csv" in warned,
          f"guidance without pose.csv: a warning should say why:\n{warned}")
    check(captions and "guidance at the end of clench, t/T 0.50" in captions[0]
          and "at t/T 0.60, lower teeth: L 36 | R 64 %" in captions[0],
          f"guidance without pose.csv: the phase end's, labelled, and the split at 0.6:\n{captions}")

    # A summary.json whose guidance the rule does not reproduce: the same fallback, and a warning.
    other = os.path.join(tmp, "human_other_guidance")
    shutil.copytree(human, other, ignore=shutil.ignore_patterns("*.png"))
    with open(os.path.join(other, "summary.json")) as f:
        summary = json.load(f)
    summary["phases"][1]["guidance"]["kind"] = "canine guidance"
    with open(os.path.join(other, "summary.json"), "w") as f:
        json.dump(summary, f)
    captions, _, warned = map_captions(module, other, [0.6])
    check("summary.json canine guidance" in warned,
          f"guidance disagreeing with summary.json: a warning should say so:\n{warned}")
    check(captions and "guidance at the end of" in captions[0],
          f"guidance disagreeing with summary.json: the phase end's, labelled:\n{captions}")


def check_human_run(script, base, tmp):
    human = write_human_run(os.path.join(base, "synthetic_human"))
    map_png = os.path.join(human, "fig_occlusal_map.png")

    # 5. A human run: figs 4-6 and the occlusal map at the end of each phase (the default).
    proc = run_plot(script, human)
    check(proc.returncode == 0, f"plot of the synthetic human run failed ({proc.returncode}):\n{proc.stderr}")
    check("Traceback" not in proc.stderr, f"traceback on the synthetic human run:\n{proc.stderr}")
    check(not proc.stderr.strip(), f"warnings on a well-formed human run:\n{proc.stderr}")
    check_figures(human, "human")
    check_occlusal_map(map_png, "human")
    check("fig_occlusal_map.png" in proc.stdout,
          f"human: the map is not among the files written:\n{proc.stdout}")
    check_guidance_at_times(script, human, tmp)

    # 6. --times: the same region table as before, then a per-tooth table; maps at those times.
    out = os.path.join(base, "synthetic_human_times")
    proc = run_plot(script, human, "--out", out, "--times", "0.25,0.5", "0.75,0.99")
    check(proc.returncode == 0, f"human --times run failed:\n{proc.stderr}")
    check_occlusal_map(os.path.join(out, "fig_occlusal_map.png"), "human --times")
    # Four times: four panels a row, where the default (two phase ends) has two.
    sizes = [png_size(p) for p in (map_png, os.path.join(out, "fig_occlusal_map.png"))]
    if all(sizes):
        check(sizes[1][0] > 1.5 * sizes[0][0], f"human --times: a map at four times should be wider "
                                               f"than one at two: {sizes[1]} vs {sizes[0]} px")
    regions, teeth = split_tables(proc.stdout)
    check("RJ" in regions and "sum" in regions, f"human --times: region table missing:\n{proc.stdout}")
    lower = [10 * q + p for q in (4, 3) for p in range(1, 9)]
    upper = [10 * q + p for q in (1, 2) for p in range(1, 9)]
    if check(all(str(n) in teeth for n in lower + upper) and "t_used" in teeth
             and all(f"{j}_{c}" in teeth for j in ("lower", "upper")
                     for c in ("sum", "bite_N", "left_pct", "right_pct", "anterior_pct", "posterior_pct")),
             f"human --times: tooth table lacks rows:\n{proc.stdout}"):
        share = {n: teeth[str(n)] for n in lower + upper}
        expected_36 = 100 * CLENCH_WEIGHTS[6] / (2 * sum(CLENCH_WEIGHTS.values()))
        check(abs(share[36][0] - expected_36) < 0.2,
              f"T36 at t=0.25 should carry {expected_36:.1f} %: {share[36]}")
        molars = sum(share[n][0] for n in lower if n % 10 >= 6)
        check(molars > 70, f"the molars should carry most of the clench: {molars:.1f} %")
        check(all(math.isnan(share[n][0]) for n in (31, 32, 41, 42)),
              f"the incisors have no contact in the clench: {[share[n][0] for n in (31, 32, 41, 42)]}")
        check(all(math.isnan(share[n][3]) for n in lower + upper if n // 10 in (2, 3)),
              f"the left teeth should be out of contact at t=0.99: {[share[n][3] for n in range(31, 39)]}")
        right = sum(share[n][3] for n in lower if n // 10 == 4 and math.isfinite(share[n][3]))
        check(abs(right - 100) < 0.5, f"the right lower teeth should carry all at t=0.99: {right:.1f} %")
        check(share[43][3] > share[46][3] > share[48][3],
              f"canine 43 should lead at t=0.99: 43 {share[43][3]}, 46 {share[46][3]}, 48 {share[48][3]}")
        check(all(abs(teeth[f"{j}_sum"][k] - 100) < 0.5 for j in ("lower", "upper") for k in range(4)),
              f"each jaw's shares should sum to 100: {teeth['lower_sum']}, {teeth['upper_sum']}")
        check(abs(teeth["lower_left_pct"][0] - 50) < 0.5 and teeth["lower_right_pct"][3] > 99.5,
              f"balance from occlusion.csv: {teeth['lower_left_pct']}, {teeth['lower_right_pct']}")
        check(abs(teeth["t_used"][3] - 0.99) < 0.006, f"nearest output time of 0.99: {teeth['t_used']}")

    # 7. Tooth positions: summary.json's are the contract; the first contacts/ frame, when there,
    #    is the meshes themselves and wins where the two disagree, with a warning naming the teeth.
    framed = os.path.join(tmp, "framed_human")
    shutil.copytree(human, framed)
    with open(os.path.join(framed, "summary.json")) as f:
        summary = json.load(f)
    truth = human_centroids()
    labels = summary["model"]["labels"]
    summary["model"]["teeth"]["T17"]["centroid_mm"] = [None, None, None]
    summary["model"]["teeth"]["T35"]["centroid_mm"] = [-512.7, 5224.9, -17732.8]
    with open(os.path.join(framed, "summary.json"), "w") as f:
        json.dump(summary, f)
    rng = np.random.default_rng(7)
    pieces = []
    for quadrants in ((1, 2), (3, 4)):
        P, R = [], []
        for n, c in truth.items():
            if n // 10 in quadrants:
                cloud = rng.normal(0.0, 2.0, (40, 3))
                P.append(c + cloud - cloud.mean(axis=0))   # the cloud's mean is the centroid
                R += [labels.index(f"T{n}")] * len(cloud)
        pieces.append((np.vstack(P), R))
    os.makedirs(os.path.join(framed, "contacts"))
    write_vtp_frame(os.path.join(framed, "contacts", "frame_00000.vtp"), pieces)
    proc = run_plot(script, framed)
    check(proc.returncode == 0, f"human run with a contacts/ frame failed:\n{proc.stderr}")
    check("Traceback" not in proc.stderr, f"traceback with a contacts/ frame:\n{proc.stderr}")
    check("17, 35" in proc.stderr and "frame_00000.vtp" in proc.stderr,
          f"the warning should name teeth 17 and 35 and the frame:\n{proc.stderr}")
    check_occlusal_map(os.path.join(framed, "fig_occlusal_map.png"), "human with frame")
    module = load_plot_module(script)
    with contextlib.redirect_stderr(io.StringIO()):   # its warnings were checked above
        used = module.tooth_centroids(module.Run(framed))
    check(all(np.allclose(used[n], truth[n], atol=1e-6) for n in truth),
          "tooth positions from the frame should be the true centroids")
    # Without the frame, the missing and the implausible ones are dropped, with a warning.
    shutil.rmtree(os.path.join(framed, "contacts"))
    warnings = io.StringIO()
    with contextlib.redirect_stderr(warnings):
        used = module.tooth_centroids(module.Run(framed))
    check(17 not in used and 35 not in used and len(used) == 30,
          f"without the frame, teeth 17 and 35 should have no position: {sorted(used)}")
    check("17, 35" in warnings.getvalue(), f"the warning should name teeth 17 and 35:\n{warnings.getvalue()}")

    # 8. Malformed teeth.csv / occlusion.csv: one error line naming the file and the column.
    for name, column in (("teeth.csv", "share_pct"), ("teeth.csv", "tooth_fdi"), ("occlusion.csv", "cofx_mm")):
        bad = os.path.join(tmp, f"human_no_{column}")
        shutil.copytree(human, bad, ignore=shutil.ignore_patterns("*.png"))
        drop_column(os.path.join(human, name), os.path.join(bad, name), column)
        check_one_error(run_plot(script, bad), f"{name} without {column}", [name, column])
        check(not os.path.exists(os.path.join(bad, "fig_occlusal_map.png")),
              f"{name} without {column}: a map was drawn anyway")
    bad = os.path.join(tmp, "human_bad_fdi")
    shutil.copytree(human, bad, ignore=shutil.ignore_patterns("*.png"))
    with open(os.path.join(human, "teeth.csv")) as f:
        lines = f.read().splitlines()
    cells = lines[3].split(",")
    cells[TEETH_COLUMNS.index("tooth_fdi")] = "19"
    lines[3] = ",".join(cells)
    with open(os.path.join(bad, "teeth.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    check_one_error(run_plot(script, bad), "FDI number 19", ["teeth.csv", "tooth_fdi", "line 4"])


def check_one_error(proc, label, must_name):
    """Exit code != 0 and exactly one error line on stderr naming what is wrong, no traceback."""
    check(proc.returncode != 0, f"{label}: exit code 0 for a malformed run folder")
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    check("Traceback" not in proc.stderr, f"{label}: Python traceback on stderr:\n{proc.stderr}")
    check(len(lines) == 1, f"{label}: expected one stderr line, got {len(lines)}:\n{proc.stderr}")
    for word in must_name:
        check(word in proc.stderr, f"{label}: stderr does not name {word!r}: {proc.stderr.strip()!r}")


def drop_column(src, dst, column):
    with open(src, newline="") as f:
        rows = list(csv.reader(f))
    j = rows[0].index(column)
    with open(dst, "w", newline="") as f:
        csv.writer(f).writerows([r[:j] + r[j + 1:] for r in rows])


def parse_table(stdout):
    """{row name: [values]} from the --times table ('-' = undefined)."""
    table = {}
    for line in stdout.splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        name, *cells = line.split()
        table[name] = [math.nan if c == "-" else float(c) for c in cells]
    return table


# ----------------------------------------------------------------------------------------------
# Frames, own regions, --compare and --sweep


class FigureCatcher:
    """Stands in for matplotlib.pyplot in the script's figure functions and keeps every figure
    they close, so that their axis labels, titles and legends can be read back."""

    def __init__(self):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        self._plt = plt
        self.figures = []

    def __getattr__(self, name):
        return getattr(self._plt, name)

    def close(self, fig=None):
        self.figures.append(fig)
        self._plt.close(fig)


def figure_texts(fig):
    """Every title, axis label and legend text of a figure, as one list of strings."""
    out = [t.get_text() for t in fig.texts]
    if fig._suptitle is not None:
        out.append(fig._suptitle.get_text())
    for ax in fig.axes:
        out += [ax.get_xlabel(), ax.get_ylabel(), ax.get_title(), ax.get_title("left")]
        out += [t.get_text() for t in ax.texts]
        legend = ax.get_legend()
        if legend is not None:
            out += [t.get_text() for t in legend.get_texts()]
    for legend in fig.legends:
        out += [t.get_text() for t in legend.get_texts()] + [legend.get_title().get_text()]
    return out


def check_frames(script, base):
    """Fig 4's views and labels follow summary.json's clench axis; fig 6 sums F along it."""
    module = load_plot_module(script)
    f1 = write_run(os.path.join(base, "synthetic_f1"), frame="F1")
    goat = os.path.join(base, "synthetic")   # written by main's step 1

    # The whole single-run mode on the F1 run: figs 4-6, no warnings, no traceback.
    proc = run_plot(script, f1)
    check(proc.returncode == 0, f"plot of the F1-frame run failed ({proc.returncode}):\n{proc.stderr}")
    check("Traceback" not in proc.stderr, f"traceback on the F1-frame run:\n{proc.stderr}")
    check(not proc.stderr.strip(), f"warnings on a well-formed F1-frame run:\n{proc.stderr}")
    check_figures(f1, "F1 frame")

    expected = {
        "goat": {"occlusal": ("x antero-posterior [mm]  (+ anterior)", "z lateral [mm]  (+ right)", "from below"),
                 "frontal": ("z lateral [mm]  (+ right)", "y vertical [mm]  (+ clench direction)", "from behind"),
                 "sum": "Σ F_y / clench", "rows": ["antero-post., + anterior", "vertical, + clench",
                                                   "lateral, + right"]},
        "F1": {"occlusal": ("y antero-posterior [mm]  (+ posterior)", "x lateral [mm]  (+ left)", "from below"),
               "frontal": ("x lateral [mm]  (+ left)", "z vertical [mm]  (+ clench direction)", "from the front"),
               "sum": "Σ F_z / clench", "rows": ["lateral, + left", "antero-post., + posterior",
                                                 "vertical, + clench"]},
    }
    for label, run_dir in (("goat", goat), ("F1", f1)):
        want = expected[label]
        catcher = FigureCatcher()
        with contextlib.redirect_stderr(io.StringIO()):
            run = module.Run(run_dir)
        regions = run.plotted_regions()
        colours = module.region_colours(run.order)
        scratch = os.path.join(base, f"frame_{label}")
        os.makedirs(scratch, exist_ok=True)
        module.fig4_action_points(run, catcher, colours, regions, os.path.join(scratch, "fig4.png"))
        module.fig6_forces_and_points(run, catcher, colours, regions, os.path.join(scratch, "fig6.png"))
        fig4, fig6 = catcher.figures
        occlusal, frontal = fig4.axes[:2]
        for view, ax in (("occlusal", occlusal), ("frontal", frontal)):
            xlabel, ylabel, side = want[view]
            check(ax.get_xlabel() == xlabel and ax.get_ylabel() == ylabel,
                  f"{label} fig 4 {view} view: axes {ax.get_xlabel()!r} / {ax.get_ylabel()!r}, "
                  f"expected {xlabel!r} / {ylabel!r}")
            check(side in ax.get_title() and view in ax.get_title(),
                  f"{label} fig 4 {view} view: title {ax.get_title()!r} should say {side!r}")
        texts = figure_texts(fig6)
        check(want["sum"] in texts, f"{label} fig 6(b): no {want['sum']!r} line in {texts}")
        check(any("total over all regions" in t for t in texts),
              f"{label} fig 6(b): the title should name the regions summed: {texts}")
        ylabels = [ax.get_ylabel() for ax in fig6.axes]
        for k, row in enumerate(want["rows"]):
            check(any(f"a{'xyz'[k]}  [mm]\n{row}" == y for y in ylabels),
                  f"{label} fig 6(c, d): no row labelled a{'xyz'[k]} / {row!r}: {ylabels}")
        # The clench-axis sum is the clench force (plus the synthetic run's 3 % ripple) in the clench.
        ax_b = next(ax for ax in fig6.axes if "(b)" in ax.get_title("left"))
        line = next(ln for ln in ax_b.get_lines() if ln.get_label() == want["sum"])
        x, y = line.get_data()
        static = (np.asarray(x) > 0.2) & (np.asarray(x) < 0.5)
        check(np.allclose(np.asarray(y)[static], 1.0, atol=0.01),
              f"{label} fig 6(b): {want['sum']} should be 1 in the clench: {np.asarray(y)[static][:5]}")

    # The frame comes from the regions' positions, so a mirrored model or an unknown vertical
    # axis still gets the right names; without positions, the known frames by the clench axis.
    Frame = module.Frame
    f = Frame([0, 0, 1])
    check((f.lateral, f.lateral_sign, f.ap, f.ap_sign) == (0, -1, 1, -1), "F1 convention without data")
    f = Frame([0, 1, 0])
    check((f.lateral, f.lateral_sign, f.ap, f.ap_sign) == (2, 1, 0, 1), "goat convention without data")
    f = Frame([0, 0, 1], (np.array([-40.0, 30, 80]), np.array([40.0, 30, 80]),
                          np.array([0.0, -10, 47]), np.array([0.0, 36, 80])))
    check((f.lateral, f.lateral_sign, f.ap, f.ap_sign) == (0, 1, 1, -1),
          f"mirrored F1 model: + x should be the subject's right: {f.label(0)}")
    f = Frame([1, 0, 0], (np.array([0.0, 40, 5]), np.array([0.0, -40, 5]),
                          np.array([0.0, 0, 50]), np.array([0.0, 0, 2])))
    check(f.label(1) == "y lateral [mm]  (+ left)" and f.label(2) == "z antero-posterior [mm]  (+ anterior)"
          and f.label(0) == "x vertical [mm]  (+ clench direction)",
          f"x as the clench axis: {f.label(0)}, {f.label(1)}, {f.label(2)}")


def check_fig5_legend_and_traces(script, base):
    """Fig 5's legend quotes the end-of-phase shares of summary.json (what the run's table says),
    not a mean over the phase with its start-up transient; figs 4 and 6 leave a gap in a region's
    action-point trace where its force has faded to nothing, and keep its force curve whole."""
    module = load_plot_module(script)
    run_dir = write_run(os.path.join(base, "transients"), steps=1000)
    path = os.path.join(run_dir, "resultants.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    # A start-up transient (every region at 50 % for the first 10 % of the clench), as in a real
    # run: the mean over the static clench is then some 3 points above the end share.
    for row in rows:
        if float(row["t_dimless"]) < 0.05:
            row["vertical_share_pct"] = "50"
    # LDA's last outputs before it loses contact, below 0.4 % of the clench: an action point that
    # jumps 30 mm, as the goat run's LDA does (0.15 % of the clench at t/T 0.595).
    spiked = []
    for row in rows:
        ratio = float(row["F_over_clench"])
        if row["region"] == "LDA" and row["ax_mm"] and 0 < ratio < 0.004:
            row["ax_mm"] = fmt(float(row["ax_mm"]) - 30.0)
            spiked.append(float(row["t_dimless"]))
    check(len(spiked) >= 3, f"transients run: expected LDA outputs below 0.4 % of the clench: {spiked}")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, RESULTANT_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    # A value the CSV does not have, so that the legend can only have it from summary.json.
    summary["phases"][0]["regions"]["RDA"]["vertical_share_pct"] = 14.6
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)

    catcher = FigureCatcher()
    run = module.Run(run_dir)
    regions = run.plotted_regions()
    colours = module.region_colours(run.order)
    scratch = os.path.join(base, "transients_figs")
    os.makedirs(scratch, exist_ok=True)
    for name, draw in (("fig4.png", module.fig4_action_points), ("fig5.png", module.fig5_vertical_shares),
                       ("fig6.png", module.fig6_forces_and_points)):
        draw(run, catcher, colours, regions, os.path.join(scratch, name))
    fig4, fig5, fig6 = catcher.figures

    # Fig 5: static clench from summary.json (RDA its 14.6), the side shift's end (summary.json has
    # no regions for it) from the last output of resultants.csv: RDA 55 %, LJ 45 %.
    legend = fig5.axes[0].get_legend()
    labels = {t.get_text().split()[0]: t.get_text() for t in legend.get_texts()}
    want = {"LDA": "18.0 % / 0.0 %", "RDA": "14.6 % / 55.0 %", "LJ": "32.0 % / 45.0 %", "RJ": "36.0 % / 0.0 %"}
    for r, shares in want.items():
        check(labels.get(r, "").endswith(shares), f"fig 5 legend: {r} should quote {shares!r} (the "
                                                  f"end-of-phase shares), got {labels.get(r)!r}")
    title = legend.get_title().get_text()
    check("end of static clench / side shift right" in title, f"fig 5 legend title: {title!r}")

    # Fig 6 (c): LDA's ax has a gap at the spiked outputs, and nowhere the force is solid (over 5 %
    # of the clench); (a): its |F| / clench keeps every output.
    lda = module.FIXED_COLOURS["LDA"]
    ax_c = next(ax for ax in fig6.axes if ax.get_ylabel().startswith("ax  [mm]") and
                any(ln.get_color() == lda for ln in ax.get_lines()))
    t, ax_mm = (np.asarray(v, dtype=float) for v in next(ln for ln in ax_c.get_lines()
                                                          if ln.get_color() == lda).get_data())
    s = run.regions["LDA"]
    at_spike = np.isin(np.round(t, 9), np.round(spiked, 9))
    check(at_spike.sum() == len(spiked) and np.all(np.isnan(ax_mm[at_spike])),
          f"fig 6 (c): LDA's action point should be masked where its force fades: {ax_mm[at_spike]}")
    solid = s["F_over_clench"] > 0.05
    check(np.all(np.isfinite(ax_mm[solid])), "fig 6 (c): LDA's trace masked where its force is solid")
    traced = ax_mm[np.isfinite(ax_mm)]
    check(np.max(np.abs(np.diff(traced))) < 5.0,
          f"fig 6 (c): LDA's trace jumps {np.max(np.abs(np.diff(traced))):.1f} mm")
    ax_a = next(ax for ax in fig6.axes if "(a)" in ax.get_title("left"))
    force = np.asarray(next(ln for ln in ax_a.get_lines() if ln.get_color() == lda).get_ydata(), dtype=float)
    check(np.array_equal(force, s["F_over_clench"]), "fig 6 (a): LDA's force curve should stay unmasked")

    # Fig 4: the occlusal view's LDA trace has the same gap, ends (the square) on its last solid
    # point, and no arrow starts at a masked point.
    occlusal = fig4.axes[0]
    h, _, _ = run.frame.occlusal_view()
    trace = next(ln for ln in occlusal.get_lines() if ln.get_color() == lda and ln.get_linewidth() == 1.8)
    u = np.asarray(trace.get_xdata(), dtype=float)
    check(np.all(np.isnan(u[at_spike])), f"fig 4: LDA's trace should be masked where its force fades: "
                                         f"{u[at_spike]}")
    check(np.max(np.abs(np.diff(u[np.isfinite(u)]))) < 5.0, "fig 4: LDA's trace jumps")
    end = next(ln for ln in occlusal.get_lines() if ln.get_marker() == "s" and ln.get_markeredgecolor() == lda)
    check(abs(float(np.ravel(end.get_xdata())[0]) - u[np.isfinite(u)][-1]) < 1e-9,
          "fig 4: LDA's end marker should sit on its last traced point")
    spiked_u = module.Run.point(run, "LDA")[h][at_spike]
    arrows = np.vstack([q.get_offsets() for q in occlusal.collections if hasattr(q, "U")])
    check(not np.any(np.isclose(arrows[:, 0][:, None], spiked_u[None, :], atol=1e-6)),
          "fig 4: an arrow starts at a masked action point")


def check_own_regions(script, base):
    """Per-tooth runs: unions of teeth (LDA, molars, ...) and the lower teeth (the same contacts
    as the upper) are left out of the --times sum and of fig 6(b)'s total."""
    module = load_plot_module(script)
    own, note = module.own_regions(["LDA", "RDA", "LJ", "RJ"])
    check(own == ["LDA", "RDA", "LJ", "RJ"] and note == "all regions", f"goat regions: {own}, {note}")
    names = ["T16", "T26", "T36", "T46", "LJ", "RJ", "LDA", "RDA", "molars"]
    own, note = module.own_regions(names)
    check(own == ["T16", "T26", "LJ", "RJ"], f"own regions of a per-tooth model: {own}")
    check("upper teeth" in note and "LDA, RDA, molars" in note, f"the note should say what is summed: {note}")
    own, _ = module.own_regions(["T31", "T32", "LJ", "RJ", "LDA"])
    check(own == ["T31", "T32", "LJ", "RJ"], f"lower teeth only: {own}")

    # A run whose LDA and RDA are unions over antagonist teeth: T26/T36 carry LDA's contacts,
    # T16/T46 RDA's, and 'molars' all four teeth's: the own regions still sum to 100 %.
    run = write_run(os.path.join(base, "per_tooth"))
    path = os.path.join(run, "resultants.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    extra = []
    for row in rows:
        for union, teeth in (("LDA", ("T26", "T36")), ("RDA", ("T16", "T46"))):
            if row["region"] == union:
                extra += [dict(row, region=n) for n in teeth]
    molars = {}
    for row in rows:
        if row["region"] in ("LDA", "RDA"):
            m = molars.setdefault(row["t_dimless"], dict(row, region="molars", resultant="none"))
            m["vertical_share_pct"] = fmt(float(m["vertical_share_pct"]) + float(row["vertical_share_pct"])
                                          if m is not row else float(row["vertical_share_pct"]))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, RESULTANT_COLUMNS)
        w.writeheader()
        w.writerows(rows + extra + list(molars.values()))
    proc = run_plot(script, run, "--out", os.path.join(base, "per_tooth_out"), "--times", "0.25,0.75")
    check(proc.returncode == 0, f"per-tooth run failed:\n{proc.stderr}")
    check("sum over own regions" in proc.stdout, f"the table should say what 'sum' adds up:\n{proc.stdout}")
    table = parse_table(proc.stdout)
    if check("sum" in table and "T46" in table and "molars" in table, f"per-tooth table:\n{proc.stdout}"):
        check(all(abs(v - 100) < 0.5 for v in table["sum"]),
              f"the own regions (upper teeth, LJ, RJ) should sum to 100 %: {table['sum']}")


def write_compare_case(run_dir, name, lj_shift_mm=0.0, share_scale=None):
    """A goat-style run (write_run) renamed, with LJ's action point moved and shares rescaled,
    so that the cases differ."""
    write_run(run_dir)
    path = os.path.join(run_dir, "resultants.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        if row["region"] == "LJ" and row["ax_mm"]:
            row["ax_mm"] = fmt(float(row["ax_mm"]) + lj_shift_mm)
        if share_scale and row["region"] in share_scale:
            for c in ("vertical_share_pct", "F_over_clench"):
                row[c] = fmt(float(row[c]) * share_scale[row["region"]])
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, RESULTANT_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    summary["scenario"]["name"] = name
    for phase in summary["phases"]:
        for r, rec in phase["regions"].items():
            rec["vertical_share_pct"] *= (share_scale or {}).get(r, 1.0)
    # The stroke's end shares, so that both phases have bars.
    summary["phases"][1]["regions"] = {r: {"vertical_share_pct": v * (share_scale or {}).get(r, 1.0)}
                                       for r, v in {"LDA": 0.0, "RDA": 55.0, "LJ": 45.0, "RJ": 0.0}.items()}
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    return run_dir


COMPARE_FIGURES = ["compare_fig5_vertical_shares.png", "compare_fig6_forces.png", "compare_shares_by_phase.png"]


def check_compare(script, base, tmp):
    a = write_compare_case(os.path.join(base, "compare_healthy"), "synthetic healthy")
    b = write_compare_case(os.path.join(base, "compare_lowered"), "synthetic RDA lowered",
                           lj_shift_mm=3.0, share_scale={"RDA": 0.5, "LJ": 1.2})
    out = os.path.join(base, "compare_out")
    proc = run_plot(script, "--compare", a, b, "--out", out)
    check(proc.returncode == 0, f"--compare failed ({proc.returncode}):\n{proc.stderr}")
    check("Traceback" not in proc.stderr, f"traceback in --compare:\n{proc.stderr}")
    check(not proc.stderr.strip(), f"warnings in --compare of well-formed runs:\n{proc.stderr}")
    for name in COMPARE_FIGURES:
        check_png(os.path.join(out, name), "--compare")
        check(name in proc.stdout, f"--compare: {name} is not among the files written:\n{proc.stdout}")
    check(not any(os.path.exists(os.path.join(out, n)) for n in FIGURES),
          "--compare should not write the single-run figures")

    # In-process: legends name the cases by scenario name, line styles tell the cases apart.
    module = load_plot_module(script)
    catcher = FigureCatcher()
    module.pyplot = lambda: catcher
    module.compare_runs([a, b], os.path.join(base, "compare_out_inproc"), "action")
    fig5, fig6, bars = catcher.figures
    for label, fig in (("fig 5", fig5), ("fig 6", fig6), ("bars", bars)):
        texts = " | ".join(figure_texts(fig))
        check("synthetic healthy" in texts and "synthetic RDA lowered" in texts,
              f"--compare {label}: the legend should name both cases: {texts}")
    styles = {}
    for line in fig5.axes[0].get_lines():
        if line.get_label().startswith("_child") and len(line.get_xdata()) > 10:
            styles.setdefault(line.get_color(), set()).add(line.get_linestyle())
    check(len(styles) == 4 and all(v == {"-", "--"} for v in styles.values()),
          f"--compare fig 5: four region colours, each solid (reference) and dashed: {styles}")
    ylabels = [ax.get_ylabel() for ax in fig6.axes]
    check(any(y.startswith("az  [mm]\nlateral") for y in ylabels), f"--compare fig 6 rows: {ylabels}")
    panels = [ax for ax in bars.axes if ax.patches]
    check(len(panels) == 2, f"--compare bars: one panel per phase, got {len(panels)}")
    if panels:
        heights = [p.get_height() for p in panels[0].patches]
        check(len(heights) == 8, f"--compare bars: 4 regions x 2 cases in the clench: {len(heights)}")
        # Bars case by case (the reference's four, then the other's): RDA 14 %, then 7 %.
        check(abs(heights[1] - 14.0) < 0.5 and abs(heights[5] - 7.0) < 0.5,
              f"--compare bars: RDA's shares should be 14 and 7 %: {heights}")

    # More cases than two, and per-tooth models: only LDA, RDA, LJ, RJ are overlaid.
    c = write_run(os.path.join(tmp, "compare_teeth"), extra_regions=8)
    catcher = FigureCatcher()
    module.pyplot = lambda: catcher
    with contextlib.redirect_stderr(io.StringIO()):
        module.compare_runs([a, b, c], os.path.join(tmp, "compare3"), "action")
    regions = [t.get_text() for t in catcher.figures[2].axes[0].get_xticklabels()]
    check(regions == ["LDA", "RDA", "LJ", "RJ"], f"--compare with a per-tooth case: bars for {regions}")
    check_png(os.path.join(tmp, "compare3", "compare_fig5_vertical_shares.png"), "--compare 3 cases")

    # Malformed: one line naming the file, exit code != 0, no traceback, nothing written.
    no_summary = os.path.join(tmp, "compare_no_summary")
    shutil.copytree(b, no_summary, ignore=shutil.ignore_patterns("*.png"))
    os.remove(os.path.join(no_summary, "summary.json"))
    bad_out = os.path.join(tmp, "compare_bad_out")
    check_one_error(run_plot(script, "--compare", a, no_summary, "--out", bad_out),
                    "--compare, a case without summary.json", ["compare_no_summary", "summary.json"])
    check(not os.path.exists(bad_out), "--compare with a malformed case should write nothing")
    no_resultants = os.path.join(tmp, "compare_no_resultants")
    shutil.copytree(b, no_resultants, ignore=shutil.ignore_patterns("*.png"))
    os.remove(os.path.join(no_resultants, "resultants.csv"))
    check_one_error(run_plot(script, "--compare", a, no_resultants, "--out", bad_out),
                    "--compare, a case without resultants.csv", ["compare_no_resultants", "resultants.csv"])
    check_one_error(run_plot(script, "--compare", a, os.path.join(tmp, "nowhere"), "--out", bad_out),
                    "--compare, a missing folder", ["nowhere"])
    check_one_error(run_plot(script, "--compare", a, "--out", bad_out), "--compare, one case", ["two"])
    check_one_error(run_plot(script, "--compare", a, b), "--compare without --out", ["--out"])
    check_one_error(run_plot(script, a, "--compare", a, b, "--out", bad_out), "RUN_DIR and --compare",
                    ["RUN_DIR", "--compare"])


def write_sweep(sweep_dir, grid):
    """A sweep folder as `quern sweep` collects it: sweep.json and the tidy sweep.csv.
    grid: {parameter: values}; the first parameter is the one plotted along x."""
    os.makedirs(sweep_dir, exist_ok=True)
    names = list(grid)
    combos = [()]
    for n in names:
        combos = [c + (v,) for c in combos for v in grid[n]]
    cases, rows = [], []
    for k, values in enumerate(combos):
        p = dict(zip(names, values))
        case = f"case_{k:03d}"
        cases.append({"id": case, "dir": os.path.join(sweep_dir, "cases", case), "parameters": p})
        lift = p[names[0]]
        stiff = p[names[1]] / 60000.0 if len(names) > 1 else 1.0
        rda = min(40.0, 5.0 * lift * stiff)
        for phase, shares in (("static_clench", {"LDA": 22.0, "RDA": rda, "LJ": 34.0 - rda / 3, "RJ": 44.0 - 2 * rda / 3}),
                              ("stroke", {"LDA": 0.0, "RDA": 44.0 + 5 * lift * stiff, "LJ": 44.0 - 2 * lift,
                                          "RJ": 12.0 - 3 * lift * stiff + 2 * lift})):
            for region, share in shares.items():
                share = max(share, 0.0)
                rows.append([case, *values, phase, region, share, share / 90.0, 0.1 * share, share, -0.2 * share,
                             "" if share == 0 else 5.0, "" if share == 0 else 10.0, "" if share == 0 else 38.0,
                             int(share * 3)])
    with open(os.path.join(sweep_dir, "sweep.json"), "w") as f:
        json.dump({"name": os.path.basename(sweep_dir), "parameters": names, "cases": cases}, f, indent=2)
    with open(os.path.join(sweep_dir, "sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case", *names, "phase", "region", "vertical_share_pct", "F_over_clench", "Fx_N",
                    "Fy_N", "Fz_N", "ax_mm", "ay_mm", "az_mm", "contact_nodes"])
        for row in rows:
            w.writerow([c if isinstance(c, str) else fmt(c) for c in row])
    return sweep_dir


SWEEP_FIGURES = ["sweep_shares.png", "sweep_forces.png"]


def check_sweep(script, base, tmp):
    module = load_plot_module(script)
    for label, grid in (("one parameter", {"lift_mm": [0.5 * k for k in range(9)]}),
                        ("2-parameter grid", {"lift_mm": [0.0, 1.0, 2.0], "stiffness_N_per_m": [30000.0, 60000.0, 90000.0]}),
                        ("3 parameters", {"lift_mm": [0.0, 2.0], "stiffness_N_per_m": [30000.0, 60000.0], "mu": [0.02, 0.1]})):
        sweep = write_sweep(os.path.join(base, f"sweep_{len(grid)}"), grid)
        proc = run_plot(script, "--sweep", sweep)
        check(proc.returncode == 0, f"--sweep ({label}) failed ({proc.returncode}):\n{proc.stderr}")
        check("Traceback" not in proc.stderr, f"traceback in --sweep ({label}):\n{proc.stderr}")
        check(not proc.stderr.strip(), f"warnings in --sweep ({label}):\n{proc.stderr}")
        for name in SWEEP_FIGURES:
            check_png(os.path.join(sweep, name), f"--sweep ({label})")
        # The axes: the first parameter as written, one panel per phase, one line per region
        # (times the other parameters' combinations), a marker at every case.
        catcher = FigureCatcher()
        module.pyplot = lambda: catcher
        module.plot_sweep(sweep, os.path.join(tmp, f"sweep_inproc_{len(grid)}"))
        shares, forces = catcher.figures
        panels = [ax for ax in shares.axes if ax.get_lines()]
        check(len(panels) == 2 and all(ax.get_xlabel() == "lift_mm" for ax in panels),
              f"--sweep ({label}): two panels with x labelled lift_mm: {[ax.get_xlabel() for ax in panels]}")
        groups = math.prod(len(v) for v in list(grid.values())[1:])
        # Data lines, not the zero line (axhline: x = [0, 1] in axes units).
        lines = [ln for ln in panels[0].get_lines()
                 if len(ln.get_xdata()) > 1 and list(ln.get_xdata()) != [0, 1]]
        check(len(lines) == 4 * groups, f"--sweep ({label}): {4 * groups} lines a panel, got {len(lines)}")
        check(all(ln.get_marker() not in (None, "None", "") for ln in lines), f"--sweep ({label}): no markers")
        check(len({ln.get_linestyle() for ln in lines}) == min(groups, 8),
              f"--sweep ({label}): one line style per value of the other parameters")
        rda = next(ln for ln in lines if ln.get_color() == "#d62728")
        check(list(rda.get_xdata()) == sorted(grid["lift_mm"]), f"--sweep ({label}): x = lift_mm, sorted")
        texts = " | ".join(figure_texts(shares) + figure_texts(forces))
        if len(grid) > 1:
            check("stiffness_N_per_m = 60000" in texts, f"--sweep ({label}): the legend should name the "
                                                        f"second parameter's values: {texts}")
        check("|F| / clench force  [-]" in texts and "vertical share" in texts,
              f"--sweep ({label}): y labels: {texts}")

    # --out puts the PNGs elsewhere; a case without results is named in the title.
    sweep = os.path.join(base, "sweep_1")
    with open(os.path.join(sweep, "sweep.csv")) as f:
        lines = [ln for ln in f.read().splitlines() if not ln.startswith("case_004,")]
    partial = os.path.join(tmp, "sweep_partial")
    os.makedirs(partial)
    shutil.copy(os.path.join(sweep, "sweep.json"), partial)
    with open(os.path.join(partial, "sweep.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    out = os.path.join(tmp, "sweep_partial_out")
    proc = run_plot(script, "--sweep", partial, "--out", out)
    check(proc.returncode == 0, f"--sweep with a missing case failed:\n{proc.stderr}")
    for name in SWEEP_FIGURES:
        check_png(os.path.join(out, name), "--sweep --out")
    catcher = FigureCatcher()
    module.pyplot = lambda: catcher
    module.plot_sweep(partial, os.path.join(tmp, "sweep_partial_inproc"))
    check("case_004" in catcher.figures[0]._suptitle.get_text(),
          f"--sweep: the case without results should be named: {catcher.figures[0]._suptitle.get_text()}")

    # Malformed sweep folders: one line naming the file (and the column).
    empty = os.path.join(tmp, "sweep_empty")
    os.makedirs(empty)
    check_one_error(run_plot(script, "--sweep", empty), "--sweep without sweep.json", ["sweep.json"])
    no_csv = os.path.join(tmp, "sweep_no_csv")
    os.makedirs(no_csv)
    shutil.copy(os.path.join(sweep, "sweep.json"), no_csv)
    check_one_error(run_plot(script, "--sweep", no_csv), "--sweep without sweep.csv", ["sweep.csv"])
    no_param = os.path.join(tmp, "sweep_no_param")
    os.makedirs(no_param)
    shutil.copy(os.path.join(sweep, "sweep.json"), no_param)
    drop_column(os.path.join(sweep, "sweep.csv"), os.path.join(no_param, "sweep.csv"), "lift_mm")
    check_one_error(run_plot(script, "--sweep", no_param), "--sweep, sweep.csv without the parameter",
                    ["sweep.csv", "lift_mm"])
    garbled = os.path.join(tmp, "sweep_garbled")
    os.makedirs(garbled)
    shutil.copy(os.path.join(sweep, "sweep.csv"), garbled)
    with open(os.path.join(garbled, "sweep.json"), "w") as f:
        f.write('{"name": "x", "parameters": ["lift_mm"], "cases": [')
    check_one_error(run_plot(script, "--sweep", garbled), "--sweep, sweep.json not JSON", ["sweep.json", "JSON"])
    with open(os.path.join(garbled, "sweep.json"), "w") as f:
        json.dump({"name": "x", "parameters": [], "cases": []}, f)
    check_one_error(run_plot(script, "--sweep", garbled), "--sweep without parameters", ["sweep.json", "parameters"])
    check_one_error(run_plot(script, "--sweep", sweep, "--times", "0.5"), "--sweep with --times", ["--times"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("script", nargs="?", default=DEFAULT_SCRIPT)
    parser.add_argument("--keep", metavar="DIR", help="write the synthetic run here and keep it")
    args = parser.parse_args()
    script = os.path.abspath(args.script)
    if not os.path.isfile(script):
        print(f"FAIL: {script} not found")
        return 1

    tmp = tempfile.mkdtemp(prefix="quern_plot_test_")
    try:
        base = args.keep or tmp

        # 1. The four-region run, PNGs written into the run folder (the default OUT_DIR).
        run = write_run(os.path.join(base, "synthetic"))
        with open(os.path.join(run, "resultants.csv")) as f:
            text = f.read()
        check(",," in text, "synthetic resultants.csv should contain blank fields")
        proc = run_plot(script, run)
        check(proc.returncode == 0, f"plot of the synthetic run failed ({proc.returncode}):\n{proc.stderr}")
        check("Traceback" not in proc.stderr, f"traceback on the synthetic run:\n{proc.stderr}")
        check_figures(run, "synthetic")
        # A goat-style run has no teeth.csv: no occlusal map, and not a word about it.
        check(not os.path.exists(os.path.join(run, "fig_occlusal_map.png")),
              "synthetic goat run: an occlusal map was drawn without teeth.csv")
        check(not any(w in proc.stderr for w in ("teeth", "occlusion", "occlusal")),
              f"synthetic goat run: the missing teeth.csv should go unmentioned:\n{proc.stderr}")

        # 2. --times prints a share table, and --out puts the PNGs elsewhere.
        out = os.path.join(base, "synthetic_out")
        proc = run_plot(script, run, "--out", out, "--times", "0.25,0.75", "0.99")
        check(proc.returncode == 0, f"--times/--out run failed:\n{proc.stderr}")
        check_figures(out, "--out")
        table = parse_table(proc.stdout)
        if check(all(k in table for k in ("t_used", "LDA", "RDA", "LJ", "RJ", "sum")),
                 f"--times table lacks rows:\n{proc.stdout}"):
            check(abs(table["RJ"][0] - 36.0) < 0.5, f"RJ share at t=0.25 should be 36 %: {table['RJ']}")
            check(abs(table["LDA"][0] - 18.0) < 0.5, f"LDA share at t=0.25 should be 18 %: {table['LDA']}")
            check(table["LDA"][1] == 0.0 and table["RJ"][1] == 0.0,
                  f"LDA and RJ should carry nothing at t=0.75: {table['LDA']}, {table['RJ']}")
            check(table["RDA"][1] > 40 and table["LJ"][1] > 30,
                  f"RDA and LJ should carry the load at t=0.75: {table['RDA']}, {table['LJ']}")
            check(all(abs(v - 100.0) < 0.5 for v in table["sum"]), f"shares should sum to 100: {table['sum']}")
            check(abs(table["t_used"][2] - 0.99) < 0.01, f"nearest output time of 0.99: {table['t_used']}")

        # 3. Many regions (per-tooth ones that never touch: all-blank columns); only the seed's
        #    four are plotted, and without pose.csv or summary.json the script still draws.
        many = write_run(os.path.join(base, "many_regions"), extra_regions=8)
        os.remove(os.path.join(many, "pose.csv"))
        os.remove(os.path.join(many, "summary.json"))
        proc = run_plot(script, many, "--times", "0.1")
        check(proc.returncode == 0, f"many-region run without pose/summary failed:\n{proc.stderr}")
        check("Traceback" not in proc.stderr, f"traceback on the many-region run:\n{proc.stderr}")
        check_figures(many, "many regions")
        check("T38" in proc.stdout, f"--times should list every region, T38 missing:\n{proc.stdout}")

        # 4. Malformed run folders: one clear error line naming the file (and the column).
        empty = os.path.join(tmp, "no_resultants")
        os.makedirs(empty)
        shutil.copy(os.path.join(run, "summary.json"), empty)
        check_one_error(run_plot(script, empty), "missing resultants.csv", ["resultants.csv"])

        for column in ("F_over_clench", "ax_mm"):
            bad = os.path.join(tmp, f"no_{column}")
            os.makedirs(bad)
            drop_column(os.path.join(run, "resultants.csv"), os.path.join(bad, "resultants.csv"), column)
            check_one_error(run_plot(script, bad), f"missing column {column}", ["resultants.csv", column])

        garbled = os.path.join(tmp, "garbled")
        os.makedirs(garbled)
        with open(os.path.join(run, "resultants.csv")) as f:
            lines = f.read().splitlines()
        header = lines[0].split(",")
        cells = lines[5].split(",")
        cells[header.index("Fy_N")] = "12.x"
        lines[5] = ",".join(cells)
        with open(os.path.join(garbled, "resultants.csv"), "w") as f:
            f.write("\n".join(lines) + "\n")
        check_one_error(run_plot(script, garbled), "non-numeric field", ["resultants.csv", "Fy_N", "line 6"])

        check_one_error(run_plot(script, os.path.join(tmp, "does_not_exist")), "missing run folder",
                        ["does_not_exist"])

        # 5-8. The virtual T-Scan on a synthetic human run.
        check_orientation(script)
        check_human_run(script, base, tmp)

        # 9-13. The frames (goat and F1), own regions, fig 5's legend and the masked traces,
        #       --compare and --sweep.
        check_frames(script, base)
        check_own_regions(script, base)
        check_fig5_legend_and_traces(script, base)
        check_compare(script, base, tmp)
        check_sweep(script, base, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("plot_test: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
