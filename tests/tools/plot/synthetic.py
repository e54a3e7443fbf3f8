"""Synthetic run, comparison and sweep folders as `quern run`, `compare` and `sweep` write them
(docs/outputs.md), for the plot package's tests.

The goat-style run: four regions LDA, RDA, LJ, RJ over t_dimless 0..1, a static clench with the
seed's shares (18/14/32/36 %) until 0.5, then a shift of the load to RDA + LJ while LDA and RJ
lose contact (blank points): without teeth.csv, so without an occlusal map.

The human run adds the virtual T-Scan outputs (teeth.csv, occlusion.csv, guidance.csv,
summary.json's model.teeth, guidance and first contact): 32 FDI teeth on a parabolic arch in the
F1 frame, a clench in which the molars carry most, then an excursion to the right in which the
left teeth drop out while the right canine takes over.
"""

import csv
import json
import lzma
import math
import os
import struct
import zlib

import numpy as np

CLENCH_N = 659.0      # the seed's total clench force
DURATION_S = 0.4
RESULTANT_COLUMNS = ["time_s", "t_dimless", "region", "resultant", "Fx_N", "Fy_N", "Fz_N",
                     "Mx_Nm", "My_Nm", "Mz_Nm", "ax_mm", "ay_mm", "az_mm", "cx_mm", "cy_mm", "cz_mm",
                     "px_mm", "py_mm", "pz_mm", "Mcx_Nm", "Mcy_Nm", "Mcz_Nm", "contact_nodes",
                     "area_mm2", "max_pen_mm", "vertical_share_pct", "F_over_clench"]
