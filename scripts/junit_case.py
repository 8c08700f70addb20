#!/usr/bin/python3
"""Writes one JUnit test case: junit_case.py OUT.xml NAME RETURN_CODE OUTPUT"""
import sys
from xml.sax.saxutils import escape

out, name, rc, text = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
failure = '<failure message="%s">%s</failure>' % (escape(name + " failed"), escape(text)) if rc else ""
with open(out, "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<testsuite name="%s" tests="1" failures="%d" errors="0">'
            '<testcase classname="%s" name="%s">%s</testcase></testsuite>\n'
            % (name, 1 if rc else 0, name, name, failure))
