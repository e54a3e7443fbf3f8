#!/usr/bin/python3
"""Test of tools/plot/quern_plot.py on synthetic run folders (exit code 0 = pass).

    /usr/bin/python3 tests/tools/plot_test.py [PATH/TO/quern_plot.py] [--keep DIR]

The synthetic run follows docs/outputs.md: four regions LDA, RDA, LJ, RJ over t_dimless 0..1,
a static clench with the seed's shares (18/14/32/36 %) until 0.5, then a shift of the load to
RDA + LJ while LDA and RJ lose contact (blank action points and centroids). --keep DIR writes
the synthetic run and its PNGs into DIR and leaves them there, for looking at.
"""

import argparse
import csv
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


def write_run(run_dir, extra_regions=0, steps=200):
    """Write resultants.csv, pose.csv and summary.json; extra_regions adds per-tooth regions."""
    os.makedirs(run_dir, exist_ok=True)
    t = np.linspace(0.0, 1.0, steps + 1)
    shares, points, lateral, total_y, s = synthetic_series(t)
    rows, sum_F = [], np.zeros((3, len(t)))
    for r in STATIC_SHARES:
        Fy = shares[r] / 100 * total_y
        F = np.vstack([lateral[r][0] * Fy, Fy, lateral[r][1] * Fy])
        P = np.vstack(points[r])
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
        for i in range(len(t)):
            row = [t[i] * DURATION_S, t[i], 20 + d[0, i], -30 + d[1, i], d[2, i], d[0, i], d[1, i],
                   d[2, i], math.cos(angle[i] / 2), 0, math.sin(angle[i] / 2), 0, 0,
                   math.degrees(angle[i]), 0]
            for _ in springs:
                row += [0, total_y[i] / 3, -8 * s[i]]
            row += [0, 0, 40.0 if t[i] >= 0.5 else 0.0]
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
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    return run_dir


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


def check_figures(out_dir, label):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg

    for name in FIGURES:
        path = os.path.join(out_dir, name)
        if not check(os.path.isfile(path), f"{label}: {name} was not written"):
            continue
        size = png_size(path)
        if not check(size is not None, f"{label}: {name} is not a PNG"):
            continue
        check(size[0] >= 800 and size[1] >= 500, f"{label}: {name} is only {size[0]}x{size[1]} px")
        pixels = mpimg.imread(path)[..., :3]
        # A blank or near-blank canvas has almost no variance; plotted lines on white give some.
        check(float(pixels.var()) > 1e-3, f"{label}: {name} looks blank (variance {pixels.var():.2e})")
        non_white = float(np.mean(np.any(pixels < 0.9, axis=-1)))
        check(non_white > 0.01, f"{label}: {name} has only {100 * non_white:.2f} % non-white pixels")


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
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("plot_test: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