STATIC_SHARES = {"LDA": 18.0, "RDA": 14.0, "LJ": 32.0, "RJ": 36.0}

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
    # The engine's guidance (docs/outputs.md) through the run, into guidance.csv; at the
    # excursion's end the right teeth 43, 46, 47, 48 carry over 10 % of that side (44 9 %).
    lateral = -3.2 * s    # the control node slides 3.2 mm to the subject's right (-x)
    rows = [synthetic_guidance({n: float(v[i]) for n, v in shares.items() if n // 10 in (3, 4)}, lateral[i])
            for i in range(len(t))]
    write_guidance_csv(os.path.join(run_dir, "guidance.csv"), t, rows)
    summary["phases"] = [{"name": "clench", "end_s": HUMAN_CLENCH_END * DURATION_S,
                          "end_t_dimless": HUMAN_CLENCH_END, "regions": {}},
                         {"name": "excursion_right", "end_s": DURATION_S, "end_t_dimless": 1.0,
                          "regions": {}}]
    for phase, k in zip(summary["phases"], k_end):
        phase["teeth"] = {f"T{n}": {"share_pct": float(v[k]), "vertical_N": float(v[k] / 100 * bite[k])}
                          for n, v in shares.items()}
        phase["guidance"] = dict(rows[k])
        phase["snapshot_s"] = float(t[k] * DURATION_S)
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    return run_dir


EXCURSION_MM = 0.1   # the engine's kExcursion_m
GUIDANCE_COLUMNS = ["time_s", "t_dimless", "lateral_mm", "kind", "working_side", "guiding_teeth",
                    "balancing_contacts", "interfering_teeth", "canine_pct", "working_side_pct",
                    "balancing_side_pct", "interference_pct"]


def synthetic_guidance(lower, lateral_mm):
    """The engine's guidance (engine/analysis/occlusion_report.h, as docs/outputs.md states it) of
    the lower teeth's shares {fdi: %} with the jaw moved lateral_mm toward the subject's left: the
    synthetic run's guidance.csv rows, so that the plots have the engine's output to draw."""
    if abs(lateral_mm) < EXCURSION_MM:
        return {"kind": "no excursion", "lateral_mm": lateral_mm}
    v = {n: x for n, x in lower.items() if math.isfinite(x)}
    total = sum(v.values())
    g = {"lateral_mm": lateral_mm, "working_side": "", "guiding_teeth": [], "balancing_contacts": [],
         "interfering_teeth": [], "kind": "none", "canine_pct": 0.0, "working_side_pct": 0.0,
         "balancing_side_pct": 0.0, "interference_pct": 0.0}
    if not total > 0:
        return g
    work = 3 if lateral_mm > 0 else 4
    side = sum(max(0.0, x) for n, x in v.items() if n // 10 == work)
    other = sum(max(0.0, x) for n, x in v.items() if n // 10 != work)
    canine = sum(max(0.0, x) for n, x in v.items() if n // 10 == work and n % 10 == 3)
    g["working_side"] = "left" if work == 3 else "right"
    g["guiding_teeth"] = sorted(n for n, x in v.items() if n // 10 == work and side > 0 and x >= 0.1 * side)
    g["balancing_contacts"] = sorted(n for n, x in v.items() if n // 10 != work and x >= 0.1 * total)
    canine_guidance = side > 0 and canine >= 0.5 * side
    free = {n: x for n, x in v.items() if n // 10 != work or (canine_guidance and n % 10 != 3)}
    g["interfering_teeth"] = sorted(n for n, x in free.items() if x >= 0.1 * total)
    g["interference_pct"] = 100.0 * sum(max(0.0, x) for x in free.values()) / total
    g["canine_pct"] = 100.0 * canine / side if side > 0 else 0.0
    g["working_side_pct"] = 100.0 * side / total
    g["balancing_side_pct"] = 100.0 * other / total
    canine_guides = any(n % 10 == 3 for n in g["guiding_teeth"])
    g["kind"] = ("balancing contact" if g["balancing_contacts"] else "none" if not side > 0
                 else "canine guidance" if canine_guidance
                 else "group function" if canine_guides and len(g["guiding_teeth"]) >= 2
                 else "posterior contact")
    return g


def write_guidance_csv(path, t, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(GUIDANCE_COLUMNS)
        for ti, g in zip(t, rows):
            cells = [fmt(ti * DURATION_S), fmt(ti), fmt(g["lateral_mm"]), g["kind"], g.get("working_side", "")]
            cells += [" ".join(str(n) for n in g.get(c, [])) for c in GUIDANCE_COLUMNS[5:8]]
            cells += [fmt(g[c]) if c in g else "" for c in GUIDANCE_COLUMNS[8:]]
            w.writerow(cells)


def write_vtp_frame(path, pieces, jaws=None, compress=None):
    """A contacts/ frame as `quern run` writes it (appended raw VTK XML PolyData, UInt64 headers),
    with only what the plot reads: Points and the point data region_id (and jaw, one value per
    piece, when given). compress: "zlib" or "lzma" blocks, as vtkZLibDataCompressor and
    vtkLZMADataCompressor (`quern run`) write them; None: plain."""
    blocks, offset, xml = [], 0, []
    for k, (points, region) in enumerate(pieces):
        arrays = [("region_id", "Int32", 1, np.asarray(region, dtype="<i4"))]
        if jaws is not None:
            arrays.append(("jaw", "Int32", 1, np.full(len(points), jaws[k], dtype="<i4")))
        arrays.append(("Points", "Float64", 3, np.asarray(points, dtype="<f8")))
        tags = []
        for name, vtk_type, components, values in arrays:
            data = values.tobytes()
            if compress:   # one block: [blocks, block size, last block size, compressed sizes]
                packed = zlib.compress(data) if compress == "zlib" else \
                    lzma.compress(data, format=lzma.FORMAT_XZ, check=lzma.CHECK_CRC32)
                block = struct.pack("<4Q", 1, len(data), len(data), len(packed)) + packed
            else:
                block = struct.pack("<Q", len(data)) + data
            blocks.append(block)
            tags.append(f'        <DataArray type="{vtk_type}" Name="{name}" NumberOfComponents="{components}" '
                        f'format="appended" offset="{offset}"/>\n')
            offset += len(block)
        xml.append(f'    <Piece NumberOfPoints="{len(points)}" NumberOfPolys="0">\n'
                   f'      <PointData Scalars="region_id">\n{"".join(tags[:-1])}      </PointData>\n'
                   f'      <Points>\n{tags[-1]}      </Points>\n    </Piece>\n')
    compressor = {None: "", "zlib": ' compressor="vtkZLibDataCompressor"',
                  "lzma": ' compressor="vtkLZMADataCompressor"'}[compress]
    head = (f'<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            f'header_type="UInt64"{compressor}>\n  <PolyData>\n' + "".join(xml) +
            '  </PolyData>\n  <AppendedData encoding="raw">\n   _')
    with open(path, "wb") as f:
        f.write(head.encode() + b"".join(blocks) + b"\n  </AppendedData>\n</VTKFile>\n")


def write_compare_case(run_dir, name, lj_shift_mm=0.0, share_scale=None):
    """A goat-style run (write_run) renamed, with LJ's action and pierce points moved along x and
    shares rescaled,
    so that the cases differ."""
    write_run(run_dir)
    path = os.path.join(run_dir, "resultants.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        if row["region"] == "LJ" and row["ax_mm"]:
            row["ax_mm"] = fmt(float(row["ax_mm"]) + lj_shift_mm)
            row["px_mm"] = fmt(float(row["px_mm"]) + lj_shift_mm)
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




def read_guidance_rows(path):
    """guidance.csv's rows as dicts of strings (t_dimless as a float)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        row["t_dimless"] = float(row["t_dimless"])
    return rows


def write_guidance_rows(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, GUIDANCE_COLUMNS)
        w.writeheader()
        w.writerows({c: (fmt(v) if c == "t_dimless" else v) for c, v in row.items()} for row in rows)
