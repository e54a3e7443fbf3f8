"""quern_plot.report (`quern report DIR`): report.html for a run, a compare and a sweep, opened
in headless Chromium (chromium_page.py). Each page must render: every figure decoded (natural
size > 0), no exception or console or log error, its tables there; the compare's headline gives
the numbers of compare.json. Screenshots go to pytest's folder, or to --keep DIR."""

import json
import os
import re
import subprocess

import pytest

import synthetic
from chromium_page import load_page
from support import SOURCE_DIR, png_size, run_plot


@pytest.fixture(scope="module")
def compare_dir(quern_binary, base):
    """`quern compare` of the short goat run (tests/scenarios/data/goat_small.yaml) and the same
    with RDA 4 mm down, as goat_rda_lowered_4mm.yaml does it: compare.json as the engine writes
    it from real runs."""
    lowered = os.path.join(base, "report_goat_small_rda_lowered.yaml")
    with open(lowered, "w") as f:
        f.write(f"base: {SOURCE_DIR}/tests/scenarios/data/goat_small.yaml\n"
                "name: goat_small_rda_lowered\n"
                "edits:\n  - move: {jaw: lower, region: RDA, translate_mm: [0, -4, 0]}\n")
    out = os.path.join(base, "report_compare")
    proc = subprocess.run([quern_binary, "compare", f"{SOURCE_DIR}/tests/scenarios/data/goat_small.yaml",
                           lowered, "--out", out], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return out


def render(folder, base, name, quern_binary=None):
    """report.html through `quern report` (or the package), then Chromium; (facts, html)."""
    if quern_binary:
        proc = subprocess.run([quern_binary, "report", folder], capture_output=True, text=True,
                              timeout=300)
    else:
        proc = run_plot("--report", folder)
    assert proc.returncode == 0 and "Traceback" not in proc.stderr, proc.stderr
    page = os.path.join(folder, "report.html")
    with open(page, encoding="utf-8") as f:
        text = f.read()
    shot = os.path.join(base, f"report_{name}.png")
    facts = load_page(page, shot)
    assert facts["errors"] == [], f"{page}: {facts['errors']}"
    size = png_size(shot)
    assert size and size[0] == 1280 and size[1] > 1000, f"{shot}: {size}"
    return facts, text


def assert_figures(facts, expected):
    assert len(facts["images"]) == expected, facts["images"]
    for img in facts["images"]:
        assert img["src_kind"] == "data:image/png;base64,", img  # embedded, nothing fetched
        assert img["complete"] and img["natural_width"] > 300 and img["natural_height"] > 200, img


def test_a_run_report_renders_its_tables_and_figures(goat_run, base):
    facts, text = render(goat_run, base, "run")
    assert_figures(facts, 3)
    assert facts["tables"] == 2
    assert facts["headings"][0].startswith("Quern run: ")
    assert facts["headings"][1:3] == ["Each region at each phase end", "Largest share over each phase"]
    assert "From summary.json phases[].regions" in facts["text"]
    assert "http" not in re.sub(r'src="data:[^"]*"', "", text)  # nothing from the network


def test_a_human_run_report_has_the_guidance_and_the_occlusal_map(human_run, base):
    facts, _ = render(human_run, base, "human")
    assert_figures(facts, 4)  # figs 4-6 and the occlusal map
    assert "Guidance" in facts["headings"]
    with open(os.path.join(human_run, "summary.json")) as f:
        first = json.load(f)["occlusion"]["first_contact"]
    assert f"First tooth to touch: {first['tooth']}" in facts["text"]


def test_a_compare_report_opens_with_the_changes_from_compare_json(compare_dir, base, quern_binary):
    facts, _ = render(compare_dir, base, "compare", quern_binary)
    assert_figures(facts, 3)
    assert facts["headings"][1] == "What changed"
    with open(os.path.join(compare_dir, "compare.json")) as f:
        c = json.load(f)
    ref, case = (x["name"] for x in c["cases"])
    for phase, regions in c["phases"].items():
        joints = [regions[r][k]["F_N"] for r in ("LJ", "RJ") for k in (ref, case)]
        a, b = joints[0] + joints[2], joints[1] + joints[3]
        line = f"{case} against {ref}, at the end of {phase}: total joint load"
        assert line in facts["text"], facts["text"][:2000]
        assert f"({a:.1f} → {b:.1f} N)" in facts["text"], (phase, a, b)
    assert facts["tables"] == len(c["phases"]) + 1  # one per phase and the maxima


def test_a_sweep_report_lists_every_case(base):
    sweep = synthetic.write_sweep(os.path.join(base, "report_sweep"), {"lift_mm": [0, 1, 2]})
    facts, _ = render(sweep, base, "sweep")
    assert_figures(facts, 2)
    assert facts["tables"] == 2  # one per phase
    for k in range(3):
        assert f"case_{k:03d}" in facts["text"]


def test_the_browser_check_sees_a_broken_figure_and_a_script_error(tmp_path):
    """The checks above can fail: a figure that does not decode and a throwing script show."""
    page = tmp_path / "broken.html"
    page.write_text('<!DOCTYPE html><html><body><img src="data:image/png;base64,iVBORw0KGgo=">'
                    "<script>undefined_function();</script></body></html>")
    facts = load_page(str(page), str(tmp_path / "broken.png"))
    assert facts["images"][0]["natural_width"] == 0
    assert any("undefined_function" in e for e in facts["errors"]), facts["errors"]


def test_a_folder_that_is_neither_is_one_error_line(tmp_path):
    proc = run_plot("--report", str(tmp_path))
    assert proc.returncode == 1
    assert proc.stderr.count("\n") == 1 and "not a run, compare or sweep folder" in proc.stderr


@pytest.mark.parametrize("status, says", [
    ("running", "Incomplete run (status running): did not finish at t = 0.2 s (killed, or still running)"),
    ("stopped", "Incomplete run (status stopped): stopped by SIGINT at t = 0.2 s"),
])
def test_an_interrupted_run_folder_is_reported_as_incomplete(tmp_path, status, says):
    """summary.json as the engine leaves it when a run is killed (written at the start, status
    running) or stopped by a signal: the report renders and says so at the top."""
    folder = synthetic.write_run(str(tmp_path / status))
    path = os.path.join(folder, "summary.json")
    with open(path) as f:
        s = json.load(f)
    s.update(status=status, completed=False)
    s.setdefault("run", {})["last_output_s"] = 0.2
    if status == "stopped":
        s["stopped_by"] = "SIGINT"
    with open(path, "w") as f:
        json.dump(s, f)
    proc = run_plot("--report", folder)
    assert proc.returncode == 0, proc.stderr
    with open(os.path.join(folder, "report.html"), encoding="utf-8") as f:
        text = f.read()
    assert says in text
