"""ftk-report: one self-contained HTML page of what ftk finds for an arm.

    ftk-report --dh arm.csv -o arm.html              # measure the arm at its configuration
    ftk-report --dh arm.csv --design -o design.html  # ... and design from it
    ftk-report --analyze-csv row.csv [--dh arm.csv] -o arm.html   # ftk_analyze's output
    ftk-report --design-csv designs.csv [--dh arm.csv] -o designs.html  # ftk_design's output

The page carries everything inline (SVG figures, no script, no external file): the summary
table (size, ranges in rad, degrees and % of the circle, manifolds, conditioning), the DH
table, the figures of :mod:`ftk.plot` (coverage rings, the manifolds projected onto two joints,
the arm), the command that produced it, the ftk version and the date (UTC; SOURCE_DATE_EPOCH
fixes it). It is written atomically: a failed run leaves no page, and an old page stays whole.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import html
import io
import math
import os
import pathlib
import re
import shlex
import sys
import tempfile
import textwrap
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_USAGE = 2
EXIT_INPUT = 3
EXIT_OUTPUT = 4
EXIT_INTERRUPTED = 5
EXIT_NOT_REDUNDANT = 6

EXIT_CODES = """\
exit codes:
  0  success: the page was written
  1  internal error (a bug), or matplotlib is not installed
  2  usage error: unknown option, no input or two, --design with a CSV input, bad --q
     (count, number), --task, --joints, or -o naming an input file
  3  input error: a robot file (DH CSV, URDF) or a CSV of ftk_analyze/ftk_design is
     missing, unreadable or malformed (file:line: error: ...), or does not fit the robot
  4  output error: the page cannot be written (-o is a directory, its directory is missing
     or not writable; checked before any work starts)
  5  interrupted (Ctrl-C): nothing was written
  6  --design: the task is not redundant for the arm (n <= m), nothing to design; the page
     of the arm is written, saying so
