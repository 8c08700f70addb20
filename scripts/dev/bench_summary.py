#!/usr/bin/python3
"""Turns Google Benchmark JSON files into build/bench/results.json (flat, units in the names) and a table.

usage: bench_summary.py OUT_DIR BENCH.json [BENCH.json ...]
The medians of the repetitions are reported."""
import argparse
import glob
import json
import os
import platform
import sys

# benchmark name -> (figure name, unit the benchmark reports in)
FIGURES = {
    "BM_AbstractUpdate": ("abstract_update_3h_us", "us"),
    "BM_AbstractPlan": ("abstract_plan_2x1000_ms", "ms"),
    "BM_RangeBearingSolve": ("range_bearing_solve_us", "us"),
    "BM_RangeBearingUpdate8": ("range_bearing_update_8c4s_ms", "ms"),
    "BM_LikelihoodScan181": ("likelihood_scan181_us", "us"),
    "BM_ScanMatch181": ("scan_match_181_ms", "ms"),
    "BM_DaUpdate1cNoAlias": ("da_update_1c_no_alias_ms", "ms"),
    "BM_DaUpdate8c181": ("da_update_8c_181_ms", "ms"),
    "BM_GlobalHypothesesWillow005": ("global_hypotheses_willow005_s", "s"),
    "BM_GlobalHypothesesWillow005OneThread": ("global_hypotheses_willow005_1thread_s", "s"),
    "BM_GlobalSearchGridsWillow005": ("global_search_grids_willow005_ms", "ms"),
}
SCALE = {"s": 1e-3}  # benchmarks report ms; figures in s are divided


def rays_per_second(b):
    return b["items_per_second"] / 1e6 if "items_per_second" in b else None


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return "%s, %d cores" % (cpu, os.cpu_count())


