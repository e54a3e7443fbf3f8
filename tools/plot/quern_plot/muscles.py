"""The muscle-driven figures of a run with muscles.csv: each muscle's force through time, and the
joints' and the bite's forces through time as fe-kinetics-of-chewing-cycles.txt's Fig 9. Both read
the engine's files (muscles.csv, resultants.csv, summary.json's phases) and decide nothing."""

import os

import numpy as np

from .tables import as_float, force_magnitude, read_csv_columns, read_json_object


def _phase_ends(run_dir):
    path = os.path.join(run_dir, "summary.json")
    if not os.path.isfile(path):
        return []
    phases = read_json_object(path).get("phases", [])
    return [(p.get("name", ""), as_float(p.get("end_s"))) for p in phases if as_float(p.get("end_s"))]


def _phase_lines(ax, ends, t_max):
    for name, end in ends:
        if 0 < end < t_max * 0.999:
            ax.axvline(end, color="0.35", ls="--", lw=1.0, zorder=1)
        ax.text(end, 1.01, name.replace("_", " "), transform=ax.get_xaxis_transform(), ha="right",
                va="bottom", fontsize=8, color="0.25")


def fig_muscle_forces(run_dir, plt, out_path):
    """Each muscle's tension [N] through time (muscles.csv), the strongest first in the legend."""
    m = read_csv_columns(os.path.join(run_dir, "muscles.csv"), ["time_s", "muscle", "F_N"], ["muscle", "phase"])
    names = list(dict.fromkeys(m["muscle"]))
    peaks = {n: float(np.nanmax(m["F_N"][m["muscle"] == n])) for n in names}
    shown = [n for n in sorted(names, key=lambda n: -peaks[n]) if peaks[n] > 0]
    fig, ax = plt.subplots(figsize=(11, 6), dpi=110)
    cmap = plt.get_cmap("tab20")
    for k, n in enumerate(shown):
        sel = m["muscle"] == n
        ls = "-" if n.startswith("r") else "--"  # F1's names: r... right, l... left
        ax.plot(m["time_s"][sel], m["F_N"][sel], ls, color=cmap(k % 20), lw=1.6, label=n)
    t_max = float(np.nanmax(m["time_s"]))
    _phase_lines(ax, _phase_ends(run_dir), t_max)
    ax.set_xlim(0, t_max)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("muscle tension [N]")
    ax.set_title("Muscle forces (muscles.csv)", pad=18)
    ax.grid(alpha=0.3)
    ax.legend(ncol=2, fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
    fig.tight_layout()
    fig.savefig(out_path)
    plt.close(fig)


def fig9_joint_and_bite_forces(run_dir, plt, out_path):
    """|F| [N] of each joint (LJ, RJ) and of the bite (the bolus if the run has one, else the teeth)
    through time, as the seed's Fig 9 (resultants.csv)."""
    r = read_csv_columns(os.path.join(run_dir, "resultants.csv"), ["time_s", "region", "Fx_N", "Fy_N", "Fz_N"],
                         ["region", "resultant"])
    present = set(r["region"])
    bite = "bolus" if "bolus" in present else "teeth"
    fig, ax = plt.subplots(figsize=(11, 6), dpi=110)
    styles = {"LJ": ("tab:blue", "left joint (LJ)"), "RJ": ("tab:red", "right joint (RJ)"),
              bite: ("k", f"bite ({bite})")}
    t_max = 0.0
    F = force_magnitude(r)
    for region, (colour, label) in styles.items():
        if region not in present:
            continue
        sel = r["region"] == region
        f = np.nan_to_num(F[sel])
        ax.plot(r["time_s"][sel], f, color=colour, lw=2.0, label=label)
        t_max = max(t_max, float(np.nanmax(r["time_s"][sel])))
    _phase_lines(ax, _phase_ends(run_dir), t_max)
    ax.set_xlim(0, t_max)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("force [N]")
    ax.set_title("Joint and bite forces (resultants.csv; the seed's Fig 9)", pad=18)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", frameon=False)
    fig.tight_layout()
    fig.savefig(out_path)
    plt.close(fig)