"""

# Above this many samples the manifold figure's points are drawn as an embedded image inside
# its SVG (one <image>, not one <path> per point), which keeps the page small.
RASTER_SAMPLES = 4000


class UsageError(Exception):
    pass


class InputError(Exception):
    pass


class OutputError(Exception):
    pass


# ----------------------------------------------------------------------------- numbers


def _finite(x) -> bool:
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def _num(x, fmt: str = ".4g") -> str:
    """A figure as text; None or non-finite (not computed) is an empty cell."""
    if not _finite(x):
        return ""
    s = format(int(x), fmt) if fmt.endswith("d") else format(float(x), fmt)
    return "0" if re.fullmatch(r"-0(\.0*)?(e[+-]?0+)?", s) else s


def _cell(x, fmt: str = ".4g", tag: str = "td") -> str:
    """A numeric cell; data-value holds the full double (repr) so a reader can recompute."""
    if not _finite(x):
        return f"<{tag} class='num'></{tag}>"
    return f"<{tag} class='num' data-value='{float(x)!r}'>{html.escape(_num(x, fmt))}</{tag}>"


def _text_cell(s, tag: str = "td") -> str:
    return f"<{tag}>{html.escape('' if s is None else str(s))}</{tag}>"


def _table(table_id: str, caption: str, header: Sequence[str],
           rows: Iterable[Sequence[str]]) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "\n".join("<tr>" + "".join(r) + "</tr>" for r in rows)
    return (f"<div class='scroll'><table id='{table_id}'><caption>{html.escape(caption)}"
            f"</caption>\n<thead><tr>{head}</tr></thead>\n<tbody>\n{body}\n</tbody></table>"
            "</div>\n")


def _kv_table(table_id: str, caption: str, items: Sequence[Tuple[str, str]]) -> str:
    """A two-column table: the quantity (with its unit) and its value cell."""
    rows = [[_text_cell(k, "th"), v] for k, v in items]
    return _table(table_id, caption, ["quantity [unit]", "value"], rows)


# ----------------------------------------------------------------------------- figures


def _svg(fig, name: str, caption: str) -> str:
    """The figure as inline SVG inside <figure id='fig-NAME'>. The SVG's ids (clip paths,
    markers, glyphs, the gids ftk.plot sets) are prefixed with NAME so that several figures
    on one page never share an id."""
    import matplotlib

    buf = io.StringIO()
    with matplotlib.rc_context({"svg.hashsalt": "ftk-report", "svg.fonttype": "path"}):
        fig.savefig(buf, format="svg", metadata={"Date": None})
    text = buf.getvalue()
    text = text[text.index("<svg"):]
    p = f"{name}-"
    text = re.sub(r'\bid="([^"]+)"', lambda m: f'id="{p}{m.group(1)}"', text)
    text = re.sub(r'((?:xlink:)?href)="#([^"]+)"', lambda m: f'{m.group(1)}="#{p}{m.group(2)}"',
                  text)
    text = re.sub(r"url\(#([^)]+)\)", lambda m: f"url(#{p}{m.group(1)})", text)
    text = text.replace("<svg ", f"<svg class='figure' role='img' "
                                 f"aria-label='{html.escape(caption, quote=True)}' ", 1)
    return (f"<figure id='fig-{name}'>\n{text}\n"
            f"<figcaption>{html.escape(caption)}</figcaption></figure>\n")


def _ranges_figure(ranges: Sequence[Optional[float]], title: str):
    """A bar per joint: its range as % of the circle (for the CSV inputs, which carry the
    ranges but not the arcs)."""
    from matplotlib.figure import Figure

    from .plot import COVERED

    n = len(ranges)
    fig = Figure(figsize=(max(3.5, 0.6 * n + 1.5), 3.0), layout="constrained")
    ax = fig.add_subplot()
    pct = [100 * r / (2 * math.pi) if _finite(r) else 0.0 for r in ranges]
    bars = ax.bar(range(1, n + 1), pct, color=COVERED)
    for k, b in enumerate(bars):
        b.set_gid(f"bar-{k}")
    ax.set_xticks(range(1, n + 1))
    ax.set_xlabel("joint")
    ax.set_ylabel("range [% of the circle]")
    ax.set_ylim(0, 105)
    ax.set_title(title, fontsize=10)
    return fig


def _rasterize_if_large(fig, samples: int):
    if samples > RASTER_SAMPLES:
        for ax in fig.axes:
            for c in ax.collections:
                c.set_rasterized(True)
    return fig


# ----------------------------------------------------------------------------- sections


def _dh_table(robot, table_id: str, caption: str) -> str:
    deg = math.degrees
    rows = []
    for i in range(robot.dof):
        lo, hi = robot.lower[i], robot.upper[i]
        rows.append([
            _text_cell(i + 1),
            _cell(deg(robot.alpha[i]), ".12g"),
            _cell(robot.a[i], ".12g"),
            _cell(robot.d[i], ".12g"),
            _cell(deg(robot.configuration[i]), ".12g"),
            _cell(deg(robot.offset[i]), ".12g"),
            _cell(deg(lo) if math.isfinite(lo) else None, ".12g"),
            _cell(deg(hi) if math.isfinite(hi) else None, ".12g"),
        ])
    header = ["joint", "alpha [deg]", "a [m]", "d [m]", "theta [deg]", "offset [deg]",
              "min [deg]", "max [deg]"]
    note = (f"{caption} ({robot.convention} DH; task: {robot.task or 'not given'}; "
            "empty min/max: unlimited)")
    return _table(table_id, note, header, rows)


def _summary_items(r, prefix: str = "") -> List[Tuple[str, str]]:
    """The measure's figures as (quantity [unit], cell) pairs (empty: not computed)."""
    pct = (lambda x: 100 * x if _finite(x) else None)
    p = r.tool[:3, 3]
    return [
        ("task", _text_cell(r.task)),
        ("joints n", _cell(r.dof, "d")),
        ("redundancy n - m", _cell(r.redundancy, "d")),
        ("size [rad]", _cell(r.size, ".6g")),
        ("optimal size [rad]", _cell(r.optimal_size, ".6g")),
        ("size / optimal [%]", _cell(pct(r.fraction), ".4g")),
        ("joint limits applied", _text_cell("on" if r.limits else "off")),
        ("self-motion manifolds", _cell(r.manifolds, "d")),
        ("singular points on them", _cell(r.singular_points, "d")),
        ("smallest condition number [-]", _cell(r.min_cond, ".4g")),
        ("share with cond below threshold [%]", _cell(pct(r.frac_cond_below), ".4g")),
        ("locked-joint size [rad]", _cell(r.size_locked, ".6g")),
        ("eq. 7 size [rad]", _cell(r.size_eq7, ".6g")),
        ("measure complete", _text_cell("yes" if r.complete else "no: the size is a lower bound")),
        ("tool x, y, z [m]", _text_cell(", ".join(_num(v, ".6g") for v in p))),
        ("smallest singular value of J [-]",
         _cell(float(r.sigma[-1]) if len(r.sigma) else None, ".4g")),
    ]


