#!/usr/bin/env python3
"""Checks a tool's --format json / --format table output against its CSV (tests/apps/cli_tests.cmake).

    check_format.py [--array] [--keys K,...] [--null K,...] [--ignore K,...] json EXE ARGS...
    check_format.py [--ignore K,...] table EXE ARGS...
    check_format.py readme README.md EXE

json and table run `EXE ARGS --format csv` and `EXE ARGS --format FORMAT` as two separate runs
and compare what the two writers printed, parsed here with Python's csv and json modules (no ftk
code): the same columns in the same order, and cell for cell the same value. json: one object
(with --array: an array of objects, one per CSV row), keys the CSV header, an empty cell null, a
number a JSON number equal to the cell's double, any other cell the same string; --keys must be
among the keys, --null must be null. table: a single row as `name  value` lines, several rows as
columns under a header; every column starts at the same character in every line, an empty cell
shows as "-". --ignore names columns whose values may differ between runs (time_s), checked for
their kind only. readme: every line of the column tables in `EXE --help` appears in README.md
verbatim, so the two cannot drift apart.
"""
import argparse
import csv
import io
import json
import math
import subprocess
import sys

failures = []


def fail(message):
    failures.append(message)


def run(exe, args):
    p = subprocess.run([exe] + args, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("%s %s: exit code %d\n%s" % (exe, " ".join(args), p.returncode, p.stderr))
    return p.stdout


def is_number(cell):
    try:
        return math.isfinite(float(cell))
    except ValueError:
        return False


def check_json(text, header, rows, opts):
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        sys.exit("not JSON: %s\n%s" % (e, text))
    if opts.array:
        if not isinstance(doc, list):
            sys.exit("expected a JSON array, got %s" % type(doc).__name__)
        objects = doc
    else:
        if not isinstance(doc, dict):
            sys.exit("expected a JSON object, got %s" % type(doc).__name__)
        objects = [doc]
    if len(objects) != len(rows):
        fail("%d objects for %d CSV rows" % (len(objects), len(rows)))
    for r, (obj, row) in enumerate(zip(objects, rows)):
        if list(obj.keys()) != header:
            fail("object %d: keys %s, expected the CSV header %s" % (r + 1, list(obj), header))
            continue
        for name, cell in zip(header, row):
            value = obj[name]
            if cell == "":
                if value is not None:
                    fail("object %d: %s = %r, expected null (empty CSV cell)" % (r + 1, name, value))
            elif is_number(cell):
                if isinstance(value, bool) or not isinstance(value, (int, float)):
                    fail("object %d: %s = %r, expected the number %s" % (r + 1, name, value, cell))
                elif name not in opts.ignore and float(value) != float(cell):
                    fail("object %d: %s = %r, the CSV has %s" % (r + 1, name, value, cell))
            elif value != cell:
                fail("object %d: %s = %r, the CSV has the string %r" % (r + 1, name, value, cell))
        for name in opts.keys:
            if name not in obj:
                fail("object %d: no key %s" % (r + 1, name))
        for name in opts.null:
            if name in obj and obj[name] is not None:
                fail("object %d: %s = %r, expected null" % (r + 1, name, obj[name]))


def column_starts(line):
    """The offsets where a cell begins: after two or more blanks, or at 0."""
    starts = [0]
    i = 0
    while True:
        i = line.find("  ", i)
        if i < 0:
            return starts
        while i < len(line) and line[i] == " ":
            i += 1
        starts.append(i)


def check_table(text, header, rows, opts):
    lines = text.split("\n")
    if lines[-1] != "":
        fail("the table does not end with a newline")
    lines = lines[:-1]
    shown = lambda cell: "-" if cell == "" else cell
    if len(rows) == 1:
        expected = [[name, shown(cell)] for name, cell in zip(header, rows[0])]
    else:
        expected = [header] + [[shown(cell) for cell in row] for row in rows]
    if len(lines) != len(expected):
        fail("%d table lines, expected %d" % (len(lines), len(expected)))
        return
    starts = column_starts(lines[0])
    for k, (line, cells) in enumerate(zip(lines, expected)):
        if line != line.rstrip():
            fail("line %d has trailing blanks: %r" % (k + 1, line))
        got = line.split()
        if len(got) != len(cells):
            fail("line %d: %d cells, expected %d: %r" % (k + 1, len(got), len(cells), line))
            continue
        for c, (g, want) in enumerate(zip(got, cells)):
            is_value = c == 1 if len(rows) == 1 else k > 0
            column = cells[0] if len(rows) == 1 else header[c]
            if is_value and column in opts.ignore:
                continue
            if g != want:
                fail("line %d, cell %d: %r, the CSV has %r" % (k + 1, c + 1, g, want))
        if column_starts(line) != starts:
            fail("line %d is not aligned with line 1: cells at %s, not %s\n%s\n%s"
                 % (k + 1, column_starts(line), starts, lines[0], line))


def help_columns(text):
    """The lines of the column tables in --help: from each 'Columns' title to a blank line."""
    out, inside = [], False
    for line in text.split("\n"):
        if line.startswith("Columns"):
            inside = True
        elif inside and not line.strip():
            inside = False
        if inside:
            out.append(line)
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--array", action="store_true")
    parser.add_argument("--keys", default="")
    parser.add_argument("--null", default="")
    parser.add_argument("--ignore", default="")
    parser.add_argument("format", choices=["json", "table", "readme"])
    parser.add_argument("rest", nargs=argparse.REMAINDER)
    opts = parser.parse_args()
    for name in ("keys", "null", "ignore"):
        setattr(opts, name, [k for k in getattr(opts, name).split(",") if k])

    if opts.format == "readme":
        readme_path, exe = opts.rest
        with open(readme_path, encoding="utf-8") as f:
            readme = f.read().split("\n")
        lines = help_columns(run(exe, ["--help"]))
        if len(lines) < 5:
            fail("no column table in %s --help" % exe)
        for line in lines:
            if line not in readme:
                fail("%s is not in %s:\n%s" % (exe, readme_path, line))
    else:
        exe, args = opts.rest[0], opts.rest[1:]
        table = list(csv.reader(io.StringIO(run(exe, args + ["--format", "csv"]))))
        if len(table) < 2:
            sys.exit("the CSV run printed no row")
        header, rows = table[0], table[1:]
        text = run(exe, args + ["--format", opts.format])
        (check_json if opts.format == "json" else check_table)(text, header, rows, opts)
        if not failures:
            print("%s: %d row(s) of %d columns agree with the CSV" % (opts.format, len(rows),
                                                                      len(header)))
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()
