"""--report (`quern report DIR`): one self-contained report.html for a run, a compare or a sweep
folder. It reads what the engine decided (summary.json, guidance.csv via the figures,
compare.json, sweep.csv) and never re-derives it; each table names its file. The figures are
the plot package's own, drawn into a temporary folder and embedded."""

import os
import tempfile

import numpy as np

from . import html as h
from .compare import compare_runs
from .errors import RunFolderError
from .regions import is_joint, own_regions
from .sweep import plot_sweep, read_sweep
from .tables import as_float, dig, read_json_object

FIGURE_CAPTIONS = {
    "fig4_action_points.png": "Fig 4: where each region's resultant acts (pierce points), three views",
    "fig5_vertical_shares.png": "Fig 5: each region's share of the vertical contact force through time",
    "fig6_forces_and_points.png": "Fig 6: forces and the drawn points through time",
    "fig_occlusal_map.png": "Occlusal map (virtual T-Scan) at the phase ends and where the guidance changes",
    "compare_fig5_vertical_shares.png": "Vertical shares through time, every case overlaid",
    "compare_fig6_forces.png": "Forces over the clench force, and the joints' points against the reference",
    "compare_shares_by_phase.png": "Each region's share at each phase end, per case",
    "sweep_shares.png": "Vertical shares at each phase end against the swept parameter",
    "sweep_forces.png": "|F| / clench force at each phase end against the swept parameter",
    "sweep_newtons.png": "|F| in N at each phase end against the swept parameter",
}


def folder_kind(folder):
    for name, kind in (("compare.json", "compare"), ("sweep.json", "sweep"), ("summary.json", "run")):
        if os.path.isfile(os.path.join(folder, name)):
            return kind
    raise RunFolderError(f"{folder}: no summary.json, compare.json or sweep.json "
                         "(not a run, compare or sweep folder)")


def write_report(folder, out_path=None):
    """Writes the report; returns its path."""
    if not os.path.isdir(folder):
        raise RunFolderError(f"{folder}: not a directory")
    kind = folder_kind(folder)
    out_path = out_path or os.path.join(folder, "report.html")
    with tempfile.TemporaryDirectory() as tmp:
        if kind == "run":
            title, parts = run_report(folder, tmp)
        elif kind == "compare":
            title, parts = compare_report(folder, tmp)
        else:
            title, parts = sweep_report(folder, tmp)
        text = h.page(title, parts)
    with open(out_path, "w", encoding="utf-8") as f:
        f.write(text)
    return out_path


def figures(paths):
    return [h.figure(p, FIGURE_CAPTIONS.get(os.path.basename(p), os.path.basename(p)))
            for p in paths if p.endswith(".png")]


def norm(v):
    """|F| of a summary.json force vector (or a number)."""
    if isinstance(v, list) and len(v) == 3 and all(as_float(x) is not None for x in v):
        return float(np.linalg.norm(v))
    return as_float(v)


def phases_of(summary):
    return [p for p in summary.get("phases", []) if isinstance(p, dict) and "name" in p]


def regions_of(summary):
    regions = dig(summary, "model", "regions")
    if isinstance(regions, list):
        return [str(r) for r in regions]
    seen = []
    for p in phases_of(summary):
        seen += [r for r in p.get("regions", {}) if r not in seen]
    return seen


# ---- one run ---------------------------------------------------------------------------------

def run_report(folder, tmp):
    summary_path = os.path.join(folder, "summary.json")
    s = read_json_object(summary_path)
    name = dig(s, "scenario", "name") or os.path.basename(os.path.normpath(folder))
    phases, regions = phases_of(s), regions_of(s)
    parts = [h.paragraph(f"Run folder {os.path.abspath(folder)}. Scenario {name}."),
             h.paragraph(run_headline(s, phases, regions), "headline")]
    if s.get("completed") is False:
        parts.append(h.paragraph(incomplete_text(s), "warning"))
    if s.get("warnings"):
        parts += [h.heading("Warnings"), h.bullets([str(w) for w in s["warnings"]], "warning")]
    loaded = [r for r in regions if ever_loaded(phases, r)]
    src = "summary.json phases[].regions (vertical_share_pct; F_N as |F|)"
    parts += [h.heading("Each region at each phase end"),
              h.table(["region"] + [f"{p['name']} {c}" for p in phases for c in ("share", "|F|")],
                      [[r] + [c for p in phases for c in phase_end_cells(p, r)] for r in loaded],
                      src)]
    parts += [h.heading("Largest share over each phase"),
              h.table(["region"] + [p["name"] for p in phases],
                      [[r] + [peak_text(dig(p, "maxima", "regions", r)) for p in phases]
                       for r in loaded],
                      "summary.json phases[].maxima.regions (max_pct, the first t/T it is reached)")]
    if len(loaded) < len(regions):
        parts.append(h.paragraph("Without load at any phase end and at every output time (left "
                                 "out of both tables): "
                                 + ", ".join(r for r in regions if r not in loaded) + "."))
    parts += guidance_parts(s, phases)
    from .cli import plot_run  # here: cli imports this module

    plotted = plot_run(folder, tmp, "pierce", [])
    parts += [h.heading("Figures")] + figures(plotted)
    return f"Quern run: {name}", parts