def _joints_table(r, table_id: str, caption: str) -> str:
    rows = []
    for i in range(r.dof):
        rng = r.ranges[i]
        arcs = "; ".join(f"[{_num(math.degrees(lo), '.1f')}, {_num(math.degrees(hi), '.1f')}]"
                         for lo, hi in r.arcs[i])
        rows.append([
            _text_cell(i + 1),
            _cell(math.degrees(math.remainder(r.q[i], 2 * math.pi)), ".6g"),
            _cell(rng, ".6g"),
            _cell(math.degrees(rng), ".5g"),
            _cell(100 * rng / (2 * math.pi), ".4g"),
            _text_cell(arcs),
        ])
    header = ["joint", "theta [deg]", "range [rad]", "range [deg]", "range [% of circle]",
              "covered arcs [deg]"]
    return _table(table_id, caption, header, rows)


def _manifold_joints(r, joints: Optional[Tuple[int, int]]) -> Optional[Tuple[int, int]]:
    """The pair to project onto: --joints, else the two joints of largest range (ties: the
    lower index first); None for a one-joint arm."""
    if r.dof < 2:
        return None
    if joints:
        return joints
    order = sorted(range(r.dof), key=lambda i: (-r.ranges[i], i))
    return tuple(sorted(order[:2]))


def _measured_section(robot, trace, name: str, title: str, joints, design=None) -> str:
    """Summary, joints table, DH table and the three figures of one measured robot (and, for
    a design, the convergence of its run)."""
    from . import plot

    r = trace.report
    parts = [f"<section id='{name}'><h2>{html.escape(title)}</h2>\n"]
    parts.append(_kv_table(f"{name}-summary", "The measure", _summary_items(r)))
    parts.append(_joints_table(r, f"{name}-joints", "Per joint: the covered part of its circle"))
    parts.append(_dh_table(robot, f"{name}-dh", "The DH table"))
    parts.append("<div class='figures'>\n")
    parts.append(_svg(plot.coverage(r), f"{name}-coverage",
                      "Coverage: the arcs of each joint's circle the self-motion manifolds "
                      "cover (blue), the configuration measured (red tick)"))
    pair = _manifold_joints(r, joints)
    if pair is not None:
        fig = _rasterize_if_large(plot.manifold(trace, joints=pair), len(trace))
        parts.append(_svg(fig, f"{name}-manifold",
                          f"The manifolds projected onto joints {pair[0] + 1} and {pair[1] + 1} "
                          f"({len(trace)} samples), coloured by the condition number"))
    parts.append(_svg(plot.arm(robot, r.q), f"{name}-arm",
                      "The arm at the configuration measured, joint axes in red"))
    if design is not None and len(design.history):
        parts.append(_svg(plot.convergence(design), f"{name}-convergence",
                          "The design run: the best objective so far against the evaluations "
                          "(markers at improvements, grey dots each evaluation's value)"))
    parts.append("</div>\n")
    parts.append(_dh_csv_block(robot, f"{name}-dh-csv"))
    parts.append("</section>\n")
    return "".join(parts)


def _dh_csv_block(robot, block_id: str) -> str:
    return (f"<details><summary>DH CSV (ftk_analyze --dh reads it)</summary>"
            f"<pre id='{block_id}'>{html.escape(robot.to_dh_csv())}</pre></details>\n")


def _designs_table(designs, table_id: str) -> str:
    rows = []
    for d in designs:
        rows.append([
            _text_cell(d.design), _text_cell(d.seed), _text_cell(d.backend),
            _text_cell(d.status), _cell(d.size, ".6g"), _cell(d.optimal_size, ".6g"),
            _cell(100 * d.fraction if _finite(d.fraction) else None, ".4g"),
            _cell(d.evaluations, "d"), _cell(d.seconds, ".3g"),
        ])
    header = ["design", "seed", "backend", "status", "size [rad]", "optimal size [rad]",
              "size / optimal [%]", "evaluations", "time [s]"]
    return _table(table_id, "The designs, one per restart", header, rows)


# ----------------------------------------------------------------------------- CSV inputs


