"""Helpers of the plot package's tests: running `python3 -m quern_plot`, checking PNGs, reading
figures back (FigureCatcher) and the --times tables."""

import csv
import math
import os
import struct
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
PLOT_DIR = os.path.join(SOURCE_DIR, "tools", "plot")
FIGURES = ["fig4_action_points.png", "fig5_vertical_shares.png", "fig6_forces_and_points.png"]
COMPARE_FIGURES = ["compare_fig5_vertical_shares.png", "compare_fig6_forces.png", "compare_shares_by_phase.png"]
SWEEP_FIGURES = ["sweep_shares.png", "sweep_forces.png"]


def run_plot(*args):
    """`python3 -m quern_plot ARGS` as `quern plot` runs it (tools/plot first on PYTHONPATH)."""
    env = dict(os.environ, PYTHONPATH=PLOT_DIR + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", "quern_plot", *args], capture_output=True, text=True,
                          timeout=300, env=env)


def assert_that(condition, message):
    assert condition, message
    return condition


def png_size(path):
    """(width, height) from the IHDR chunk, or None if the file is not a PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def assert_png(path, label, min_size=(800, 500)):
    """A valid, non-blank PNG of sensible size."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg

    name = os.path.basename(path)
    if not assert_that(os.path.isfile(path), f"{label}: {name} was not written"):
        return
    size = png_size(path)
    if not assert_that(size is not None, f"{label}: {name} is not a PNG"):
        return
    assert_that(size[0] >= min_size[0] and size[1] >= min_size[1], f"{label}: {name} is only {size[0]}x{size[1]} px")
    assert_that(size[0] <= 6000 and size[1] <= 6000, f"{label}: {name} is {size[0]}x{size[1]} px, too large")
    pixels = mpimg.imread(path)[..., :3]
    # A blank or near-blank canvas has almost no variance; plotted lines on white give some.
    assert_that(float(pixels.var()) > 1e-3, f"{label}: {name} looks blank (variance {pixels.var():.2e})")
    non_white = float(np.mean(np.any(pixels < 0.9, axis=-1)))
    assert_that(non_white > 0.01, f"{label}: {name} has only {100 * non_white:.2f} % non-white pixels")


def assert_figures(out_dir, label):
    for name in FIGURES:
        assert_png(os.path.join(out_dir, name), label)


def assert_occlusal_map(path, label):
    """A valid, non-blank PNG of sensible size, with coloured discs (the loaded teeth) on it."""
    assert_png(path, label, min_size=(800, 600))
    if os.path.isfile(path) and png_size(path):
        import matplotlib.image as mpimg
        pixels = mpimg.imread(path)[..., :3]
        colourful = float(np.mean(pixels.max(axis=-1) - pixels.min(axis=-1) > 0.3))
        assert_that(colourful > 0.002, f"{label}: {os.path.basename(path)} shows no coloured tooth discs "
                                 f"({100 * colourful:.3f} % coloured pixels)")


def split_tables(stdout):
    """(region table, tooth table) of the --times output: the tooth table starts at its '#' line."""
    lines = stdout.splitlines()
    at = next((i for i, line in enumerate(lines) if line.startswith("#") and "each tooth's share" in line),
              len(lines))
    return parse_table("\n".join(lines[:at])), parse_table("\n".join(lines[at:]))


def assert_one_error(proc, label, must_name):
    """Exit code != 0 and exactly one error line on stderr naming what is wrong, no traceback."""
    assert_that(proc.returncode != 0, f"{label}: exit code 0 for a malformed run folder")
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert_that("Traceback" not in proc.stderr, f"{label}: Python traceback on stderr:\n{proc.stderr}")
    assert_that(len(lines) == 1, f"{label}: expected one stderr line, got {len(lines)}:\n{proc.stderr}")
    for word in must_name:
        assert_that(word in proc.stderr, f"{label}: stderr does not name {word!r}: {proc.stderr.strip()!r}")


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


def draw_figure(figure, run_dir, point, png_name):
    """(figure, Run): one of the package's run figures (fig4.fig4_contact_points,
    fig6.fig6_forces_and_points, ...) drawn in-process on run_dir with `point`, caught by
    FigureCatcher; what reading the run says on stderr is left out."""
    import contextlib
    import io

    from quern_plot.regions import region_colours
    from quern_plot.run_folder import Run

    catcher = FigureCatcher()
    with contextlib.redirect_stderr(io.StringIO()):
        run = Run(run_dir, point=point)
    figure(run, catcher, region_colours(run.order), run.plotted_regions(),
           os.path.join(run_dir, png_name))
    return catcher.figures[0], run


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