def incomplete_text(s):
    """An interrupted run folder in summary.json's words (status, stopped_by, failure): its
    results end at the last output time, and a phase it did not reach has none."""
    status = s.get("status", "running")
    reached = dig(s, "run", "last_output_s")
    at = f" at t = {reached:.4g} s" if isinstance(reached, (int, float)) else ""
    why = {"stopped": f"stopped by {s.get('stopped_by', 'a signal')}{at}",
           "failed": f"failed{at}: {s.get('failure', 'no reason given')}"}.get(
        status, f"did not finish{at} (killed, or still running)")
    return (f"Incomplete run (status {status}): {why}. The results end at the last output time; "
            "a phase the run did not reach has no results.")


def ever_loaded(phases, region):
    """A share at a phase end or a largest share over a phase above 0.05 % (what the tables
    print as 0.0 % is left out)."""
    for p in phases:
        for v in (dig(p, "regions", region, "vertical_share_pct"),
                  dig(p, "maxima", "regions", region, "max_pct")):
            if as_float(v) is not None and abs(as_float(v)) >= 0.05:
                return True
    return False


def phase_end_cells(phase, region):
    rec = dig(phase, "regions", region)
    if not isinstance(rec, dict):
        return ["-", "-"]
    return [h.pct(as_float(rec.get("vertical_share_pct"))), h.newtons(norm(rec.get("F_N")))]


def peak_text(peak):
    if not isinstance(peak, dict) or as_float(peak.get("max_pct")) is None:
        return "-"
    t = as_float(peak.get("t_dimless"))
    return h.pct(peak["max_pct"]) + (f" at t/T {t:.2f}" if t is not None else "")


def run_headline(s, phases, regions):
    """What the run found, phase by phase, in the engine's words (summary.json)."""
    sentences = []
    own, _ = own_regions(regions)  # unions (molars, LDA of teeth) would repeat their teeth
    for p in phases:
        shares = {r: as_float(dig(p, "regions", r, "vertical_share_pct")) for r in own}
        shares = {r: v for r, v in shares.items() if v is not None and v > 0.05}
        if not shares:
            sentences.append(f"{p['name']}: no contact at its end.")
            continue
        top = sorted(shares, key=lambda r: -shares[r])[:4]
        text = f"{p['name']} (end, t/T {as_float(p.get('end_t_dimless')) or 0:.2f}): " + \
            ", ".join(f"{r} {h.pct(shares[r])}" for r in top)
        kind = dig(p, "guidance", "kind")
        if kind and kind != "no excursion":
            text += f"; guidance {kind}"
        balancing = dig(p, "maxima", "balancing_side_pct")
        if isinstance(balancing, dict) and as_float(balancing.get("max_pct")):
            teeth = " ".join(str(t) for t in balancing.get("balancing_contacts") or [])
            text += (f"; balancing side up to {peak_text(balancing)}"
                     + (f" (teeth {teeth})" if teeth else ""))
        sentences.append(text + ".")
    first = dig(s, "occlusion", "first_contact")
    if isinstance(first, dict) and first.get("tooth"):
        ties = first.get("ties") or []
        sentences.append(f"First tooth to touch: {first['tooth']} at {h.seconds(as_float(first.get('time_s')))}"
                         + (f" (ties: {', '.join(ties)})" if ties else "") + ".")
    return " ".join(sentences)


