#!/usr/bin/python3
"""The results page of a boulder campaign (docs/campaign.md, "The results page").

Usage: scripts/study_report.py DIR --study STUDY.xml -o PAGE [--convergence DIR2]

Reads what `surge campaign` wrote in DIR (results.csv, breaking.csv, each run's
case/out/floating.csv) and the study file, and writes PAGE (Markdown, a name ending in .md):
the breaking point per scale, the displacement table and figure (one panel per boulder, both
scales as displacement / S, as the founding paper's Figs. 3-10), the physical expectations
of the study checked one by one with their figures, and the cost per case. The figure goes
to PAGE's folder, under a folder named after the page (docs/study.md:
docs/study/displacement.png). Everything but the section "Cost" is a function of those
inputs alone, so a campaign rerun from a clean folder writes the same page but for its
timings. DIR2: a campaign of the same study at a finer dp (the convergence subset).
Exit code 2 on bad input (one line naming the file and what was expected).
"""

import argparse
import csv
import math
import os
import tempfile
import xml.etree.ElementTree as ElementTree

import matplotlib
matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

from plot_common import InputError, read_table, run_main  # noqa: E402

PROGRAM = "study_report.py"
STOPPED_SPEED = 1e-3      # m/s, surge post floating's still-moving threshold
FROUDE_TOLERANCE = 0.25   # displacement / S at scale S against scale 1 (issue 18)
XB_TOLERANCE = 0.02       # X_b / S against scale 1
CONVERGENCE_TOLERANCE = 0.20  # displacement at the finer dp against this one's


def parse_arguments():
    parser = argparse.ArgumentParser(
        prog=PROGRAM, description="Write the results page of a `surge campaign` folder.",
        epilog="See docs/campaign.md. Exit code 2 on bad input.")
    parser.add_argument("dir", metavar="DIR", help="the campaign folder (results.csv, breaking.csv)")
    parser.add_argument("--study", required=True, metavar="STUDY.xml", help="the study file of DIR")
    parser.add_argument("--convergence", metavar="DIR2",
                        help="a campaign of the same boulders at a finer dp, compared case by case")
    parser.add_argument("-o", "--output", required=True, metavar="PAGE", help="the page to write (Markdown, ending in .md)")
    return parser.parse_args()


# --- inputs -------------------------------------------------------------------------------

def read_study(path):
    try:
        root = ElementTree.parse(path).getroot()
    except (OSError, ElementTree.ParseError) as error:
        raise InputError(f"{path}: cannot read the study ({error})") from None
    if root.tag != "study":
        raise InputError(f"{path}: the root element must be <study>")
    study = {"name": root.get("name", ""), "boulders": {}, "dp": None, "basecase": "",
             "positions": [], "scales": [], "breaking_tmax": None, "boulder_tmax": None,
             "convergence": None, "ratios": True, "similar": False}
    for e in root:
        try:
            read_element(study, e, path)
        except (TypeError, ValueError, AttributeError):
            raise InputError(f"{path}: <{e.tag}>: an attribute is missing or not a number "
                             "(`surge campaign` checks the study file: run it first)") from None
    if study["dp"] is None:
        study["dp"] = base_case_dp(study["basecase"])
    return study


def read_element(study, e, path):
    """One element of the study file into study (what the page needs of it)."""
    if e.tag == "boulder":
        study["boulders"][e.get("name")] = {k: float(e.get(k)) for k in
                                            ("length", "width", "height", "density", "kfric")}
    elif e.tag == "basecase":
        study["basecase"] = os.path.join(os.path.dirname(os.path.abspath(path)), e.get("file", ""))
    elif e.tag == "dp":
        study["dp"] = float(e.get("value"))
    elif e.tag == "positions":
        study["positions"] = [float(v) for v in (e.get("ratios") or e.get("offsets")).split()]
        study["ratios"] = e.get("ratios") is not None
        study["similar"] = e.get("place") == "similar"
    elif e.tag == "scales":
        study["scales"] = [float(v) for v in e.get("values").split()]
    elif e.tag == "convergence":
        study["convergence"] = {k: e.get(k, "") for k in ("basecase", "boulders", "positions", "scales", "dp")}
        base = os.path.join(os.path.dirname(os.path.abspath(path)), study["convergence"]["basecase"])
        study["convergence"]["dp"] = float(e.get("dp") or base_case_dp(base))
    elif e.tag == "run":
        for key in ("breaking_tmax", "boulder_tmax"):
            if e.get(key):
                study[key] = float(e.get(key))