def _read_rows(path: pathlib.Path,
               required: Sequence[str]) -> Tuple[List[str], List[Dict[str, str]]]:
    """The rows of a CSV the C++ tools wrote (one header line; '#' lines skipped). Raises
    InputError 'FILE:LINE: error: ...'."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: error: cannot read: {getattr(e, 'strerror', None) or e}")
    lines = [(k + 1, line) for k, line in enumerate(text.splitlines())
             if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise InputError(f"{path}: error: no header line (empty file)")
    header_line, header = lines[0][0], next(csv.reader([lines[0][1]]))
    header = [h.strip() for h in header]
    for col in required:
        if col not in header:
            raise InputError(f"{path}:{header_line}: error: no column '{col}' in the header")
    rows = []
    for number, line in lines[1:]:
        cells = next(csv.reader([line]))
        if len(cells) != len(header):
            raise InputError(f"{path}:{number}: error: {len(cells)} cells, but the header has "
                             f"{len(header)} columns")
        row = {h: c.strip() for h, c in zip(header, cells)}
        row["#line"] = str(number)
        rows.append(row)
    if not rows:
        raise InputError(f"{path}: error: no rows after the header")
    return header, rows


def _float(path, row, col, required: bool = False) -> Optional[float]:
    s = row.get(col, "")
    if s == "":
        if required:
            raise InputError(f"{path}:{row['#line']}: error: column '{col}' is empty")
        return None
    try:
        return float(s)
    except ValueError:
        raise InputError(f"{path}:{row['#line']}: error: column '{col}': '{s}' is not a number")


def _int(path, row, col) -> int:
    x = _float(path, row, col, required=True)
    if x != int(x) or x < 1:
        raise InputError(f"{path}:{row['#line']}: error: column '{col}': '{row[col]}' is not a "
                         "positive whole number")
    return int(x)


def _csv_cells_table(path, header: List[str], rows: List[Dict[str, str]], table_id: str,
                     caption: str) -> str:
    """All the CSV's columns as they are (the names carry the units)."""
    body = []
    for row in rows:
        cells = []
        for h in header:
            try:
                cells.append(_cell(float(row[h]), ".6g") if row[h] != "" else _cell(None))
            except ValueError:
                cells.append(_text_cell(row[h]))
        body.append(cells)
    return _table(table_id, caption, header, body)


def _csv_joints_table(path, row, n: int, table_id: str, caption: str) -> str:
    rows = []
    for i in range(1, n + 1):
        rng = _float(path, row, f"range_{i}_rad")
        theta = _float(path, row, f"theta_{i}_deg")
        rows.append([
            _text_cell(i), _cell(theta, ".6g"), _cell(rng, ".6g"),
            _cell(math.degrees(rng) if _finite(rng) else None, ".5g"),
            _cell(100 * rng / (2 * math.pi) if _finite(rng) else None, ".4g"),
        ])
    header = ["joint", "theta [deg]", "range [rad]", "range [deg]", "range [% of circle]"]
    return _table(table_id, caption, header, rows)


def _csv_kv(path, row, columns: Sequence[Tuple[str, str, str]]) -> List[Tuple[str, str]]:
    items = []
    for col, label, fmt in columns:
        if col not in row:
            continue
        v = row[col]
        try:
            x = float(v) if v != "" else None
            if col == "fraction" and x is not None:
                x = 100 * x
            items.append((label, _cell(x, fmt)))
        except ValueError:
            items.append((label, _text_cell(v)))
    return items


# The columns of ftk_analyze and ftk_design that hold numbers (besides range_i_rad, ...).
NUMERIC = {"dof", "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz", "size_rad", "optimal_size_rad",
           "fraction", "manifolds", "singular_points", "min_cond", "frac_cond_below",
           "size_locked_rad", "size_eq7_rad", "design", "seed", "evaluations", "time_s"}

NUMERIC_PATTERN = re.compile(r"range_\d+_rad|theta_\d+_deg|sigma_\d+|alpha_\d+_deg|[ad]_\d+_m")


def _check_numbers(path, header: Sequence[str], rows) -> None:
    """Every cell of a numeric column is a number or empty (InputError FILE:LINE otherwise)."""
    numeric = [c for c in header if c in NUMERIC or NUMERIC_PATTERN.fullmatch(c)]
    for row in rows:
        for col in numeric:
            _float(path, row, col)