def guidance_parts(s, phases):
    """With teeth: each phase's guidance and the changes through time (summary.json)."""
    rows = []
    for p in phases:
        g = p.get("guidance")
        if not isinstance(g, dict):
            continue
        rows.append([p["name"], g.get("kind", "-"), g.get("working_side") or "-",
                     " ".join(map(str, g.get("guiding_teeth") or [])) or "-",
                     " ".join(map(str, g.get("balancing_contacts") or [])) or "-",
                     peak_text(dig(p, "maxima", "balancing_side_pct")),
                     peak_text(dig(p, "maxima", "interference_pct"))])
    if not rows:
        return []
    parts = [h.heading("Guidance"),
             h.table(["phase", "at its end", "working side", "guiding teeth", "balancing contacts",
                      "largest balancing share", "largest interference"], rows,
                     "summary.json phases[].guidance and phases[].maxima")]
    changes = dig(s, "occlusion", "guidance_changes")
    if isinstance(changes, list) and changes:
        parts.append(h.table(
            ["t/T", "time", "guidance", "working side", "guiding teeth", "balancing contacts"],
            [[f"{as_float(c.get('t_dimless')) or 0:.2f}", h.seconds(as_float(c.get("time_s"))),
              c.get("kind", "-"), c.get("working_side") or "-",
              " ".join(map(str, c.get("guiding_teeth") or [])) or "-",
              " ".join(map(str, c.get("balancing_contacts") or [])) or "-"] for c in changes],
            "summary.json occlusion.guidance_changes (the same rule as guidance.csv)"))
    return parts


# ---- a comparison ----------------------------------------------------------------------------

def compare_report(folder, tmp):
    index_path = os.path.join(folder, "compare.json")
    c = read_json_object(index_path)
    cases = [x for x in c.get("cases", []) if isinstance(x, dict) and "name" in x]
    if len(cases) < 2:
        raise RunFolderError(f"{index_path}: 'cases' should list at least two cases")
    ref = cases[0]
    ref_summary = read_json_object(os.path.join(ref["dir"], "summary.json"))
    # compare.json's objects are keyed alphabetically: the reference's order is the run's.
    order = [p["name"] for p in phases_of(ref_summary)]
    phases = [p for p in order if p in c.get("phases", {})] + \
        [p for p in c.get("phases", {}) if p not in order]
    regions = regions_of(ref_summary)
    for p in phases:
        regions += [r for r in c["phases"][p] if r not in regions]
    parts = [h.paragraph(f"Compare folder {os.path.abspath(folder)}. Reference: {ref['name']}; "
                         f"cases: {', '.join(x['name'] for x in cases[1:])}."),
             h.heading("What changed")]
    parts.append(h.bullets([compare_headline(c, p, regions, ref["name"], x["name"])
                            for x in cases[1:] for p in phases or [None]], "headline"))
    joints, rest, word = load_groups(regions)
    parts.append(h.paragraph(
        f"Loads are sums of the regions' |F| (compare.json phases.<phase>.<region>.F_N): joints "
        f"{', '.join(joints) or '-'}; {word} {', '.join(rest) or '-'}. Shares from "
        "vertical_share_pct, contact from contact_vs_reference.", "source"))
    for p in phases:
        parts += [h.heading(f"Phase {p}, at its end"), phase_table(c, p, regions, cases)]
    parts += maxima_parts(c, phases, regions, cases)
    plotted = compare_runs([x["dir"] for x in cases], tmp, "pierce")
    parts += [h.heading("Figures")] + figures(plotted)
    return f"Quern comparison: {' vs '.join(x['name'] for x in cases)}", parts


def load_groups(regions):
    """(joints, rest, rest's name): the regions whose |F| may be added up without counting a
    contact twice (regions.own_regions), split into the joints and the arches or teeth."""
    own, note = own_regions(regions)
    joints = [r for r in own if is_joint(r)]
    rest = [r for r in own if not is_joint(r)]
    word = "arches" if note == "all regions" else note.split(",")[0].split(";")[0]
    return joints, rest, word


def group_sum(c, phase, regions, case):
    values = [as_float(dig(c, "phases", phase, r, case, "F_N")) for r in regions]
    values = [v for v in values if v is not None]
    return sum(values) if values else None