def base_case_dp(path):
    """dp of a DualSPHysics case file (casedef/geometry/definition dp)."""
    try:
        definition = ElementTree.parse(path).getroot().find("casedef/geometry/definition")
        return float(definition.get("dp"))
    except (OSError, ElementTree.ParseError, AttributeError, TypeError, ValueError):
        raise InputError(f"{path}: no casedef/geometry/definition dp (the study's base case)") from None


def read_results(folder):
    path = os.path.join(folder, "results.csv")
    if not os.path.exists(path):
        raise InputError(f"{path}: missing (run `surge campaign` first)")
    table = read_table(path)
    if not table.rows:
        return []  # the campaign's tables before its first case is done: the header alone
    columns = {"boulder": table.strings("boulder"), "scale": table.numbers("scale"),
               "ratio": table.numbers("xb0_over_xb"), "xb0": table.numbers("xb0 [m]"),
               "d": table.numbers("displacement [m]"), "dS": table.numbers("displacement_over_S [m]"),
               "mode": table.strings("mode"), "wall": table.numbers("wall_time [s]"),
               "final_speed": table.numbers("final_speed [m/s]"),
               "moving": table.strings("still_moving"), "run": table.strings("run")}
    rows = [dict(zip(columns, values)) for values in zip(*columns.values())]
    for row in rows:
        row["moving"] = row["moving"] == "yes"
        row["twin_of"] = twin_source(row)
        row["ratio"] = round(row["ratio"], 6)
        row["key"] = position_key(row, path)
    return rows


def position_key(row, path):
    """The study position of a row, from its run's folder name (B111_r0.95: the ratio 0.95,
    B111_o0.1: the offset 0.1 m): the same at every scale and in the convergence campaign,
    which X_B0/X_b is not with offsets."""
    tail = row["run"].rsplit("_", 1)[-1]
    try:
        return round(float(tail[1:]), 9)
    except ValueError:
        raise InputError(f"{path}: run '{row['run']}' does not end in _r<ratio> or _o<offset>") from None


POSITIONS = {"ratios": True}  # set from the study by main()


def where(key):
    return f"X_B0/X_b = {key:g}" if POSITIONS["ratios"] else f"X_B0 = X_b {key:+g} m × S"


def twin_source(row):
    """The boulder whose run a row copies (2-D width twins), else None."""
    name = row["run"].split("/")[-1].rsplit("_", 1)[0]
    return None if name == row["boulder"] else name


def moved_before_wave(folder, rows, breaking, study):
    """Each run's largest distance of the boulder's centre from its start before the wave can
    have reached it (t < t_b - 0.5 sqrt(S): the crest is then ~0.4 m before X_b and the
    solitary wave's front, eta > 5 % of H some 0.18 m ahead of it, still short of the
    positions studied), from the case's floating.csv; None where there is none. A width
    twin's row shares its original's run, read once."""
    read = {}
    for row in rows:
        row["early"] = None
        b = breaking.get(row["scale"])
        path = os.path.join(folder, row["run"], "case", "out", "floating.csv")
        if b is None or not os.path.exists(path):
            continue
        if path not in read:
            read[path] = early_motion(path, b["tb"] - 0.5 * math.sqrt(row["scale"]))
        row["early"], row["early_t"] = read[path]
        row["dp"] = study["dp"] * row["scale"]