def main(out_dir, files):
    results = {}
    for path in files:
        with open(path) as f:
            data = json.load(f)
        for b in data["benchmarks"]:
            if b.get("aggregate_name") != "median":
                continue
            base = b["run_name"].split("/")[0]
            args = b["run_name"].split("/")[1:]
            if base == "BM_UpdateScaling":
                n, wide, ml = args
                if ml == "1":
                    results["update_%sc_no_alias_ml_ms" % n] = round(b["real_time"], 3)
                else:
                    results["update_%sc_%s_ms" % (n, "wide" if wide == "1" else "no_alias")] = round(b["real_time"], 3)
                continue
            if base == "BM_UpdateScenes":
                size = int(args[0]) / 2.0
                kind = "scenes" if args[1] == "1" else "tight_scenes"  # wide components, or tight ones
                results["update_8c_%s_%gm_ms" % (kind, size)] = round(b["real_time"], 2)
                results["update_8c_%s_%gm_count" % (kind, size)] = int(b.get("scenes", 0))
                results["update_8c_%s_%gm_hypotheses" % (kind, size)] = int(b.get("hypotheses", 0))
                continue
            if base == "BM_PlanScaling":
                results["plan_%sp_%sobs_1t_ms" % tuple(args)] = round(b["real_time"], 1)
                continue
            if base == "BM_Plan3x50x4c":
                threads = b["run_name"].split("/")[1]  # 2 is config/da_bsp_planner.yaml's
                name = "plan_3x50_4c_p50_ms" if threads == "2" else "plan_3x50_4c_1thread_p50_ms"
                results[name] = round(b["real_time"], 2)
            elif base == "BM_PlanH2":
                results["plan_h2_5cand_4c_10obs_1thread_ms"] = round(b["real_time"], 1)
            elif base == "BM_PlanH2Map8c":
                name = "plan_h2_8cand_8c" if args[0] == "1" else "plan_h2_8cand_8c_exhaustive"  # branch and bound off
                results[name + "_p50_ms"] = round(b["real_time"], 1)
                results[name + "_updates"] = int(b.get("updates", 0))
            elif base == "BM_PlanMyopicMac32c":
                name = "plan_myopic_mac_32c" if args[0] == "1" else "plan_myopic_mac_32c_exhaustive"  # branch and bound off
                if len(args) > 1 and args[1] == "2":
                    name += "_2threads"  # config/da_bsp_planner.yaml's threads; wall time
                results[name + "_ms"] = round(b["real_time"], 1)
                results[name + "_updates"] = int(b.get("updates", 0))
            elif base == "BM_DaOverMlInterleaved":
                results["da_over_ml_cost_ratio_no_alias"] = round(b["ratio"], 3)
            elif base == "BM_KidnapRecovery":
                results["kidnap_recovery_scans"] = round(b["scans"], 2)
                results["kidnap_recovery_failed"] = int(b["failed"])
            elif base == "BM_Raycast":
                results["raycast_mrays_per_s"] = round(rays_per_second(b), 3)
            elif base in FIGURES:
                name, unit = FIGURES[base]
                results[name] = round(b["real_time"] * SCALE.get(unit, 1.0), 4)
    if "plan_h2_8cand_8c_p50_ms" in results and "plan_h2_8cand_8c_exhaustive_p50_ms" in results:
        results["plan_h2_branch_and_bound_time_ratio"] = round(
            results["plan_h2_8cand_8c_p50_ms"] / results["plan_h2_8cand_8c_exhaustive_p50_ms"], 3)
    if "plan_myopic_mac_32c_ms" in results and "plan_myopic_mac_32c_exhaustive_ms" in results:
        results["plan_myopic_branch_and_bound_time_ratio"] = round(
            results["plan_myopic_mac_32c_ms"] / results["plan_myopic_mac_32c_exhaustive_ms"], 3)
    if "update_8c_no_alias_ms" in results and "update_8c_no_alias_ml_ms" in results:
        # Of two benchmarks one after the other: carries the VM's drift (the interleaved one does not).
        results["da_over_ml_cost_ratio_no_alias_separate"] = round(
            results["update_8c_no_alias_ms"] / results["update_8c_no_alias_ml_ms"], 3)
    if "da_update_1c_no_alias_ms" in results and "scan_match_181_ms" in results:
        results["da_no_alias_over_scan_match_ratio"] = round(
            results["da_update_1c_no_alias_ms"] / results["scan_match_181_ms"], 3)
    node = os.path.join(out_dir, "node.json")  # from scripts/dev/bench_node.sh
    if os.path.exists(node):
        with open(node) as f:
            results.update(json.load(f))
        # The plain names are the 75 Hz run's.
        for k in ("p50", "p99"):
            results["node_update_%s_ms" % k] = results["node_update_75hz_%s_ms" % k]
        results["node_rss_willow005_mb"] = results["node_rss_willow005_75hz_mb"]
    for path in sorted(glob.glob(os.path.join(out_dir, "global_*.json"))):  # from scripts/dev/bench_global.sh
        with open(path) as f:
            results.update({k: round(v, 3) if isinstance(v, float) else v for k, v in json.load(f).items()})
    # The bench's own figures (docs/figures/bench.json, read by the docs' tables); results.json adds the
    # other commands' for one flat file.
    with open(os.path.join(out_dir, "bench.json"), "w") as f:
        json.dump(dict(results, machine=machine()), f, indent=2, sort_keys=True)
    calibration = os.path.join(out_dir, "..", "calib", "calibration.json")  # from scripts/dev/run_calibration.sh
    if os.path.exists(calibration):
        with open(calibration) as f:
            results.update({k: round(v, 4) for k, v in json.load(f).items()})
    active = os.path.join(out_dir, "..", "active_loc", "active_loc.json")  # from make active-localization
    if os.path.exists(active):
        with open(active) as f:
            results.update(json.load(f))
    realdata = os.path.join(out_dir, "..", "realdata", "realdata.json")  # from make realdata
    if os.path.exists(realdata):
        with open(realdata) as f:
            results.update(json.load(f))
    results["machine"] = machine()
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump(results, f, indent=2, sort_keys=True)
    print("%-34s %12s" % ("figure", "value"))
    for k in sorted(results):
        print("%-34s %12s" % (k, results[k]))
    print("wrote %s" % os.path.join(out_dir, "results.json"))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out_dir")
    parser.add_argument("files", nargs="*")
    args = parser.parse_args()
    main(args.out_dir, args.files)