def _analyze_csv_section(path: pathlib.Path, robot) -> str:
    from . import plot

    header, rows = _read_rows(path, ["dof", "task", "size_rad", "optimal_size_rad"])
    parts = [f"<section id='analyze'><h2>{html.escape(f'ftk_analyze rows: {path.name}')}</h2>\n"]
    parts.append(_csv_cells_table(path, header, rows, "analyze-rows",
                                  "The rows as ftk_analyze wrote them"))
    _check_numbers(path, header, rows)
    for k, row in enumerate(rows, 1):
        n = _int(path, row, "dof")
        for i in range(1, n + 1):
            for col in (f"range_{i}_rad", f"theta_{i}_deg"):
                if col not in row:
                    raise InputError(f"{path}:{row['#line']}: error: dof is {n}, but there is no "
                                     f"column '{col}'")
        if robot is not None and robot.dof != n:
            raise InputError(f"{path}:{row['#line']}: error: dof is {n}, but the robot has "
                             f"{robot.dof} joints")
        name = f"row-{k}"
        parts.append(f"<h3>Row {k}</h3>\n")
        parts.append(_kv_table(f"{name}-summary", f"Row {k}: the measure", _csv_kv(path, row, [
            ("task", "task", ""), ("dof", "joints n", "g"), ("size_rad", "size [rad]", ".6g"),
            ("optimal_size_rad", "optimal size [rad]", ".6g"),
            ("fraction", "size / optimal [%]", ".4g"), ("limits", "joint limits applied", ""),
            ("manifolds", "self-motion manifolds", "g"),
            ("singular_points", "singular points on them", "g"),
            ("min_cond", "smallest condition number [-]", ".4g"),
            ("size_locked_rad", "locked-joint size [rad]", ".6g"),
            ("size_eq7_rad", "eq. 7 size [rad]", ".6g")])))
        parts.append(_csv_joints_table(path, row, n, f"{name}-joints",
                                       f"Row {k}: per joint"))
        ranges = [_float(path, row, f"range_{i}_rad") for i in range(1, n + 1)]
        parts.append("<div class='figures'>\n")
        size = _num(_float(path, row, "size_rad"), ".4g") or "not measured"
        parts.append(_svg(_ranges_figure(ranges, f"row {k}: size {size} rad"),
                          f"{name}-ranges", f"Row {k}: each joint's range, % of its circle"))
        if robot is not None:
            q = [math.radians(_float(path, row, f"theta_{i}_deg", required=True))
                 for i in range(1, n + 1)]
            parts.append(_svg(plot.arm(robot, q), f"{name}-arm",
                              f"Row {k}: the arm at the configuration measured"))
        parts.append("</div>\n")
    if robot is not None:
        parts.append(_dh_table(robot, "analyze-dh", "The DH table of --dh/--urdf"))
    parts.append("</section>\n")
    return "".join(parts)


def _design_csv_section(path: pathlib.Path, robot) -> str:
    import ftk
    from . import plot

    header, rows = _read_rows(path, ["design", "status", "size_rad", "optimal_size_rad"])
    parts = [f"<section id='designs'><h2>{html.escape(f'ftk_design rows: {path.name}')}</h2>\n"]
    parts.append(_csv_cells_table(path, header, rows, "design-rows",
                                  "The designs as ftk_design wrote them"))
    _check_numbers(path, header, rows)
    measured = [(_float(path, r, "size_rad"), k, r) for k, r in enumerate(rows)]
    measured = [m for m in measured if m[0] is not None]
    if not measured:
        parts.append("<p>No design was measured (every size is empty).</p></section>\n")
        return "".join(parts)
    _, k, best = max(measured, key=lambda m: (m[0], -m[1]))
    n = sum(1 for h in header if re.fullmatch(r"range_\d+_rad", h))
    for i in range(1, n + 1):
        for col in (f"alpha_{i}_deg", f"a_{i}_m", f"d_{i}_m", f"theta_{i}_deg"):
            if col not in best:
                raise InputError(f"{path}:{best['#line']}: error: {n} joints, but there is no "
                                 f"column '{col}'")
    if robot is not None and robot.dof != n:
        raise InputError(f"{path}:{best['#line']}: error: the designs have {n} joints, but the "
                         f"robot has {robot.dof}")
    def column(name: str, unit: str) -> List[float]:
        return [_float(path, best, f"{name}_{i}_{unit}", required=True) for i in range(1, n + 1)]

    extra = {}
    if robot is not None:  # what the CSV does not carry: offsets, base, tool, convention
        extra = dict(offset_deg=[math.degrees(x) for x in robot.offset], base=robot.base,
                     tool=robot.tool, convention=robot.convention, task=robot.task)
    try:
        design = ftk.Robot.from_table(column("alpha", "deg"), column("a", "m"), column("d", "m"),
                                      column("theta", "deg"), **extra)
    except ValueError as e:
        raise InputError(f"{path}:{best['#line']}: error: not a valid robot: {e}")
    name = "best"
    parts.append(f"<h3>The best design: design {html.escape(best['design'])} "
                 f"(line {best['#line']})</h3>\n")
    parts.append(_kv_table(f"{name}-summary", "Its figures", _csv_kv(path, best, [
        ("status", "status", ""), ("size_rad", "size [rad]", ".6g"),
        ("optimal_size_rad", "optimal size [rad]", ".6g"),
        ("fraction", "size / optimal [%]", ".4g"), ("evaluations", "evaluations", "g"),
        ("time_s", "time [s]", ".3g"), ("min_cond", "smallest condition number [-]", ".4g"),
        ("size_locked_rad", "locked-joint size [rad]", ".6g"),
        ("size_eq7_rad", "eq. 7 size [rad]", ".6g")])))
    parts.append(_csv_joints_table(path, best, n, f"{name}-joints", "Per joint"))
    parts.append(_dh_table(design, f"{name}-dh", "Its DH table"))
    ranges = [_float(path, best, f"range_{i}_rad") for i in range(1, n + 1)]
    parts.append("<div class='figures'>\n")
    size = _num(_float(path, best, "size_rad"), ".4g")
    parts.append(_svg(_ranges_figure(ranges, f"design {best['design']}: size {size} rad"),
                      f"{name}-ranges", "Each joint's range, % of its circle"))
    parts.append(_svg(plot.arm(design), f"{name}-arm",
                      "The design at its singular configuration, joint axes in red"))
    parts.append("</div>\n")
    parts.append(_dh_csv_block(design, f"{name}-dh-csv"))
    parts.append("</section>\n")
    return "".join(parts)