def early_motion(path, limit):
    """The largest distance of the body's centre from its start before time limit, and when."""
    with open(path, newline="") as f:
        start, early, at = None, 0.0, 0.0
        for line, r in enumerate(csv.DictReader(f), start=2):
            try:
                t, x, z = (float(r[c]) for c in ("time [s]", "cx [m]", "cz [m]"))
            except (KeyError, TypeError, ValueError):
                raise InputError(f"{path}:{line}: expected numbers in columns 'time [s]', 'cx [m]' "
                                 "and 'cz [m]' (a floating.csv of `surge run`)") from None
            if t >= limit:
                break
            start = start or (x, z)
            d = math.hypot(x - start[0], z - start[1])
            if d > early:
                early, at = d, t
    return early, at


def read_breaking(folder):
    path = os.path.join(folder, "breaking.csv")
    if not os.path.exists(path):
        raise InputError(f"{path}: missing (run `surge campaign` first)")
    table = read_table(path)
    if not table.rows:
        return {}
    return {s: {"xb": x, "tb": t, "wall": w} for s, x, t, w in
            zip(table.numbers("scale"), table.numbers("xb [m]"), table.numbers("tb [s]"),
                table.numbers("wall_time [s]"))}


# --- formatting ---------------------------------------------------------------------------

def mm(metres):
    return f"{metres * 1000:.1f}"


def pct(value):
    return f"{value * 100:+.1f} %"


def scale_label(scale):
    return f"{scale:g}"


def verdict(holds):
    """True, False, or ("so far", bool): the verdict on the cases done of a part not finished."""
    if isinstance(holds, tuple):
        return ("**holds so far**" if holds[1] else "**does not hold**") + " (not every case done)"
    return "**holds**" if holds else "**does not hold**"


def find(rows, boulder, scale, key):
    for row in rows:
        if row["boulder"] == boulder and row["scale"] == scale and abs(row["key"] - key) < 1e-9:
            return row
    return None


# --- the physical expectations, one function each: (holds or None when not measurable, lines)

def check_stopped(rows):
    moving = [r for r in rows if r["moving"]]
    lines = [f"- {r['boulder']} at {where(r['key'])}, scale {scale_label(r['scale'])}: still "
             f"moving at the end ({r['final_speed'] * 1000:.2f} mm/s): its displacement is not final"
             for r in moving]
    if not rows:
        return None, ["- no boulder case done yet"]
    lines.insert(0, f"- {len(rows) - len(moving)} of {len(rows)} boulders had stopped "
                 f"(speed < {STOPPED_SPEED * 1000:g} mm/s at the last output)")
    return not moving, lines


def check_still_before_wave(rows):
    measured = [r for r in rows if r.get("early") is not None]
    if not measured:
        return None, ["- no floating.csv of a run found"]
    moved = [r for r in measured if r["early"] > 0.5 * r["dp"]]
    lines = [f"- {len(measured) - len(moved)} of {len(measured)} boulders moved less than 0.5 dp before the "
             "wave reached them (t < t_b − 0.5 √S)"]
    lines += [f"- {r['boulder']} at {where(r['key'])}, scale {scale_label(r['scale'])}: moved "
              f"{mm(r['early'] / r['scale'])} mm / S by t / √S = {r['early_t'] / math.sqrt(r['scale']):.2f} s, in "
              "still water: its displacement is not the wave's alone" for r in moved]
    return not moved, lines


def check_heavier_moves_less(rows, light="B111", heavy="B211"):
    pairs = []
    for r in rows:
        if r["boulder"] == heavy:
            other = find(rows, light, r["scale"], r["key"])
            if other:
                pairs.append((r["scale"], r["key"], abs(other["dS"]), abs(r["dS"])))
    if not pairs:
        return None, [f"- no position with both {light} and {heavy} done yet"]
    # Neither moved: nothing to compare (not counted).
    counted = [(s, x, a, b) for s, x, a, b in pairs if a > 0 or b > 0]
    lines = [f"- scale {scale_label(s)}, {where(x)}: {light} {mm(a)} mm, {heavy} {mm(b)} mm"
             + ("  (neither moved: not counted)" if a == 0 and b == 0 else "" if b < a else "  ← not less")
             for s, x, a, b in sorted(pairs)]
    held = sum(b < a for _, _, a, b in counted)
    lines.insert(0, f"- {heavy} moved less than {light} at {held} of {len(counted)} positions "
                 "(distances |displacement| / S compared within each scale)")
    return (held == len(counted)) if counted else None, lines


