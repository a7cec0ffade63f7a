"""ftk-report: the page holds what the measure and the design found (its numbers are
ftk.measure's and ftk.design's, its DH table the file's, every figure an inline SVG), it is
self-contained, errors give the documented exit codes and leave no page, and the page renders
in headless Chromium (a screenshot that is not blank, every figure in the DOM, no console
message). The browser test is skipped where Chromium is not installed, and fails then with
FTK_REQUIRE_BROWSER=1 (as CI runs it)."""

import csv
import html.parser
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import ftk  # noqa: E402
from ftk import report  # noqa: E402
from conftest import BASELINES, run_tool  # noqa: E402

FOUR = BASELINES / "4dof.csv"


# ----------------------------------------------------------------------------- helpers


class Tables(html.parser.HTMLParser):
    """The page's tables by id: rows of cells (text, data-value or None); and the ids of the
    <figure>s with the number of <svg> each holds."""

    def __init__(self):
        super().__init__()
        self.tables, self.figures = {}, {}
        self._table = self._row = self._cell = self._figure = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self._table = self.tables.setdefault(a.get("id"), [])
        elif tag == "tr" and self._table is not None:
            self._row = []
        elif tag in ("td", "th") and self._row is not None:
            self._cell = ["", a.get("data-value")]
        elif tag == "figure":
            self._figure = a.get("id")
            self.figures[self._figure] = 0
        elif tag == "svg" and self._figure is not None:
            self.figures[self._figure] += 1

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self._row.append((self._cell[0].strip(), self._cell[1]))
            self._cell = None
        elif tag == "tr" and self._row is not None:
            self._table.append(self._row)
            self._row = None
        elif tag == "table":
            self._table = None
        elif tag == "figure":
            self._figure = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell[0] += data


def parse(text):
    t = Tables()
    t.feed(text)
    return t


def body_rows(rows):
    """The rows after the header row."""
    return rows[1:]


def kv(rows):
    """A two-column 'quantity [unit] | value' table as a dict of (text, data-value)."""
    return {k[0]: v for k, v in body_rows(rows)}


def value(cell):
    return float(cell[1]) if cell[1] is not None else None


def run_report(*args):
    """ftk-report in this process: (exit code, stderr) — fast, no interpreter start."""
    import contextlib
    import io

    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = report.main([str(a) for a in args])
    return code, err.getvalue()


def dh_file_rows(path):
    lines = [line for line in pathlib.Path(path).read_text().splitlines()
             if line.strip() and not line.startswith("#")]
    return list(csv.DictReader(lines, skipinitialspace=True))


