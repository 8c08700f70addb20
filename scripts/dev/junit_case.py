#!/usr/bin/python3
"""Writes one JUnit test case: junit_case.py OUT.xml NAME RETURN_CODE OUTPUT"""
import argparse
import sys
from xml.sax.saxutils import escape

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("out", help="the XML file to write")
parser.add_argument("name", help="the test case's name")
parser.add_argument("rc", type=int, help="its return code: 0 passed, else failed")
parser.add_argument("text", help="its output")
args = parser.parse_args()
out, name, rc, text = args.out, args.name, args.rc, args.text
failure = '<failure message="%s">%s</failure>' % (escape(name + " failed"), escape(text)) if rc else ""
with open(out, "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<testsuite name="%s" tests="1" failures="%d" errors="0">'
            '<testcase classname="%s" name="%s">%s</testcase></testsuite>\n'
            % (name, 1 if rc else 0, name, name, failure))
