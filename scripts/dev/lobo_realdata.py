#!/usr/bin/python3
"""Leave one building out for a tracker constant swept over whole runs (docs/realdata.md, "How the
tracker's constants are chosen").

usage: lobo_realdata.py VALUE=DIR [VALUE=DIR ...] [--logs wean1,olin,...]
Each DIR holds one make realdata run's <log>.json (REALDATA_ARGS="--view-cell V" REALDATA_OUT=DIR
EVO_SKIP=1 bash scripts/dev/run_realdata.sh build/ws). Per log left out, the value chosen on the
others by the rule: fewest confidently wrong messages after 5 s, hijacks and confidently wrong global
localizations; then the fewest messages with the truth pruned on the map; then the most time
`localized` as a share of each log. Also what the rule chooses without its second step, and with the
truth dropped in its place. Prints a Markdown table and each value's figures per log."""
import argparse
import json
import os

LOGS = "wean1,olin,intel,csail,freiburg-101,orebro,seattle"


def figures(path):
    with open(path) as f:
        r = json.load(f)
    total = r["seconds_localized"] + r["seconds_ambiguous"] + r["seconds_lost"]
    return {"wrong": r["confident_wrong_after_settle"] + r["hijacks"] + r["global_confident_wrong"],
            "pruned": r["truth_pruned_after_settle"], "dropped": r["truth_dropped_after_settle"],
            "localized": r["seconds_localized"] / total if total else 0.0, "seconds": r["seconds_localized"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="VALUE=DIR")
    parser.add_argument("--logs", default=LOGS)
    args = parser.parse_args()
    logs = args.logs.split(",")
    runs = dict(a.split("=", 1) for a in args.runs)
    d = {(v, log): figures(os.path.join(p, log + ".json")) for v, p in runs.items() for log in logs}

    def choose(others, keys):
        # keys: the figures compared in order; "localized" counts up, the rest down
        return min(runs, key=lambda v: tuple((-1 if k == "localized" else 1) * sum(d[v, o][k] for o in others)
                                             for k in keys))

    for v in runs:
        print("%s: " % v + "; ".join("%s %d wrong, %d pruned, %d dropped, %.0f s" % (
            log, d[v, log]["wrong"], d[v, log]["pruned"], d[v, log]["dropped"], d[v, log]["seconds"]) for log in logs))
    print()
    print("| left out | chosen (wrong, pruned, localized) | left out there: wrong, pruned, localized [s] | without pruned | pruned -> dropped |")
    print("|---|---|---|---|---|")
    for left in logs:
        others = [o for o in logs if o != left]
        best = choose(others, ("wrong", "pruned", "localized"))
        f = d[best, left]
        print("| %s | %s | %d, %d, %.0f | %s | %s |" % (left, best, f["wrong"], f["pruned"], f["seconds"],
                                                       choose(others, ("wrong", "localized")),
                                                       choose(others, ("wrong", "dropped", "localized"))))


if __name__ == "__main__":
    main()
