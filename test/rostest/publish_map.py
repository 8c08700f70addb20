#!/usr/bin/python3
"""A stand-in for map_server in the rostests (there is none on this machine): reads a map_server YAML
and its PGM and publishes the grid latched on `map`, as map_server does (trinary mode)."""
import argparse
import os
import sys

import rospy
import yaml
from nav_msgs.msg import OccupancyGrid


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 0
    while len(tokens) < 4:  # magic, width, height, max
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        tokens.append(data[pos:end])
        pos = end
    if tokens[0] != b"P5" or int(tokens[3]) != 255:
        raise ValueError("%s: not an 8-bit binary PGM" % path)
    width, height = int(tokens[1]), int(tokens[2])
    return width, height, data[pos + 1:pos + 1 + width * height]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("map_yaml", help="a map_server YAML")
    args = ap.parse_args(rospy.myargv(argv)[1:])
    with open(args.map_yaml) as f:
        meta = yaml.safe_load(f)
    width, height, pixels = read_pgm(os.path.join(os.path.dirname(args.map_yaml), meta["image"]))
    rospy.init_node("publish_map")
    grid = OccupancyGrid()
    grid.header.frame_id = "map"
    grid.header.stamp = rospy.Time.now()
    grid.info.resolution = meta["resolution"]
    grid.info.width, grid.info.height = width, height
    grid.info.origin.position.x, grid.info.origin.position.y = meta["origin"][0], meta["origin"][1]
    grid.info.origin.orientation.w = 1.0
    occupied, free, negate = meta.get("occupied_thresh", 0.65), meta.get("free_thresh", 0.196), meta.get("negate", 0)
    data = []
    for row in range(height - 1, -1, -1):  # the image's first row is the map's top
        for col in range(width):
            v = pixels[row * width + col]
            p = v / 255.0 if negate else (255 - v) / 255.0
            data.append(100 if p > occupied else 0 if p < free else -1)
    grid.data = data
    pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
    pub.publish(grid)
    rospy.spin()


if __name__ == "__main__":
    sys.exit(main(sys.argv))