# ----------------------------------------------------------------------------- the page

STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif;
       margin: 2em auto; max-width: 1200px; padding: 0 1em; color: #222; background: #fff; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; }
table { border-collapse: collapse; margin: 1em 0; font-size: .9em; }
caption { text-align: left; font-weight: bold; padding: .3em 0; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
thead th { background: #f0f0f0; }
.figures { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
figure { margin: 0; } figcaption { font-size: .85em; color: #555; max-width: 36em; }
svg.figure { max-width: 100%; height: auto; }
.scroll { overflow-x: auto; max-width: 100%; }
pre { background: #f6f6f6; padding: .6em; overflow-x: auto; }
.meta td, .meta th { border: none; padding: .1em .6em .1em 0; }
.note { background: #fff6e0; border-left: 4px solid #e0a800; padding: .5em 1em; }
"""


def _now() -> datetime.datetime:
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch:
        try:
            return datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc)
        except ValueError:
            pass
    return datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0)


def _page(title: str, command: str, body: str) -> str:
    import ftk

    meta = _table("meta", "How this page was made", ["", ""], [
        [_text_cell("command", "th"), f"<td><code id='command'>{html.escape(command)}</code></td>"],
        [_text_cell("ftk", "th"), f"<td id='version'>{html.escape(ftk.__version__)}</td>"],
        [_text_cell("date (UTC)", "th"), f"<td id='date'>{_now().isoformat()}</td>"],
    ]).replace("<table id='meta'>", "<table id='meta' class='meta'>", 1)
    return ("<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n"
            "<meta name='viewport' content='width=device-width, initial-scale=1'>\n"
            f"<meta name='generator' content='ftk-report {html.escape(ftk.__version__)}'>\n"
            f"<title>{html.escape(title)}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n"
            f"<h1>{html.escape(title)}</h1>\n{meta}\n{body}</body>\n</html>\n")


def write_atomically(path: pathlib.Path, text: str) -> None:
    """Writes text to path all or nothing: a temporary file beside it, then a rename."""
    directory = path.parent
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=directory)
    except OSError as e:
        raise OutputError(f"{path}: error: cannot write: {e.strerror or e}")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException as e:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(e, OSError):
            raise OutputError(f"{path}: error: cannot write: {e.strerror or e}")
        raise


def _check_output(out: pathlib.Path, inputs: Sequence[pathlib.Path]) -> None:
    for p in inputs:
        try:
            if out.exists() and p.exists() and os.path.samefile(out, p):
                raise UsageError(f"-o {out} is the input file {p}")
        except OSError:
            pass
    if out.is_dir():
        raise OutputError(f"{out}: error: is a directory")
    parent = out.parent
    if not parent.is_dir():
        raise OutputError(f"{out}: error: the directory {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(f"{out}: error: the directory {parent} is not writable")


# ----------------------------------------------------------------------------- command line


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="ftk-report",
        description=textwrap.fill(
            "Writes one self-contained HTML page (inline SVG figures, no script) of what ftk "
            "finds for an arm: the measure of its self-motion manifolds at a configuration "
            "(summary, per-joint ranges in rad, deg and %, the DH table, coverage rings, the "
            "manifolds projected onto two joints, the arm), with --design also the designs "
            "found from it; or the same for the CSV rows ftk_analyze and ftk_design wrote. "
            "The page names the command, the ftk version and the date (UTC; "
            "SOURCE_DATE_EPOCH fixes it).", 79),
        epilog=EXIT_CODES, formatter_class=argparse.RawDescriptionHelpFormatter)
    src = p.add_argument_group("input (one robot file, or a CSV of the tools with an optional "
                               "robot file)")
    src.add_argument("--dh", type=pathlib.Path, metavar="FILE", help="a DH CSV file")
    src.add_argument("--urdf", type=pathlib.Path, metavar="FILE", help="a URDF file")
    src.add_argument("--base", metavar="LINK", help="URDF: first link of the chain")
    src.add_argument("--tip", metavar="LINK", help="URDF: last link of the chain")
    src.add_argument("--convention", choices=["standard", "modified"],
                     help="--dh: read the table as standard or modified DH")
    src.add_argument("--analyze-csv", type=pathlib.Path, metavar="FILE",
                     help="ftk_analyze's output (--format csv): a page of its rows; with "
                          "--dh/--urdf also the arm at each row's configuration")
    src.add_argument("--design-csv", type=pathlib.Path, metavar="FILE",
                     help="ftk_design's output: a page of its designs and of the best one; "
                          "with --dh/--urdf (the robot designed from) its offsets, base and "
                          "tool are used for the drawing")
    m = p.add_argument_group("measure (--dh/--urdf)")
    m.add_argument("--q", metavar="DEG,DEG,...",
                   help="the configuration [deg], comma-separated (default: the table's "
                        "theta_deg); a negative first angle: --q=-90,0,...")
    m.add_argument("--task", choices=["position", "pose", "orientation", "planar"],
                   help="task space (default: the file's '# task:' line, else pose)")
    m.add_argument("--limits", action="store_true", help="apply the joint limits")
    m.add_argument("--seed", type=int, metavar="N", default=1,
                   help="seed of every random choice (default 1)")
    m.add_argument("--joints", metavar="I,J",
                   help="the two joints (1-based) of the manifold projection (default: the "
                        "two of largest range)")
    d = p.add_argument_group("design (--design)")
    d.add_argument("--design", action="store_true",
                   help="also design from the arm (ftk.design, the coordinate ascent unless "
                        "--backend) and report the designs and the best one")
    d.add_argument("--restarts", type=int, metavar="N", default=1,
                   help="design restarts (default 1)")
    d.add_argument("--threads", type=int, metavar="N", default=1,
                   help="threads of the design (default 1)")
    d.add_argument("--max-evaluations", type=int, metavar="N", default=20000,
                   help="size evaluations per restart (default 20000)")
    d.add_argument("--time-limit", type=float, metavar="S", default=0.0,
                   help="seconds per restart (default 0: none)")
    d.add_argument("--backend", default="auto", metavar="NAME",
                   help="coordinate, nlopt:ALG or auto (default)")
    p.add_argument("-o", "--output", type=pathlib.Path, required=True, metavar="REPORT.html",
                   help="the page to write (atomically)")
    p.add_argument("--title", metavar="TEXT", help="the page's title (default: from the input)")
    return p


def _parse_q(text: Optional[str], dof: int, source: str) -> Optional[List[float]]:
    if text is None:
        return None
    try:
        q = [math.radians(float(s)) for s in text.split(",")]
    except ValueError:
        raise UsageError(f"--q '{text}': not a comma-separated list of numbers [deg]")
    if any(not math.isfinite(x) for x in q):
        raise UsageError(f"--q '{text}': every angle must be finite")
    if len(q) != dof:
        raise UsageError(f"--q has {len(q)} angles, but {source} has {dof} joints")
    return q


def _parse_joints(text: Optional[str], dof: int) -> Optional[Tuple[int, int]]:
    if text is None:
        return None
    try:
        i, j = (int(s) for s in text.split(","))
    except ValueError:
        raise UsageError(f"--joints '{text}': two joint numbers I,J expected")
    if not (1 <= i <= dof and 1 <= j <= dof) or i == j:
        raise UsageError(f"--joints '{text}': two different joints in 1..{dof}")
    return (i - 1, j - 1)


def _load_robot(args):
    import ftk

    try:
        if args.dh is not None:
            return ftk.Robot.from_dh(args.dh, convention=args.convention), str(args.dh)
        if args.urdf is not None:
            return ftk.Robot.from_urdf(args.urdf, base=args.base, tip=args.tip), str(args.urdf)
    except ftk.ParseError as e:
        raise InputError(str(e))
    except (ftk.InvalidArgument, RuntimeError) as e:
        path = args.dh if args.dh is not None else args.urdf
        raise InputError(f"{path}: error: {e}")
    return None, None


def _check_args(args) -> None:
    if args.dh is not None and args.urdf is not None:
        raise UsageError("give --dh or --urdf, not both")
    csvs = [x for x in (args.analyze_csv, args.design_csv) if x is not None]
    if len(csvs) > 1:
        raise UsageError("give --analyze-csv or --design-csv, not both")
    if not csvs and args.dh is None and args.urdf is None:
        raise UsageError("no input: give --dh FILE, --urdf FILE, --analyze-csv FILE or "
                         "--design-csv FILE")
    if csvs and args.design:
        raise UsageError("--design designs from --dh/--urdf; not with a CSV input")
    if csvs and (args.q or args.joints):
        raise UsageError("--q and --joints apply to --dh/--urdf measures, not to a CSV input")
    if args.convention and args.urdf is not None:
        raise UsageError("--convention applies to --dh, not to --urdf")
    if (args.base or args.tip) and args.urdf is None:
        raise UsageError("--base and --tip apply to --urdf")
    if args.restarts < 1 or args.threads < 1 or args.max_evaluations < 1:
        raise UsageError("--restarts, --threads and --max-evaluations must be >= 1")


def _interpret(e: Exception, what: str) -> Exception:
    """An ftk exception of a run: a bad argument (usage) or a bad robot (input)."""
    import ftk

    if isinstance(e, ftk.InvalidArgument):
        return UsageError(f"{what}: {e}")
    return InputError(f"{what}: {e}")


def build(args, command: str) -> Tuple[str, int]:
    """The page (text) and the exit code for parsed arguments."""
    import ftk

    _check_args(args)
    robot, source = _load_robot(args)
    code = EXIT_OK
    if args.analyze_csv is not None:
        body = _analyze_csv_section(args.analyze_csv, robot)
        return _page(args.title or f"ftk report: {args.analyze_csv.name}", command, body), code
    if args.design_csv is not None:
        body = _design_csv_section(args.design_csv, robot)
        return _page(args.title or f"ftk report: {args.design_csv.name}", command, body), code

    q = _parse_q(args.q, robot.dof, source)
    joints = _parse_joints(args.joints, robot.dof)
    opts = dict(task=args.task, limits=args.limits, seed=args.seed)
    try:
        trace = ftk.trace(robot, q, **opts)
    except ValueError as e:
        raise _interpret(e, source)
    measured = robot if q is None else robot.with_configuration(q)
    name = pathlib.Path(source).name
    body = _measured_section(measured, trace, "robot", f"The arm: {name}", joints)
    if args.design:
        try:
            designs = ftk.design(robot, task=args.task, restarts=args.restarts, seed=args.seed,
                                 threads=args.threads, max_evaluations=args.max_evaluations,
                                 time_limit=args.time_limit, limits=args.limits,
                                 backend=args.backend)
        except ValueError as e:
            raise _interpret(e, source)
        parts = ["<section id='design'><h2>The designs</h2>\n",
                 _designs_table(designs, "designs")]
        best = [d for d in designs if d.measured and d.robot is not None]
        if any(d.status == "not-redundant" for d in designs):
            parts.append("<p class='note'>The task is not redundant for this arm (n &le; m): its "
                         "self-motion manifolds are isolated points, there is nothing to "
                         "design.</p>\n")
            code = EXIT_NOT_REDUNDANT
        parts.append("</section>\n")
        body += "".join(parts)
        if best:
            d = max(best, key=lambda d: (d.size, -d.design))
            try:
                dtrace = ftk.trace(d.robot, task=args.task, limits=args.limits, seed=args.seed)
            except ValueError as e:
                raise _interpret(e, "the design")
            body += _measured_section(d.robot, dtrace, "best",
                                      f"The best design: design {d.design} ({d.status})", joints,
                                      design=d)
    title = args.title or f"ftk report: {name}" + (" and its designs" if args.design else "")
    return _page(title, command, body), code


def main(argv: Optional[Sequence[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    args = parser.parse_args(argv)  # exits 2 on a bad command line
    command = shlex.join(["ftk-report", *argv])
    try:
        import matplotlib  # before any work: without it there is no page

        matplotlib.use("Agg")
        inputs = [p for p in (args.dh, args.urdf, args.analyze_csv, args.design_csv) if p]
        _check_output(args.output, inputs)
        page, code = build(args, command)
        write_atomically(args.output, page)
        return code
    except UsageError as e:
        parser.print_usage(sys.stderr)
        print(f"ftk-report: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except InputError as e:
        print(f"ftk-report: {e}", file=sys.stderr)
        return EXIT_INPUT
    except OutputError as e:
        print(f"ftk-report: {e}", file=sys.stderr)
        return EXIT_OUTPUT
    except ImportError as e:  # matplotlib missing: ftk.plot says what to install
        print(f"ftk-report: {e}", file=sys.stderr)
        return EXIT_INTERNAL
    except KeyboardInterrupt:
        print("ftk-report: interrupted: nothing written", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as e:  # a bug: say so, with the exception (FTK_DEBUG=1: the traceback)
        if os.environ.get("FTK_DEBUG"):
            import traceback

            traceback.print_exc()
        print(f"ftk-report: internal error: {type(e).__name__}: {e}", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