def compare_headline(c, phase, regions, ref, case):
    """E.g. "case against ref, at the end of phase: total joint load +26 % (401.0 → 505.0 N); ..."."""
    if phase is None:
        return f"{case}: no phase in common with {ref}."
    joints, rest, word = load_groups(regions)
    bits = []
    for label, group in (("total joint load", joints), (word, rest)):
        a, b = group_sum(c, phase, group, ref), group_sum(c, phase, group, case)
        if a is not None and b is not None:
            bits.append(f"{label} {h.rel_change(b, a)} ({a:.1f} → {b:.1f} N)")
    # The largest change of share, in percentage points.
    deltas = []
    for r in regions:
        a = as_float(dig(c, "phases", phase, r, ref, "vertical_share_pct"))
        b = as_float(dig(c, "phases", phase, r, case, "vertical_share_pct"))
        if a is not None and b is not None:
            deltas.append((abs(b - a), r, a, b))
    if deltas:
        _, r, a, b = max(deltas)
        bits.append(f"largest change of share {r} {h.pp(b - a)} ({h.pct(a)} → {h.pct(b)})")
    vs = dig(c, "contact_vs_reference", case, "phases", phase) or {}
    if vs.get("gains"):
        bits.append("gains contact on " + ", ".join(vs["gains"]))
    if vs.get("loses"):
        bits.append("loses contact on " + ", ".join(vs["loses"]))
    return f"{case} against {ref}, at the end of {phase}: " + "; ".join(bits) + "."


def phase_table(c, phase, regions, cases):
    ref = cases[0]["name"]
    headers = ["region", f"{ref} share", f"{ref} |F|"]
    for x in cases[1:]:
        headers += [f"{x['name']} share", "Δ share", f"{x['name']} |F|", "Δ |F|", "pierce shift"]
    rows = []
    for r in regions:
        rec = dig(c, "phases", phase, r)
        if not isinstance(rec, dict):
            continue
        a_share = as_float(dig(rec, ref, "vertical_share_pct"))
        a_force = as_float(dig(rec, ref, "F_N"))
        row = [r, h.pct(a_share), h.newtons(a_force)]
        for x in cases[1:]:
            b_share = as_float(dig(rec, x["name"], "vertical_share_pct"))
            b_force = as_float(dig(rec, x["name"], "F_N"))
            row += [h.pct(b_share),
                    h.pp(b_share - a_share) if None not in (a_share, b_share) else "-",
                    h.newtons(b_force), h.rel_change(b_force, a_force),
                    h.mm(as_float(dig(rec, "pierce_shift_mm", x["name"])))]
        rows.append(row)
    return h.table(headers, rows, f"compare.json phases.{phase} (vertical_share_pct, F_N as |F|, "
                                  "pierce_shift_mm); Δ against the reference")


def maxima_parts(c, phases, regions, cases):
    rows = []
    for p in phases:
        for x in cases:
            m = dig(c, "maxima", p, x["name"])
            if not isinstance(m, dict):
                continue
            rows.append([p, x["name"], peak_text(m.get("balancing_side_pct")),
                         peak_text(m.get("interference_pct"))] +
                        [peak_text(dig(m, "regions", r)) for r in regions])
    if not rows:
        return []
    return [h.heading("Largest values over each phase"),
            h.table(["phase", "case", "balancing side", "interference"] + regions, rows,
                    "compare.json maxima (each max_pct with the first t/T it is reached)")]


# ---- a sweep ---------------------------------------------------------------------------------

def sweep_report(folder, tmp):
    sweep = read_sweep(folder)
    cols, params = sweep["cols"], sweep["parameters"]
    parts = [h.paragraph(f"Sweep folder {os.path.abspath(folder)}: {sweep['cases']} cases over "
                         f"{', '.join(params)}.")]
    if sweep["missing"]:
        parts.append(h.paragraph("Cases without results: " + ", ".join(sweep["missing"]), "warning"))
    cases = list(dict.fromkeys(cols["case"]))
    regions = list(dict.fromkeys(cols["region"]))
    for phase in dict.fromkeys(cols["phase"]):
        rows = []
        for case in cases:
            sel = [i for i in range(len(cols["case"]))
                   if cols["case"][i] == case and cols["phase"][i] == phase]
            if not sel:
                continue
            row = [case] + [f"{cols[p][sel[0]]:g}" for p in params]
            for r in regions:
                hit = [i for i in sel if cols["region"][i] == r]
                row.append(h.pct(float(cols["vertical_share_pct"][hit[0]])) if hit else "-")
            rows.append(row)
        parts += [h.heading(f"Phase {phase}: vertical shares at its end"),
                  h.table(["case"] + params + regions, rows,
                          "sweep.csv (vertical_share_pct, one row per case, phase and region)")]
    plotted = plot_sweep(folder, tmp)
    parts += [h.heading("Figures")] + figures(plotted)
    return f"Quern sweep: {sweep['name']}", parts