def check_decrease_past_breaking(rows, at, past, boulders=("B111", "B112")):
    """|displacement| / S at the position past X_b below the one at X_b."""
    if at is None or past is None:
        return None, ["- the study has no position at X_b and past it"]
    lines, results = [], []
    scales = sorted({r["scale"] for r in rows})
    for b in boulders:
        for s in scales:
            r0, r1 = find(rows, b, s, at), find(rows, b, s, past)
            if not (r0 and r1):
                continue
            a, c = abs(r0["dS"]), abs(r1["dS"])
            if a > 0 or c > 0:
                results.append(c < a)
            lines.append(f"- {b}, scale {scale_label(s)}: {mm(a)} mm at {where(at)}, {mm(c)} mm at {where(past)} "
                         "(|displacement| / S)"
                         + ("  (neither moved: not counted)" if a == 0 and c == 0 else "" if c < a else "  ← does not decrease"))
    if not lines:
        return None, [f"- no boulder with both {where(at)} and {where(past)} done yet"]
    return (all(results) if results else None), lines


def check_froude(rows):
    lines, results = [], []
    for r in sorted(rows, key=lambda r: (r["boulder"], r["key"], r["scale"])):
        if r["scale"] == 1:
            continue
        base = find(rows, r["boulder"], 1.0, r["key"])
        if not base:
            continue
        sliding = r["mode"] == "sliding" and base["mode"] == "sliding"
        if base["dS"] != 0:
            error = (r["dS"] - base["dS"]) / abs(base["dS"])
            text = pct(error)
        else:
            error, text = math.inf, "scale 1 did not move"
        counted = sliding and math.isfinite(error)
        if counted:
            results.append(abs(error) <= FROUDE_TOLERANCE)
        note = "" if counted else f"  (not counted: {base['mode']} / {r['mode']})"
        if counted and not results[-1]:
            note = "  ← outside 25 %"
        lines.append(f"- {r['boulder']} at {where(r['key'])}, scale {scale_label(r['scale'])}: "
                     f"{mm(r['dS'])} mm against {mm(base['dS'])} mm at scale 1, {text}{note}")
    if not lines:
        return None, ["- no position done at scale 1 and at another scale yet"]
    held = sum(results)
    lines.insert(0, f"- {held} of {len(results)} pairs that slide at both scales within "
                 f"{FROUDE_TOLERANCE * 100:.0f} % (displacement / S)")
    return (held == len(results)) if results else None, lines


def check_breaking_similarity(breaking):
    if 1.0 not in breaking or len(breaking) < 2:
        return None, ["- X_b is not known at scale 1 and at another scale yet"]
    lines, results = [], []
    for s, b in sorted(breaking.items()):
        if s == 1.0:
            continue
        error = (b["xb"] / s - breaking[1.0]["xb"]) / breaking[1.0]["xb"]
        results.append(abs(error) <= XB_TOLERANCE)
        lines.append(f"- scale {scale_label(s)}: X_b / S = {b['xb'] / s:.4f} m against "
                     f"{breaking[1.0]['xb']:.4f} m, {pct(error)}")
    return all(results), lines


def check_convergence(rows, fine_rows, done, expected):
    """Case by case over fine_rows (the runs, width twins left out); done and expected: the
    cases of the subset done and planned, twins counted. With some not done yet the verdict
    is that of those done ("so far")."""
    lines, results = [f"- {done} of {expected} cases of the subset done"], []
    for f in sorted(fine_rows, key=lambda r: (r["boulder"], r["scale"], r["key"])):
        c = find(rows, f["boulder"], f["scale"], f["key"])
        if not c:
            continue
        if f["d"] != 0:
            error = (c["d"] - f["d"]) / abs(f["d"])
            results.append(abs(error) <= CONVERGENCE_TOLERANCE)
            text = pct(error) + ("" if results[-1] else "  ← outside 20 %")
        else:
            text = "the finer run did not move"
        lines.append(f"- {f['boulder']} at {where(f['key'])}, scale {scale_label(f['scale'])}: "
                     f"{mm(c['d'])} mm here, {mm(f['d'])} mm at the finer dp: {text}")
    if not results:
        return None, lines + ["- no case done in both campaigns yet"]
    return (all(results) if done == expected else ("so far", all(results))), lines


