#!/usr/bin/python3
"""Leave one building out: a swept constant chosen on the other buildings, reported on the one left out.

usage: lobo.py SWEEP.csv [SWEEP.csv ...] [--kind update|global|pooled] [--column effective_beams] [--configured 4]
SWEEP.csv is calibrate --sweep-csv's (data, kind, effective_beams, unmapped_hit_share, trials, right, confident_wrong, ece,
brier, ece_floor, ece_floor_p95), one row per building, kind and value. Per building left out: the
value whose trial-weighted ECE over the other buildings is least, the left-out building's ECE (with the
mean and 95th percentile of the ECE exactly calibrated claims would read there: sampling noise) and
confident-wrong count at that value, and at the configured one. Prints a Markdown table. --column is
the swept constant (a sweep of unmapped_hit_share is one calibrate run per value, their CSVs given
together)."""
import argparse
import collections
import csv


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep", nargs="+")
    parser.add_argument("--kind", default="update", help="the trials the value is chosen on: update, global, "
                        "or pooled (both kinds of claim in one reliability diagram)")
    parser.add_argument("--column", default="effective_beams", help="the swept constant's column")
    parser.add_argument("--configured", type=float, default=4.0, help="the shipped value, for comparison")
    args = parser.parse_args()
    rows = collections.defaultdict(dict)  # building -> value -> row
    for path in args.sweep:
        with open(path) as f:
            for r in csv.DictReader(f):
                if r["kind"] == args.kind:
                    rows[r["data"]][float(r[args.column])] = r
    buildings = sorted(rows)
    values = sorted(set.intersection(*(set(v) for v in rows.values())))
    if len(buildings) < 2 or not values:
        raise SystemExit("lobo.py: need at least two buildings swept over the same values")

    def pooled(names, value):
        n = sum(int(rows[b][value]["trials"]) for b in names)
        return sum(float(rows[b][value]["ece"]) * int(rows[b][value]["trials"]) for b in names) / n

    def ece(row):
        return "%.3f (floor %.3f, p95 %.3f)" % (float(row["ece"]), float(row.get("ece_floor") or "nan"),
                                                float(row.get("ece_floor_p95") or "nan"))

    print("| left out | chosen on the others (their ECE) | left out's ECE there | confident wrong there | at the shipped %g: ECE, confident wrong |"
          % args.configured)
    print("|---|---|---|---|---|")
    for b in buildings:
        others = [o for o in buildings if o != b]
        best = min(values, key=lambda v: pooled(others, v))
        at = rows[b][best]
        shipped = rows[b].get(args.configured)
        print("| %s | %g (%.3f) | %s | %s | %s |" % (
            b, best, pooled(others, best), ece(at), at["confident_wrong"],
            "%s, %s" % (ece(shipped), shipped["confident_wrong"]) if shipped else "not swept"))


if __name__ == "__main__":
    main()
