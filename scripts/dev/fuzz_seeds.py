#!/usr/bin/python3
"""Seeds for the fuzz targets (fuzz/), from the test bags and the config files: the input layouts
the targets read (fuzz/targets/*.cpp). Usage: python3 fuzz_seeds.py REPO OUT_DIR"""
import argparse
import glob
import math
import os
import struct
import sys

import rosbag
import yaml


def write(out, target, name, data):
    d = os.path.join(out, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def main(root, out):
    bags = sorted(glob.glob(os.path.join(root, "test", "bags", "*.bag")))
    real = os.path.join(root, "..", "shared", "data", "recordings", "macfirst_floor_take_2.bag")
    if os.path.exists(real):
        bags.append(real)
    for path in bags:
        stem = os.path.splitext(os.path.basename(path))[0]
        with rosbag.Bag(path) as bag:
            scans = [m for _, m, _ in bag.read_messages(topics=["/scan", "scan"])]
            odoms = [m for _, m, _ in bag.read_messages(topics=["/odom", "odom"])]
        for k, s in enumerate(scans[:: max(1, len(scans) // 4)][:4]):
            head = struct.pack("<B5d", k % 2, s.angle_min, s.angle_max, s.angle_increment, s.range_min, s.range_max)
            write(out, "scan", "%s_%d" % (stem, k), head + struct.pack("<%df" % len(s.ranges), *s.ranges))
        for k in range(0, max(0, len(odoms) - 4), max(1, len(odoms) // 4))[:4]:
            data = b""
            for a, b in zip(odoms[k:k + 4], odoms[k + 1:k + 5]):
                q = b.pose.pose.orientation
                yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
                c = b.pose.covariance
                cov = [c[0], c[1], c[5], c[6], c[7], c[11], c[30], c[31], c[35]]
                dt = (b.header.stamp - a.header.stamp).to_sec()
                data += struct.pack("<13d", b.pose.pose.position.x, b.pose.pose.position.y, yaw, *cov, dt)
            write(out, "odometry", "%s_%d" % (stem, k), data)
        # The bag's own stamps in the order they came (a clock tick before each), raw fields.
        with rosbag.Bag(path) as bag:
            kinds = {"/odom": 1, "odom": 1, "/scan": 2, "scan": 2}
            events = [(kinds[topic], m.header.stamp) for topic, m, _ in bag.read_messages(topics=list(kinds))][:12]
        data = struct.pack("<B", 0)
        for kind, stamp in events:
            for k, t in ((0, stamp), (kind, stamp)):
                data += struct.pack("<BBIBI", k, 255, t.secs, 255, t.nsecs)
        write(out, "stamps", stem, data)
    for path in sorted(glob.glob(os.path.join(root, "config", "*start*.yaml"))):
        stem = os.path.splitext(os.path.basename(path))[0]
        with open(path) as f:
            text = f.read()
        write(out, "belief_file", stem, text.encode())
        for k, c in enumerate((yaml.safe_load(text) or {}).get("initial_components", [])[:2]):
            sxy, syaw = c.get("sigma_xy", 0.3), c.get("sigma_yaw", 0.1)
            cov = [sxy * sxy, 0, 0, 0, sxy * sxy, 0, 0, 0, syaw * syaw]
            write(out, "initialpose", "%s_%d" % (stem, k), struct.pack("<12d", c["x"], c["y"], c.get("yaw", 0.0), *cov))
    for path in sorted(glob.glob(os.path.join(root, "config", "worlds", "*.yaml"))):
        with open(path, "rb") as f:
            write(out, "world_file", os.path.basename(path), f.read())
    for path in sorted(glob.glob(os.path.join(root, "config", "worlds", "maps", "*.yaml")))[:3]:
        with open(path, "rb") as f:
            write(out, "map_file", "yaml_" + os.path.basename(path), b"\x01" + f.read())
    # The numbers at the ends of what a map YAML may say (refused naming the field, or taken).
    for k, (origin, resolution) in enumerate([("[1e300, 0, 0]", "0.05"), ("[-1e6, 1e6, 0]", "0.05"), ("[0, 0, .nan]", "0.05"),
                                              ("[0, 0, 0]", "1e-12"), ("[0, 0, 0]", "0.001"), ("[0, 0, 0]", "1e300"),
                                              ("[0, 0, 0]", "-0.05")]):
        text = "image: maps/two_rooms.pgm\nresolution: %s\norigin: %s\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
        write(out, "map_file", "yaml_extreme_%d" % k, b"\x01" + (text % (resolution, origin)).encode())
    with open(os.path.join(root, "config", "worlds", "maps", "two_rooms.pgm"), "rb") as f:
        write(out, "map_file", "pgm_two_rooms", b"\x00" + f.read())
    for path in sorted(glob.glob(os.path.join(root, "config", "*primitives*.yaml"))):
        with open(path, "rb") as f:
            write(out, "primitives_file", os.path.basename(path), f.read())
    # Parameters: a byte (odd: with a start belief), then (name index, kind, pick, 8 raw bytes) per
    # parameter set (fuzz_parameters.cpp); the empty input is the shipped defaults.
    for k in range(8):
        write(out, "parameters", "kind_%d" % k, b"\x01" + b"".join(struct.pack("<BBBd", 7 * n + k, k, n, 1e300 if n % 2 else -1.0)
                                                         for n in range(6)))
    for k, text in enumerate(["", "samples 4\n", "p fwd_2\np turn_left\nsamples 2\n", "goal 3.0 1.8 map\np fwd_1\n",
                              "goal 12.0 6.0\nsamples 8\np fwd_2\np fwd_2\n"]):
        write(out, "plan_request", "request_%d" % k, text.encode())


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("repo")
    parser.add_argument("out_dir")
    args = parser.parse_args()
    main(args.repo, args.out_dir)
