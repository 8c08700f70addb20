#!/usr/bin/python3
"""Fills the figure tables of the docs from the JSON the measuring commands write, so that a figure
cannot go stale: every block

    <!-- figures: docs/figures/NAME.md.in (generated: edit the template, then run scripts/dev/render_figures.py) -->
    ...
    <!-- /figures -->

in README.md and docs/*.md is replaced by its template rendered from docs/figures/<source>.json. A
placeholder {{ EXPR | FORMAT }} is a Python expression over the sources (bench, calibration, realdata,
active_loc: each the JSON of its command; test: the figures the unit tests record, scripts/dev/
test_figures.py; keys as attributes or items) and the helpers below, formatted by FORMAT (format()
spec; none: str()).

usage: render_figures.py [--check] [--take SOURCE FILE]... [--source SOURCE FILE]...
  --take SOURCE FILE    keep FILE as docs/figures/SOURCE.json first (make bench, calibration, realdata
                        and active-localization do, after they measured)
  --source SOURCE FILE  read SOURCE from FILE instead, keeping nothing (with --check: do the docs say
                        what this test run measured?)
  --check               render in memory; exit 1 naming each block that differs (make test)
"""
import argparse
import fnmatch
import json
import os
import re
import shutil
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
FIGURES = os.path.join(ROOT, "docs", "figures")
SOURCES = ("bench", "calibration", "realdata", "active_loc", "test")
BLOCK = re.compile(r"(<!-- figures: (\S+)[^\n]*-->\n)(.*?)(<!-- /figures -->)", re.S)
PLACEHOLDER = re.compile(r"\{\{(.+?)\}\}")


class Source(dict):
    """A command's JSON: keys as items or attributes; a missing key names the source and the key."""

    def __init__(self, name, values):
        super().__init__(values)
        self.name = name

    def __getitem__(self, key):
        if key not in self:
            raise KeyError("%s.json has no %r (rerun its command)" % (self.name, key))
        return dict.__getitem__(self, key)

    __getattr__ = __getitem__

    def matching(self, pattern, over=None):
        """The values of pattern.format(name) for each name of `over`, or of the keys matching the glob."""
        if over is not None:
            return [self[pattern.format(name)] for name in over]
        keys = sorted(k for k in self if fnmatch.fnmatchcase(k, pattern))
        if not keys:
            raise KeyError("%s.json has no key like %r" % (self.name, pattern))
        return [dict.__getitem__(self, k) for k in keys]


# The real logs of make realdata and make bench's global localizations, and the CARMEN buildings among them.
REAL = ("wean1", "olin", "intel", "csail", "freiburg-101", "orebro", "seattle")
CARMEN = ("intel", "csail", "freiburg-101", "orebro", "seattle")


def total(source, pattern, over=None):
    """The sum over the keys of `pattern` (Source.matching)."""
    return sum(source.matching(pattern, over))


def span(source, pattern, fmt="", over=None):
    """'lowest-highest' over the keys of `pattern`, each formatted by fmt; one value when they agree."""
    values = source.matching(pattern, over)
    lo, hi = format(min(values), fmt), format(max(values), fmt)
    return lo if lo == hi else "%s-%s" % (lo, hi)


def against(source, pattern, bound, over, unit=""):
    """Whether every name's value of `pattern` is at most `bound`: 'met (span)', or 'not met (span; over
    it: each name over it with its value)', so that a verdict in a doc follows its figures."""
    values = dict(zip(over, source.matching(pattern, over)))
    spread = "%.2f-%.2f%s" % (min(values.values()), max(values.values()), unit)
    over_bound = ["%s %.3f%s" % (name, v, unit) for name, v in values.items() if v > bound]
    return "met (%s)" % spread if not over_bound else "not met (%s; over it: %s)" % (spread, ", ".join(over_bound))


def load_sources(paths):
    sources = {}
    for name in SOURCES:
        path = paths.get(name, os.path.join(FIGURES, name + ".json"))
        with open(path) as f:
            sources[name] = Source(name, json.load(f))
    return sources


def render_template(path, sources):
    env = dict(sources, total=total, span=span, against=against, REAL=REAL, CARMEN=CARMEN, round=round, min=min, max=max, abs=abs, int=int)
    with open(os.path.join(ROOT, path)) as f:
        text = f.read()

    def one(m):
        expr, _, fmt = m.group(1).partition("|")
        try:
            value = eval(expr, {"__builtins__": {}}, env)  # the package's own templates, not input
        except Exception as e:  # noqa: BLE001 - named with the template and the placeholder
            raise SystemExit("render_figures: %s: {{%s}}: %s" % (path, m.group(1), e))
        return format(value, fmt.strip()) if fmt.strip() else str(value)

    return PLACEHOLDER.sub(one, text)


def documents():
    docs = [os.path.join(ROOT, "README.md")]
    docs += sorted(os.path.join(ROOT, "docs", f) for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md"))
    return docs


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--take", nargs=2, action="append", default=[], metavar=("SOURCE", "FILE"))
    parser.add_argument("--source", nargs=2, action="append", default=[], metavar=("SOURCE", "FILE"))
    args = parser.parse_args()
    for name, path in args.take + args.source:
        if name not in SOURCES:
            raise SystemExit("render_figures: %s: not one of %s" % (name, ", ".join(SOURCES)))
    for name, path in args.take:
        shutil.copyfile(path, os.path.join(FIGURES, name + ".json"))
    sources = load_sources(dict(args.source))
    stale, blocks = [], 0
    for doc in documents():
        with open(doc) as f:
            text = f.read()

        def fill(m):
            return m.group(1) + render_template(m.group(2), sources) + m.group(4)

        rendered = BLOCK.sub(fill, text)
        blocks += len(BLOCK.findall(text))
        if rendered == text:
            continue
        rel = os.path.relpath(doc, ROOT)
        if args.check:
            stale.append(rel)
        else:
            with open(doc, "w") as f:
                f.write(rendered)
            print("render_figures: rewrote %s" % rel)
    if stale:
        given = " and ".join("%s from %s" % tuple(kv) for kv in args.source)
        print("render_figures: the figures in %s differ from their rendering from docs/figures/*.json%s: run "
              "scripts/dev/render_figures.py%s (and edit the template, docs/figures/*.md.in, not the table)"
              % (", ".join(stale), " with " + given if given else "",
                 "".join(" --take %s %s" % tuple(kv) for kv in args.source)), file=sys.stderr)
        return 1
    print("render_figures: %d blocks from docs/figures/*.json%s" % (blocks, " up to date" if args.check else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
