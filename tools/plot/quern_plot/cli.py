"""The command line: one run folder (figs 4-6, the occlusal map, the --times tables), --compare
or --sweep. A malformed folder: exit code 1 and one error line naming the file (and the column);
a command line asking for two modes at once or for nothing: exit code 2 and one line."""

import argparse
import os
import sys

from .compare import compare_runs
from .errors import RunFolderError, UsageError
from .fig4 import fig4_contact_points
from .fig5 import fig5_vertical_shares
from .fig6 import fig6_forces_and_points
from .functional_crown import fig_removed_material, is_functional_crown
from .muscles import fig9_joint_and_bite_forces, fig_muscle_forces
from .occlusal_map import fig_occlusal_map
from .points import ALIASES, POINT_CHOICES, point_choice
from .regions import region_colours
from .report import write_report
from .run_folder import Run
from .style import pyplot
from .sweep import plot_sweep
from .times_table import parse_times, print_shares, print_tooth_shares

SINGLE_RUN_FIGURES = (("fig4_action_points.png", fig4_contact_points),   # the seed: "points of action"
                      ("fig5_vertical_shares.png", fig5_vertical_shares),
                      ("fig6_forces_and_points.png", fig6_forces_and_points))


def parser():
    p = argparse.ArgumentParser(
        prog="quern_plot",
        description="Plot a Quern run folder as the seed paper's Figs 4, 5 and 6 (and the occlusal "
                    "map); overlay cases (--compare) or plot a parameter sweep (--sweep).")
    p.add_argument("run_dir", metavar="RUN_DIR", nargs="?", help="folder written by `quern run --out`")
    p.add_argument("--compare", metavar="RUN_DIR", nargs="+",
                   help="overlay these run folders (the first is the reference) into "
                        "OUT_DIR/compare_*.png; needs --out")
    p.add_argument("--sweep", metavar="SWEEP_DIR",
                   help="plot a sweep folder (sweep.json, sweep.csv) into "
                        "SWEEP_DIR/sweep_shares.png, sweep_forces.png and sweep_newtons.png")
    p.add_argument("--report", metavar="DIR",
                   help="write one self-contained DIR/report.html (or OUT_DIR/report.html) for a "
                        "run, compare or sweep folder, figures embedded")
    p.add_argument("--out", metavar="OUT_DIR",
                   help="where to write the PNGs or the report (default RUN_DIR or SWEEP_DIR)")
    p.add_argument("--times", metavar="T1,T2", type=parse_times, nargs="+",
                   help="print the regions' vertical shares (and, with teeth.csv, the teeth's "
                        "shares) at these t_dimless values, and draw the occlusal map at them "
                        "(default: the phase ends and the times the guidance changes)")
    p.add_argument("--point", choices=list(POINT_CHOICES) + list(ALIASES), default="pierce",
                   help="the point drawn for each region: pierce (default; where the central axis "
                        "meets the region's surface), centroid (of the contact points) or seed "
                        "(the seed's action point, nearest the origin on the central axis; "
                        "'action' is the same)")
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    # "--times 0.2,0.4 0.9" gives [[0.2, 0.4], [0.9]].
    times = [t for group in args.times or [] for t in group]
    try:
        modes = [m for m, given in (("RUN_DIR", args.run_dir), ("--compare", args.compare),
                                    ("--sweep", args.sweep), ("--report", args.report)) if given]
        if len(modes) != 1:
            raise UsageError("give one of RUN_DIR, --compare RUN_DIR RUN_DIR ..., --sweep SWEEP_DIR "
                             "or --report DIR"
                             + (f", not {' and '.join(modes)}" if modes else ""))
        if times and not args.run_dir:
            raise UsageError(f"--times applies to a single run folder, not to {modes[0]}")
        point = point_choice(args.point)
        if args.compare is not None:
            if len(args.compare) < 2:
                raise UsageError("--compare needs at least two run folders")
            if not args.out:
                raise UsageError("--compare needs --out OUT_DIR")
            written = compare_runs(args.compare, args.out, point)
        elif args.report is not None:
            if args.out:
                os.makedirs(args.out, exist_ok=True)
            written = [write_report(args.report,
                                    os.path.join(args.out, "report.html") if args.out else None)]
        elif args.sweep is not None:
            written = plot_sweep(args.sweep, args.out or args.sweep)
        else:
            written = plot_run(args.run_dir, args.out or args.run_dir, point, times)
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
    if is_functional_crown(run_dir):  # a study folder: its carved crown; its runs are in it
        os.makedirs(out_dir, exist_ok=True)
        return [fig_removed_material(run_dir, pyplot(), os.path.join(out_dir, "fig_removed_material.png"))]
    run = Run(run_dir, point=point)
    os.makedirs(out_dir, exist_ok=True)
    plt = pyplot()
    regions = run.plotted_regions()
    colours = region_colours(run.order)
    written = []
    for name, draw in SINGLE_RUN_FIGURES:
        path = os.path.join(out_dir, name)
        draw(run, plt, colours, regions, path)
        written.append(path)
    # The virtual T-Scan needs teeth: goat runs have no teeth.csv and get no occlusal map.
    if run.teeth is not None:
        path = os.path.join(out_dir, "fig_occlusal_map.png")
        if fig_occlusal_map(run, plt, path, times):
            written.append(path)
    # Runs with muscles: their forces, and the joints' and the bite's as the seed's Fig 9.
    if os.path.isfile(os.path.join(run_dir, "muscles.csv")):
        for name, draw in (("fig_muscle_forces.png", fig_muscle_forces),
                           ("fig9_joint_and_bite_forces.png", fig9_joint_and_bite_forces)):
            path = os.path.join(out_dir, name)
            draw(run_dir, plt, path)
            written.append(path)
    if times:
        print_shares(run, times)
        if run.teeth is not None:
            print_tooth_shares(run, times)
    return written