@pytest.fixture(scope="module")
def page_4dof(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "4dof.html"
    code, err = run_report("--dh", FOUR, "-o", out)
    assert code == 0, err
    return out, out.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def page_design(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "design.html"
    code, err = run_report("--dh", FOUR, "--design", "--restarts", 2, "--seed", 3, "-o", out)
    assert code == 0, err
    return out, out.read_text(encoding="utf-8")


# ----------------------------------------------------------------------------- content


def test_every_figure_is_an_inline_svg(page_4dof):
    _, text = page_4dof
    figs = parse(text).figures
    assert figs == {"fig-robot-coverage": 1, "fig-robot-manifold": 1, "fig-robot-arm": 1}
    assert text.count("<svg") == 3 and "<?xml" not in text and "<!DOCTYPE svg" not in text


def test_the_figures_draw_the_measure(page_4dof):
    _, text = page_4dof
    r = ftk.measure(ftk.Robot.from_dh(FOUR))
    # One wedge group per covered arc in the coverage figure (ftk.plot's gids, prefixed).
    arcs = re.findall(r'id="robot-coverage-arc-(\d+)-(\d+)"', text)
    assert sorted(arcs) == sorted((str(i), str(k)) for i in range(r.dof)
                                  for k in range(len(r.arcs[i])))
    # The arm's joint axes, one per joint; the manifold's samples.
    assert len(re.findall(r'id="robot-arm-axis-\d+"', text)) == r.dof
    assert 'id="robot-manifold-samples"' in text


def test_ids_are_unique_and_references_resolve(page_design):
    _, text = page_design
    ids = re.findall(r'\bid="([^"]+)"', text) + re.findall(r"\bid='([^']+)'", text)
    assert len(ids) == len(set(ids)), "two elements share an id"
    refs = set(re.findall(r'href="#([^"]+)"', text)) | set(re.findall(r"url\(#([^)]+)\)", text))
    assert refs and refs <= set(ids)


def test_the_numbers_are_ftk_measure_s(page_4dof):
    _, text = page_4dof
    r = ftk.measure(ftk.Robot.from_dh(FOUR))
    t = parse(text).tables
    s = kv(t["robot-summary"])
    assert value(s["size [rad]"]) == r.size
    assert value(s["optimal size [rad]"]) == r.optimal_size == pytest.approx(8 * math.pi)
    assert value(s["size / optimal [%]"]) == pytest.approx(100 * r.fraction, rel=1e-15)
    assert value(s["self-motion manifolds"]) == r.manifolds
    assert value(s["singular points on them"]) == r.singular_points
    assert value(s["smallest condition number [-]"]) == r.min_cond
    assert s["task"][0] == "position" and value(s["joints n"]) == 4
    # Not computed at redundancy 1: empty cells, never 0.
    assert s["eq. 7 size [rad]"] == ("", None)
    joints = body_rows(t["robot-joints"])
    assert len(joints) == r.dof
    for i, row in enumerate(joints):
        assert row[0][0] == str(i + 1)
        assert value(row[2]) == r.ranges[i]
        assert value(row[3]) == pytest.approx(math.degrees(r.ranges[i]), rel=1e-15)
        assert value(row[4]) == pytest.approx(100 * r.ranges[i] / (2 * math.pi), rel=1e-15)
        assert row[5][0].count("[") == len(r.arcs[i])
    # The numbers as printed agree with the data too (4 significant digits of the size).
    assert s["size [rad]"][0] == f"{r.size:.6g}"


def test_the_dh_table_is_the_file_s(page_4dof):
    _, text = page_4dof
    rows = body_rows(parse(text).tables["robot-dh"])
    expected = dh_file_rows(FOUR)
    assert len(rows) == len(expected) == 4
    for i, (row, want) in enumerate(zip(rows, expected)):
        assert row[0][0] == str(i + 1)
        for col, cell in zip(["alpha_deg", "a_m", "d_m", "theta_deg"], row[1:5]):
            assert float(cell[0]) == pytest.approx(float(want[col]), abs=1e-9), (i, col)
        assert float(row[5][0]) == 0  # no offset column: 0
        assert row[6] == ("", None) and row[7] == ("", None)  # unlimited: empty


def test_the_page_names_command_version_and_date(page_4dof, monkeypatch, tmp_path):
    _, text = page_4dof
    assert f"<code id='command'>ftk-report --dh {FOUR} -o " in text
    assert f"<td id='version'>{ftk.__version__}</td>" in text
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "86400")
    out = tmp_path / "dated.html"
    assert run_report("--dh", FOUR, "-o", out)[0] == 0
    assert "<td id='date'>1970-01-02T00:00:00+00:00</td>" in out.read_text()


def test_the_page_is_self_contained(page_design):
    _, text = page_design
    assert "<script" not in text and "<link" not in text and "<img" not in text
    for ref in re.findall(r"""(?:src|href)=["']([^"']*)""", text):
        assert ref.startswith("#") or ref.startswith("data:"), ref


def test_the_design_page_shows_ftk_design_s_designs(page_design):
    _, text = page_design
    designs = ftk.design(ftk.Robot.from_dh(FOUR), restarts=2, seed=3)
    t = parse(text)
    rows = body_rows(t.tables["designs"])
    assert [(int(r[0][0]), r[3][0], value(r[4])) for r in rows] == [
        (d.design, d.status, d.size) for d in designs]
    best = max(designs, key=lambda d: (d.size, -d.design))
    assert value(kv(t.tables["best-summary"])["size [rad]"]) == best.size
    for row, a, d in zip(body_rows(t.tables["best-dh"]), best.robot.a, best.robot.d):
        assert value(row[2]) == a and value(row[3]) == d
    assert {f for f in t.figures if f.startswith("fig-best-")} == {
        "fig-best-coverage", "fig-best-manifold", "fig-best-arm", "fig-best-convergence"}
    # The best design's convergence: ftk.plot.convergence's line and improvement markers.
    conv = re.search(r"<figure id='fig-best-convergence'>.*?</figure>", text, re.S).group(0)
    assert "best-convergence-best" in conv and "best-convergence-improvements" in conv
    # The design's DH CSV on the page reads back to the same robot.
    csv_text = re.search(r"<pre id='best-dh-csv'>(.*?)</pre>", text, re.S).group(1)
    import html as h

    again = ftk.Robot.from_dh_text(h.unescape(csv_text))
    np.testing.assert_array_equal(again.a, best.robot.a)


def test_joints_option_picks_the_projection(tmp_path):
    out = tmp_path / "j.html"
    assert run_report("--dh", FOUR, "--joints", "1,4", "-o", out)[0] == 0
    assert "projected onto joints 1 and 4" in out.read_text()


# ----------------------------------------------------------------------------- CSV inputs


def _analyze_csv(tmp_path, r):
    header = (["dof", "task", "size_rad", "optimal_size_rad", "limits", "fraction", "manifolds",
               "singular_points", "min_cond", "frac_cond_below"]
              + [f"range_{i + 1}_rad" for i in range(r.dof)]
              + [f"theta_{i + 1}_deg" for i in range(r.dof)])
    row = ([r.dof, r.task, repr(r.size), repr(r.optimal_size), "off", repr(r.fraction),
            r.manifolds, r.singular_points, repr(r.min_cond), ""]
           + [repr(float(x)) for x in r.ranges] + [repr(math.degrees(x)) for x in r.q])
    p = tmp_path / "row.csv"
    p.write_text(",".join(header) + "\n" + ",".join(map(str, row)) + "\n")
    return p


def test_analyze_csv(tmp_path):
    robot = ftk.Robot.from_dh(FOUR)
    r = ftk.measure(robot)
    out = tmp_path / "a.html"
    code, err = run_report("--analyze-csv", _analyze_csv(tmp_path, r), "--dh", FOUR, "-o", out)
    assert code == 0, err
    t = parse(out.read_text())
    assert set(t.figures) == {"fig-row-1-ranges", "fig-row-1-arm"}
    assert value(kv(t.tables["row-1-summary"])["size [rad]"]) == r.size
    for i, row in enumerate(body_rows(t.tables["row-1-joints"])):
        assert value(row[2]) == r.ranges[i]
    assert len(re.findall(r'id="row-1-ranges-bar-\d+"', out.read_text())) == r.dof


def test_ftk_analyze_s_own_output(tmp_path):
    rows = run_tool("ftk_analyze", "--dh", FOUR)  # skipped where the tool is not built
    p = tmp_path / "analyze.csv"
    p.write_text(rows)
    out = tmp_path / "a.html"
    code, err = run_report("--analyze-csv", p, "-o", out)
    assert code == 0, err
    r = ftk.measure(ftk.Robot.from_dh(FOUR))
    assert value(kv(parse(out.read_text()).tables["row-1-summary"])["size [rad]"]) == r.size


def test_ftk_design_s_output(tmp_path):
    p = tmp_path / "designs.csv"
    p.write_text(run_tool("ftk_design", "--dh", FOUR, "--restarts", 2, "--seed", 3,
                          "--backend", "coordinate"))
    out = tmp_path / "d.html"
    code, err = run_report("--design-csv", p, "--dh", FOUR, "-o", out)
    assert code == 0, err
    designs = ftk.design(ftk.Robot.from_dh(FOUR), restarts=2, seed=3, backend="coordinate")
    best = max(designs, key=lambda d: (d.size, -d.design))
    t = parse(out.read_text())
    assert value(kv(t.tables["best-summary"])["size [rad]"]) == best.size
    for row, a in zip(body_rows(t.tables["best-dh"]), best.robot.a):
        assert value(row[2]) == a
    assert set(t.figures) == {"fig-best-ranges", "fig-best-arm"}


# ----------------------------------------------------------------------------- errors


def test_help_documents_the_exit_codes():
    done = subprocess.run([sys.executable, "-m", "ftk.report", "--help"], capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 0
    for code in range(7):
        assert re.search(rf"^\s+{code}\s+\S", done.stdout, re.M), code


def test_the_console_script_is_declared():
    from importlib.metadata import entry_points

    eps = entry_points()
    scripts = eps.select(group="console_scripts") if hasattr(eps, "select") else eps.get(
        "console_scripts", [])
    assert any(e.name == "ftk-report" and e.value == "ftk.report:main" for e in scripts)


def test_a_malformed_file_is_an_input_error_and_leaves_the_old_page(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("alpha_deg,a_m,d_m,theta_deg\n90,1,0,0\n0,x,0,0\n")
    out = tmp_path / "page.html"
    out.write_text("old page")
    code, err = run_report("--dh", bad, "-o", out)
    assert code == report.EXIT_INPUT
    assert f"{bad}:3:" in err and "'x' is not a number" in err
    assert out.read_text() == "old page"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.csv", "page.html"]  # no temp


def test_missing_file_is_an_input_error(tmp_path):
    code, err = run_report("--dh", tmp_path / "none.csv", "-o", tmp_path / "p.html")
    assert code == report.EXIT_INPUT and "none.csv" in err
    assert not (tmp_path / "p.html").exists()


@pytest.mark.parametrize("args,message", [
    ([], "no input"),
    (["--dh", FOUR, "--urdf", FOUR], "not both"),
    (["--dh", FOUR, "--q", "1,2"], "--q has 2 angles, but"),
    (["--dh", FOUR, "--q", "a,b,c,d"], "not a comma-separated list"),
    (["--dh", FOUR, "--joints", "1,1"], "two different joints"),
    (["--analyze-csv", FOUR, "--design"], "not with a CSV input"),
])
def test_usage_errors(tmp_path, args, message):
    code, err = run_report(*args, "-o", tmp_path / "p.html")
    assert code == report.EXIT_USAGE and message in err
    assert not (tmp_path / "p.html").exists()


def test_output_errors_come_before_the_work(tmp_path, monkeypatch):
    def no_work(*args, **kwargs):
        raise AssertionError("a measure or a design ran before the output was checked")

    monkeypatch.setattr(ftk, "trace", no_work)
    monkeypatch.setattr(ftk, "design", no_work)
    code, err = run_report("--dh", FOUR, "--design", "-o", tmp_path / "no" / "p.html")
    assert code == report.EXIT_OUTPUT and "does not exist" in err, err
    code, err = run_report("--dh", FOUR, "-o", tmp_path)
    assert code == report.EXIT_OUTPUT and "is a directory" in err, err


def test_output_must_not_be_the_input(tmp_path):
    copy = tmp_path / "arm.csv"
    shutil.copy(FOUR, copy)
    code, err = run_report("--dh", copy, "-o", copy)
    assert code == report.EXIT_USAGE and "is the input file" in err
    assert copy.read_text() == FOUR.read_text()


@pytest.mark.parametrize("text,message", [
    ("", "no header line"),
    ("dof,task,size_rad\n", "no column 'optimal_size_rad'"),
    ("dof,task,size_rad,optimal_size_rad\n", "no rows"),
    ("dof,task,size_rad,optimal_size_rad\n4,position,x,25.1\n", ":2: error: column 'size_rad'"),
    ("dof,task,size_rad,optimal_size_rad\n4,position,1,25.1,7\n", ":2: error: 5 cells"),
    ("dof,task,size_rad,optimal_size_rad\n4,position,1,25.1\n", "no column 'range_1_rad'"),
])
def test_bad_analyze_csv(tmp_path, text, message):
    p = tmp_path / "rows.csv"
    p.write_text(text)
    code, err = run_report("--analyze-csv", p, "-o", tmp_path / "p.html")
    assert code == report.EXIT_INPUT and message in err and str(p) in err, err


def test_not_redundant_design_writes_the_page_and_exits_6(tmp_path):
    out = tmp_path / "p.html"
    code, err = run_report("--dh", FOUR, "--task", "pose", "--design", "-o", out)
    assert code == report.EXIT_NOT_REDUNDANT, err
    assert "not redundant" in out.read_text()


# ----------------------------------------------------------------------------- the browser


def chromium():
    """Headless Chromium's binary ($FTK_CHROMIUM, else chromium on PATH); skips the test where
    there is none, fails then with FTK_REQUIRE_BROWSER=1."""
    for name in (os.environ.get("FTK_CHROMIUM"), "chromium", "chromium-browser",
                 "google-chrome"):
        if name and shutil.which(name):
            return shutil.which(name)
    message = ("Chromium is not installed (Debian: apt-get install chromium; or set "
               "FTK_CHROMIUM): the page was not rendered")
    if os.environ.get("FTK_REQUIRE_BROWSER", "") not in ("", "0"):  # CI: it must run
        pytest.fail(message + ", and FTK_REQUIRE_BROWSER is set")
    pytest.skip(message + " (FTK_REQUIRE_BROWSER=1 makes this a failure)")


CONSOLE = re.compile(r":CONSOLE[:(\]]")


def render(page, tmp_path, width=1280, height=3000):
    """Opens the page in headless Chromium: (screenshot as an array, dumped DOM, the console
    messages). --no-sandbox: Chromium's sandbox refuses to run as root (containers, CI)."""
    binary = chromium()
    shot = tmp_path / f"{page.stem}.png"
    common = [binary, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
              "--no-first-run", f"--user-data-dir={tmp_path / 'profile'}",
              "--enable-logging=stderr", "--v=0", f"--window-size={width},{height}"]
    url = page.resolve().as_uri()
    done = subprocess.run([*common, f"--screenshot={shot}", "--dump-dom", url],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and shot.is_file(), done.stderr[-3000:]
    import matplotlib.image

    image = matplotlib.image.imread(str(shot))
    console = [line for line in done.stderr.splitlines() if CONSOLE.search(line)]
    return image, done.stdout, console


def blank(image):
    """Whether a screenshot shows nothing: one colour (variance 0 up to noise)."""
    grey = image[..., :3].mean(axis=2)
    return float(grey.std()) < 0.02


def test_the_page_renders_in_chromium(page_design, tmp_path):
    page, text = page_design
    start = time.monotonic()
    image, dom, console = render(page, tmp_path)
    seconds = time.monotonic() - start
    assert image.shape[:2] == (3000, 1280)
    assert not blank(image), "the screenshot is blank"
    # Enough ink for tables and figures: more than 5% of the pixels are not white.
    assert (image[..., :3].mean(axis=2) < 0.95).mean() > 0.05
    # The SVGs were drawn: the coverage rings' blue (ftk.plot.COVERED) is on the screen.
    blue = np.array([0x2B, 0x7B, 0xBA]) / 255
    assert (np.abs(image[..., :3] - blue).max(axis=2) < 0.03).mean() > 0.002
    assert console == [], console
    expected = parse(text).figures
    assert len(expected) == 7  # the arm's three, the best design's three and its convergence
    rendered = parse(dom).figures
    assert rendered == expected  # every figure, each with its <svg>, in the browser's DOM
    assert dom.count("<path") >= text.count("<path")
    print(f"chromium: {seconds:.1f} s for the screenshot and the DOM")
    assert seconds < 60


def test_the_browser_checks_can_fail(tmp_path):
    # A blank page is blank, and a page with a script error shows in the console messages.
    empty = tmp_path / "empty.html"
    empty.write_text("<!DOCTYPE html><html><body></body></html>")
    image, _, console = render(empty, tmp_path, 400, 300)
    assert blank(image) and console == []
    broken = tmp_path / "broken.html"
    broken.write_text("<!DOCTYPE html><html><body><p>x</p><script>nosuchfunction()</script>"
                      "</body></html>")
    _, _, console = render(broken, tmp_path, 400, 300)
    assert any("nosuchfunction" in line for line in console), console


# ----------------------------------------------------------------------------- more inputs


def test_urdf(tmp_path):
    if not ftk.HAVE_URDF:
        pytest.skip("built without urdfdom")
    path = BASELINES.parents[0] / "robots" / "kuka_iiwa7.urdf"
    out = tmp_path / "iiwa.html"
    code, err = run_report("--urdf", path, "-o", out)
    assert code == 0, err
    robot = ftk.Robot.from_urdf(path)
    t = parse(out.read_text())
    assert set(t.figures) == {"fig-robot-coverage", "fig-robot-manifold", "fig-robot-arm"}
    assert value(kv(t.tables["robot-summary"])["size [rad]"]) == ftk.measure(robot).size
    rows = body_rows(t.tables["robot-dh"])
    assert [value(r[2]) for r in rows] == list(robot.a)
    # The URDF's limits are in the DH table [deg].
    assert [value(r[6]) for r in rows] == pytest.approx(np.degrees(robot.lower), abs=1e-9)


def test_malformed_urdf_names_the_line(tmp_path):
    bad = BASELINES.parents[1] / "tests" / "data" / "urdf" / "malformed.urdf"
    code, err = run_report("--urdf", bad, "-o", tmp_path / "p.html")
    assert code == report.EXIT_INPUT and re.search(r"malformed\.urdf:\d+:", err), err


def _design_csv(tmp_path, designs):
    n = designs[0].robot.dof
    header = (["design", "seed", "backend", "status", "size_rad", "optimal_size_rad",
               "fraction", "evaluations", "time_s"]
              + [f"range_{i}_rad" for i in range(1, n + 1)]
              + [f"{c}_{i}_{u}" for c, u in (("theta", "deg"), ("alpha", "deg"), ("a", "m"),
                                              ("d", "m")) for i in range(1, n + 1)])
    lines = [",".join(header)]
    for d in designs:
        r = d.robot
        cells = ([d.design, d.seed, d.backend, d.status, repr(d.size), repr(d.optimal_size),
                  repr(d.fraction), d.evaluations, repr(d.seconds)]
                 + [repr(float(x)) for x in d.report.ranges]
                 + [repr(math.degrees(x)) for x in r.configuration]
                 + [repr(math.degrees(x)) for x in r.alpha]
                 + [repr(float(x)) for x in r.a] + [repr(float(x)) for x in r.d])
        lines.append(",".join(map(str, cells)))
    p = tmp_path / "designs.csv"
    p.write_text("\n".join(lines) + "\n")
    return p


def test_design_csv(tmp_path):
    designs = ftk.design(ftk.Robot.from_dh(FOUR), restarts=2, seed=3)
    out = tmp_path / "d.html"
    code, err = run_report("--design-csv", _design_csv(tmp_path, designs), "-o", out)
    assert code == 0, err
    best = max(designs, key=lambda d: (d.size, -d.design))
    t = parse(out.read_text())
    assert len(body_rows(t.tables["design-rows"])) == 2
    assert value(kv(t.tables["best-summary"])["size [rad]"]) == best.size
    for row, a, th in zip(body_rows(t.tables["best-dh"]), best.robot.a, best.robot.configuration):
        assert value(row[2]) == a
        assert value(row[4]) == pytest.approx(math.degrees(th), abs=1e-9)
    assert set(t.figures) == {"fig-best-ranges", "fig-best-arm"}


def test_bad_design_csv(tmp_path):
    designs = ftk.design(ftk.Robot.from_dh(FOUR))
    p = _design_csv(tmp_path, designs)
    lines = p.read_text().splitlines()
    p.write_text(lines[0] + "\n" + lines[1].replace(repr(float(designs[0].robot.a[1])), "1.2.3")
                 + "\n")
    code, err = run_report("--design-csv", p, "-o", tmp_path / "p.html")
    assert code == report.EXIT_INPUT and f"{p}:2: error: column 'a_2_m': '1.2.3'" in err, err
    # A robot file that does not fit the designs (2 joints against 4).
    code, err = run_report("--design-csv", _design_csv(tmp_path, designs), "--dh",
                           BASELINES.parents[1] / "tests" / "data" / "planar_2link.csv",
                           "-o", tmp_path / "p.html")
    assert code == report.EXIT_INPUT and "the robot has 2" in err, err
    assert not (tmp_path / "p.html").exists()


def test_ctrl_c_writes_nothing(tmp_path, monkeypatch):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(ftk, "trace", interrupted)
    out = tmp_path / "p.html"
    code, err = run_report("--dh", FOUR, "-o", out)
    assert code == report.EXIT_INTERRUPTED and "nothing written" in err
    assert list(tmp_path.iterdir()) == []


def test_a_failed_write_leaves_the_old_page_and_no_temporary(tmp_path, monkeypatch):
    out = tmp_path / "p.html"
    out.write_text("old page")

    def fail(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", fail)
    code, err = run_report("--dh", FOUR, "-o", out)
    assert code == report.EXIT_OUTPUT and "No space left on device" in err
    assert out.read_text() == "old page" and [p.name for p in tmp_path.iterdir()] == ["p.html"]


def test_limits_are_in_the_dh_table(tmp_path):
    path = BASELINES.parents[1] / "tests" / "data" / "4dof_limits.csv"
    out = tmp_path / "l.html"
    code, err = run_report("--dh", path, "--limits", "-o", out)
    assert code == 0, err
    t = parse(out.read_text()).tables
    rows = body_rows(t["robot-dh"])
    want = dh_file_rows(path)
    for row, w in zip(rows, want):
        for cell, col in ((row[6], "min_deg"), (row[7], "max_deg")):
            if w[col].strip():
                assert float(cell[0]) == pytest.approx(float(w[col]), abs=1e-9)
            else:
                assert cell == ("", None)
    s = kv(t["robot-summary"])
    # docs: with --limits the optimum is 300° + 360° + 360° + 280° = 22.6893 rad.
    assert value(s["optimal size [rad]"]) == pytest.approx(math.radians(1300), rel=1e-12)
    assert s["joint limits applied"][0] == "on"


def test_same_inputs_same_page(tmp_path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "0")
    out = tmp_path / "p.html"
    assert run_report("--dh", FOUR, "-o", out)[0] == 0
    first = out.read_bytes()
    assert run_report("--dh", FOUR, "-o", out)[0] == 0
    assert out.read_bytes() == first