# --- the figure ---------------------------------------------------------------------------

def figure(rows, study, path):
    boulders = list(study["boulders"]) or sorted({r["boulder"] for r in rows})
    scales = sorted({r["scale"] for r in rows})
    columns = 2 if len(boulders) > 1 else 1
    lines = math.ceil(len(boulders) / columns)
    fig, axes = plt.subplots(lines, columns, figsize=(5 * columns, 3.6 * lines), squeeze=False,
                             sharex=True)
    markers, colours = ["o", "s", "^", "D"], ["tab:blue", "tab:red", "tab:green", "tab:purple"]
    for k, boulder in enumerate(boulders):
        ax = axes[k // columns][k % columns]
        for j, s in enumerate(scales):
            points = sorted((r["ratio"], r["dS"] * 1000, r["moving"]) for r in rows
                            if r["boulder"] == boulder and r["scale"] == s)
            if not points:
                continue
            ax.plot([p[0] for p in points], [p[1] for p in points], color=colours[j % 4],
                    marker=markers[j % 4], label=f"scale {scale_label(s)}")
            moving = [p for p in points if p[2]]
            if moving:  # hollow ring: still moving at the end, not a final displacement
                ax.plot([p[0] for p in moving], [p[1] for p in moving], linestyle="none",
                        marker="o", markersize=13, markerfacecolor="none", color="black")
        if not any(r["boulder"] == boulder for r in rows):
            ax.text(0.5, 0.5, "no case done yet", transform=ax.transAxes, ha="center", va="center",
                    color="grey")
        ax.set_title(boulder)
        ratios = [r["ratio"] for r in rows] + list(study["positions"] if study["ratios"] else [])
        if ratios:
            span = max(ratios) - min(ratios) or 0.1
            ax.set_xlim(min(ratios) - 0.1 * span, max(ratios) + 0.1 * span)
        values = [r["dS"] * 1000 for r in rows if r["boulder"] == boulder]
        ax.set_ylim(min([0.0] + values) * 1.1, max([1.0] + values) * 1.1)  # from zero: no magnified gaps
        ax.axvline(1.0, color="grey", linewidth=0.8, linestyle=":")
        ax.grid(True, alpha=0.3)
        ax.set_ylabel("displacement / S [mm]")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize="small")
    for ax in axes[-1]:
        ax.set_xlabel("X_B0 / X_b [-]")
    for k in range(len(boulders), lines * columns):
        axes[k // columns][k % columns].set_visible(False)
    fig.tight_layout()
    fig.savefig(path, format="png", dpi=120, metadata={"Software": None})
    plt.close(fig)


# --- the page -----------------------------------------------------------------------------

def expected_cases(study):
    return len(study["boulders"]) * len(study["positions"]) * len(study["scales"])


def page(study, study_path, out_path, rows, breaking, fine_rows, fine_breaking, figure_link):
    here = os.path.dirname(os.path.abspath(out_path))
    study_rel = os.path.relpath(os.path.abspath(study_path), here)
    base_rel = os.path.relpath(study["basecase"], here)
    dp = f"{study['dp'] * 1000:g} mm"
    p = [f"# Results of the study `{study['name']}`", "",
         f"Written by `surge campaign {os.path.basename(study_path)}` from the campaign's results.csv "
         f"and breaking.csv ([`{study_rel}`]({study_rel}); docs/campaign.md): rerunning the campaign "
         "writes this page again. Do not edit it by hand.", "",
         f"- base case [`{os.path.basename(base_rel)}`]({base_rel}), dp {dp} at scale 1 (× S at scale S)",
         f"- boulders {', '.join(study['boulders'])}; "
         + ("X_B0/X_b = " if study["ratios"] else "X_B0 − X_b = ")
         + ", ".join(f"{x:g}" for x in study["positions"]) + ("" if study["ratios"] else " m × S")
         + "; scales " + ", ".join(scale_label(s) for s in study["scales"]),
         f"- {len(rows)} of {expected_cases(study)} boulder cases done"
         + ("" if len(rows) == expected_cases(study) else ": the tables below hold those done"), ""]
    if study["convergence"]:
        c = study["convergence"]
        p.insert(len(p) - 1, f"- convergence subset: {', '.join(c['boulders'].split())} at X_B0/X_b = "
                 f"{', '.join(c['positions'].split())}, scale {', '.join(c['scales'].split())}, on "
                 f"`{os.path.basename(c['basecase'])}` at dp {c['dp'] * 1000:g} mm")
    if study["similar"]:
        p.insert(len(p) - 1, "- placed similarly (`place=\"similar\"`): at scale S the boulders sit at S times their "
                 "scale-1 position, so their X_B0/X_b' differs from the position in the tables by the ratio of "
                 "X_b'/S to X_b (results.csv has it as placed)")
    twins = sorted({(r["boulder"], r["twin_of"]) for r in rows if r["twin_of"]})
    for b, t in twins:
        p.append(f"- {b} differs from {t} only in its width: in 2-D (per metre of width) it is the "
                 f"same case, so its rows are {t}'s runs (not run again).")
    if twins:
        p.append("")

    p += ["## Breaking point", "", "| scale | X_b [m] | X_b / S [m] | t_b [s] | t_b / √S [s] |",
          "|---|---|---|---|---|"]
    for s, b in sorted(breaking.items()):
        p.append(f"| {scale_label(s)} | {b['xb']:.4f} | {b['xb'] / s:.4f} | {b['tb']:.3f} | "
                 f"{b['tb'] / math.sqrt(s):.3f} |")
    p.append("")

    p += ["## Displacement", "",
          f"![displacement / S against X_B0 / X_b, one panel per boulder]({figure_link})", "",
          "Shoreward displacement of the boulder's centre from its start to the end of the run, "
          "divided by the scale S (Froude similarity: lengths scale with S). A ring marks a "
          "boulder still moving at the end.", ""]
    scales = sorted({r["scale"] for r in rows})
    head = "| boulder | " + ("X_B0/X_b" if study["ratios"] else "X_B0 − X_b [m × S]") + " | " + " | ".join(
        f"scale {scale_label(s)}: displacement / S [mm], mode" for s in scales) + " |"
    p += [head, "|---|---|" + "---|" * len(scales)]
    for b in study["boulders"]:
        for x in sorted({r["key"] for r in rows if r["boulder"] == b}):
            cells = []
            for s in scales:
                r = find(rows, b, s, x)
                early = r and r.get("early") is not None and r["early"] > 0.5 * r["dp"]
                cells.append("–" if not r else f"{mm(r['dS'])}, {r['mode']}"
                             + (", moving" if r["moving"] else "") + (", moved before the wave" if early else ""))
            p.append(f"| {b} | {x:g} | " + " | ".join(cells) + " |")
    p.append("")

    runs = [r for r in rows if not r["twin_of"]]  # a width twin's rows repeat its original's
    at, past = (1.0, 1.05) if study["ratios"] else (0.0, max(study["positions"]))
    if at not in study["positions"] or past not in study["positions"]:
        at = past = None
    checks = [
        ("Every boulder has stopped at the displacement reported (one still moving is flagged)",
         check_stopped(runs)),
        ("No boulder moved before the wave reached it", check_still_before_wave(runs)),
        ("B211 (twice B111's mass and friction area, the same frontal area) moves less than B111",
         check_heavier_moves_less(runs)),
        ("Past X_b (" + (f"{where(at)} → {past:g}" if at is not None else "X_b and past it") + ") "
         "B111 and B112 move less", check_decrease_past_breaking(runs, at, past)),
        ("Froude similarity: displacement / S within 25 % of scale 1 for the boulders that slide",
         check_froude(runs)),
        ("X_b / S within 2 % of scale 1", check_breaking_similarity(breaking)),
    ]
    fine_runs = [r for r in fine_rows or [] if not r["twin_of"]]
    fine_breaking = fine_breaking or {}
    if fine_rows is not None:
        c = study["convergence"]
        expected = (len(c["boulders"].split()) * len(c["positions"].split()) * len(c["scales"].split())
                    if c else len(fine_rows))
        checks.append(("Convergence: the finer dp within 20 %",
                       check_convergence(runs, fine_runs, len(fine_rows), expected)))
    elif study["convergence"]:
        checks.append(("Convergence: the finer dp within 20 %",
                       (None, ["- the convergence campaign (DIR/convergence) has no case done yet"])))
    p += ["## Physical expectations", ""]
    if twins:
        p += ["Counted over the runs: a width twin's rows, copies of its original's, are left out.", ""]
    for title, (holds, lines) in checks:
        p.append(f"### {title}: " + ("not measurable yet" if holds is None else verdict(holds)))
        p += [""] + lines + [""]
    if fine_breaking:
        p.append("Breaking point of the finer campaign: " + ", ".join(
            f"scale {scale_label(s)} X_b = {b['xb']:.4f} m" for s, b in sorted(fine_breaking.items())))
        p.append("")

    def wall_times(breaking, runs, prefix):
        """The table of a campaign's run wall times; prefix: its folder in DIR."""
        t = ["| case | wall time [s] |", "|---|---|"]
        t += [f"| {prefix}scale_{scale_label(s)}/breaking | {b['wall']:.0f} |" for s, b in sorted(breaking.items())]
        t += [f"| {prefix}{r['run']} | {r['wall']:.0f} |"
              for r in sorted(runs, key=lambda r: (r["scale"], r["boulder"], r["key"]))]
        return t + [""]

    def hours(breaking, runs):
        return (sum(r["wall"] for r in runs) + sum(b["wall"] for b in breaking.values())) / 3600

    p += ["## Cost", "", "Timings: the only part of this page that a rerun does not reproduce.", "",
          f"- {len(breaking)} breaking cases and {len(runs)} boulder runs, {hours(breaking, runs):.2f} h of "
          "run wall time in all (the threads of each run as the campaign gave them)", ""]
    p += wall_times(breaking, runs, "")
    if fine_breaking or fine_runs:
        p += [f"The convergence campaign: {len(fine_breaking)} breaking case(s) and {len(fine_runs)} boulder "
              f"runs, {hours(fine_breaking, fine_runs):.2f} h of run wall time.", ""]
        p += wall_times(fine_breaking, fine_runs, "convergence/")
    return "\n".join(p)


def main():
    args = parse_arguments()
    if not args.output.endswith(".md"):
        raise InputError(f"-o {args.output}: expected a Markdown page ending in .md")
    study = read_study(args.study)
    POSITIONS["ratios"] = study["ratios"]
    rows, breaking = read_results(args.dir), read_breaking(args.dir)
    moved_before_wave(args.dir, rows, breaking, study)
    fine_rows = fine_breaking = None
    if args.convergence:
        fine_rows, fine_breaking = read_results(args.convergence), read_breaking(args.convergence)
    stem = os.path.splitext(os.path.basename(args.output))[0]
    figures = os.path.join(os.path.dirname(os.path.abspath(args.output)), stem)
    os.makedirs(figures, exist_ok=True)
    text = page(study, args.study, args.output, rows, breaking, fine_rows, fine_breaking,
                f"{stem}/displacement.png")
    # Each file to a temporary name beside it, then renamed over the old one: a reader never
    # sees half a figure or half a page, and two runs at once do not share a temporary file.
    with tempfile.NamedTemporaryFile(dir=figures, suffix=".png", delete=False) as tmp:
        figure(rows, study, tmp)
    os.replace(tmp.name, os.path.join(figures, "displacement.png"))
    folder = os.path.dirname(os.path.abspath(args.output))
    with tempfile.NamedTemporaryFile("w", dir=folder, suffix=".md", delete=False, encoding="utf-8") as tmp:
        tmp.write(text)
    os.replace(tmp.name, args.output)
    print(f"wrote {args.output} and {os.path.join(figures, 'displacement.png')}")


if __name__ == "__main__":
    run_main(main, PROGRAM)
