#!/usr/bin/env python3
"""Markdown tables from a `fictel sweep peers` output folder (docs/held_contact.md, README).

    scripts/peer_table.py runs/sweep-peers [--reference local-model] [--margin 0.1]

For each scenario folder holding a sweep.csv: one row per method (stable runs, bounces during
holds, worst peak contact force after the first impact, worst felt-force error in held contact,
worst delayed tracking RMS, worst force tracking RMS (felt against K_H·h_e as the link delays it,
over the whole run), largest device force), the stable share per delay, and the cells a peer wins
against the reference method: stable where the reference is not, or, both stable, better by more
than the margin on tracking, force tracking or the felt-force error.
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict

CELL = ("k_h", "delay_s", "feedback_hz", "loss")
# metric, label, lower is better; only the contact task has holds.
# (A lower peak force is not a win by itself: a peer that presses less than the operator asks
# has a low peak too; the peak is in the main table and in the stability verdict.)
WIN_METRICS = [
    ("tracking_rms_m", "tracking", 1e3),
    ("force_tracking_rel", "force tracking", 100.0),
    ("steady_force_error_rel", "felt error", 100.0),
]


def number(row, key):
    try:
        v = float(row[key])
    except (KeyError, ValueError):
        return math.nan
    return v


def worst(rows, key, scale=1.0):
    vals = [number(r, key) for r in rows]
    vals = [v for v in vals if math.isfinite(v)]
    return max(vals) * scale if vals else math.nan


def fmt(v, digits=1):
    return "–" if not math.isfinite(v) else f"{v:.{digits}f}"


def read(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("method")]
    return rows


def table(scenario, rows, reference, margin):
    out = []
    methods = list(dict.fromkeys(r["method"] for r in rows))
    contact = any(number(r, "holds") > 0 for r in rows)
    out.append(f"**{scenario}** ({len(rows) // max(1, len(methods))} runs per method)\n")
    out.append("| method | stable | bounces in holds | peak after impact [N] | felt vs K_H·h_e, "
               "worst stable [%] | tracking RMS delayed, worst stable [mm] | force tracking RMS, "
               "worst stable [N (% of K_H·h_e)] | max device force [N] |")
    out.append("|---|---|---|---|---|---|---|---|")
    for m in methods:
        mine = [r for r in rows if r["method"] == m]
        stable = [r for r in mine if r["stable"] == "1"]
        bounces = sum(int(number(r, "bounces_during_hold") or 0) for r in mine
                      if math.isfinite(number(r, "bounces_during_hold")))
        out.append(
            f"| {m} | {len(stable)}/{len(mine)} | {bounces} | "
            f"{fmt(worst(mine, 'max_contact_force_after_impact_n'))} | "
            f"{fmt(worst(stable, 'steady_force_error_rel', 100.0), 0) if contact else '–'} | "
            f"{fmt(worst(stable, 'tracking_rms_m', 1e3))} | "
            f"{fmt(worst(stable, 'force_tracking_rms_n'), 2)} "
            f"({fmt(worst(stable, 'force_tracking_rel', 100.0), 0)}) | "
            f"{fmt(worst(mine, 'max_device_force_n'), 2)} |")
    delays = sorted({float(r["delay_s"]) for r in rows})
    out.append("")
    out.append("Stable runs per one-way delay (" + " / ".join(f"{d:g}" for d in delays) + " s): " +
               "; ".join(
                   m + " " + "/".join(
                       str(sum(1 for r in rows if r["method"] == m and float(r["delay_s"]) == d
                               and r["stable"] == "1")) for d in delays) for m in methods) + ".")
    out.append("")
    # Cells a peer wins against the reference.
    by_cell = defaultdict(dict)
    for r in rows:
        by_cell[tuple(r[k] for k in CELL)][r["method"]] = r
    wins = defaultdict(lambda: defaultdict(list))
    for cell, entries in by_cell.items():
        ref = entries.get(reference)
        if ref is None:
            continue
        for m, r in entries.items():
            if m == reference or r["stable"] != "1":
                continue
            if ref["stable"] != "1":
                wins[m]["stable where the reference is not"].append(cell)
                continue
            for key, label, _ in WIN_METRICS:
                if key == "steady_force_error_rel" and not contact:
                    continue
                a, b = number(r, key), number(ref, key)
                if math.isfinite(a) and math.isfinite(b) and a < (1.0 - margin) * b:
                    wins[m][label].append(cell)
    out.append(f"Cells a peer wins against {reference} (of {len(by_cell)}; better by more than "
               f"{margin:.0%} where both are stable):\n")
    out.append("| peer | wins | where (K_H, delay s, feedback Hz, loss) |")
    out.append("|---|---|---|")
    for m in methods:
        if m == reference:
            continue
        if not wins[m]:
            out.append(f"| {m} | none | |")
            continue
        parts, where = [], []
        for label, cells in wins[m].items():
            parts.append(f"{len(cells)} on {label}")
            where.append(label + ": " + ", ".join("(" + ", ".join(c) + ")" for c in cells[:6]) +
                         (" …" if len(cells) > 6 else ""))
        out.append(f"| {m} | {'; '.join(parts)} | {'; '.join(where)} |")
    out.append("")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--reference", default="local-model")
    ap.add_argument("--margin", type=float, default=0.1)
    a = ap.parse_args()
    found = False
    for scenario in sorted(os.listdir(a.folder)):
        path = os.path.join(a.folder, scenario, "sweep.csv")
        if os.path.isfile(path):
            found = True
            print(table(scenario, read(path), a.reference, a.margin))
    if not found:
        sys.exit(f"no <scenario>/sweep.csv under {a.folder}")


if __name__ == "__main__":
    main()
