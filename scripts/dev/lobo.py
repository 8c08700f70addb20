#!/usr/bin/python3
"""Leave one building out: a swept constant chosen on the other buildings, reported on the one left out.

usage: lobo.py SWEEP.csv [SWEEP.csv ...] [--kind update|global|pooled] [--column effective_beams] [--configured 4]
               [--weight buildings|trials]
SWEEP.csv is calibrate --sweep-csv's (data, kind, effective_beams, unmapped_hit_share, trials, right, confident_wrong, ece,
brier, ece_floor, ece_floor_p95), one row per building, kind and value. Per building left out: the
value whose mean ECE over the other buildings is least (--weight buildings: each building once, so
that no one building chooses for the rest; --weight trials: weighted by their trials), the left-out building's ECE (with the
mean and 95th percentile of the ECE exactly calibrated claims would read there: sampling noise) and
confident-wrong count at that value, and at the configured one. Prints a Markdown table. --column is
the swept constant (a sweep of unmapped_hit_share is one calibrate run per value, their CSVs given
together; several columns, comma-separated, are chosen as one: --column effective_beams,unmapped_hit_share
--configured 4,0.01). Several runs of one value (seeds: --seed 1, 2, 3) count as their mean, for choosing and for
reporting: a seed changes the DA update's drawn priors, and a choice made per seed follows that noise."""
import argparse
import collections
import csv


NUMERIC = ("trials", "right", "confident_wrong", "ece", "brier", "ece_floor", "ece_floor_p95")


def mean(rows):
    """The mean of several runs' rows of one building, kind and value (trials and counts too)."""
    out = dict(rows[0])
    for key in NUMERIC:
        values = [float(r[key]) for r in rows if r.get(key) not in (None, "")]
        out[key] = sum(values) / len(values) if values else ""
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep", nargs="+")
    parser.add_argument("--kind", default="update", help="the trials the value is chosen on: update, global, "
                        "or pooled (both kinds of claim in one reliability diagram)")
    parser.add_argument("--column", default="effective_beams", help="the swept constant's column; several, "
                        "comma-separated, are chosen together")
    parser.add_argument("--configured", default="4", help="the shipped value (several: comma-separated), for comparison")
    parser.add_argument("--weight", choices=("buildings", "trials"), default="buildings",
                        help="how the other buildings' ECEs are averaged: each once, or by their trials")
    args = parser.parse_args()
    columns = args.column.split(",")
    configured = tuple(float(v) for v in args.configured.split(","))
    if len(configured) != len(columns):
        raise SystemExit("lobo.py: --configured needs one value per --column")
    show = lambda value: ", ".join("%g" % v for v in value)
    runs = collections.defaultdict(lambda: collections.defaultdict(list))  # building -> value -> rows
    for path in args.sweep:
        with open(path) as f:
            for r in csv.DictReader(f):
                if r["kind"] == args.kind:
                    runs[r["data"]][tuple(float(r[c]) for c in columns)].append(r)
    rows = {b: {v: mean(rs) for v, rs in by_value.items()} for b, by_value in runs.items()}
    seeds = sorted({len(rs) for by_value in runs.values() for rs in by_value.values()})
    if len(seeds) > 1:
        raise SystemExit("lobo.py: every building and value needs the same number of runs (have %s)" % seeds)
    print("%d run(s) per value, their mean; the other buildings weighted by %s" % (seeds[0], args.weight))
    buildings = sorted(rows)
    values = sorted(set.intersection(*(set(v) for v in rows.values())))
    if len(buildings) < 2 or not values:
        raise SystemExit("lobo.py: need at least two buildings swept over the same values")

    def pooled(names, value):
        weight = {b: float(rows[b][value]["trials"]) if args.weight == "trials" else 1.0 for b in names}
        return sum(float(rows[b][value]["ece"]) * weight[b] for b in names) / sum(weight.values())

    def ece(row):
        return "%.3f (floor %.3f, p95 %.3f)" % (float(row["ece"]), float(row.get("ece_floor") or "nan"),
                                                float(row.get("ece_floor_p95") or "nan"))

    def count(row):
        return "%g" % round(float(row["confident_wrong"]), 1)

    print("| left out | chosen on the others (their ECE) | left out's ECE there | confident wrong there | at the shipped %s: ECE, confident wrong |"
          % show(configured))
    print("|---|---|---|---|---|")
    for b in buildings:
        others = [o for o in buildings if o != b]
        best = min(values, key=lambda v: pooled(others, v))
        at = rows[b][best]
        shipped = rows[b].get(configured)
        print("| %s | %s (%.3f) | %s | %s | %s |" % (
            b, show(best), pooled(others, best), ece(at), count(at),
            "%s, %s" % (ece(shipped), count(shipped)) if shipped else "not swept"))


if __name__ == "__main__":
    main()
