#!/usr/bin/env python3
"""Sharded, resumable campaigns (issue 15): ftk_design and ftk_map --shard K/N, --resume, and
ftk_merge, checked against what one process writes.

    campaign_test.py CASE BIN_DIR BASELINES_DIR WORK_DIR

CASE is one of
  shards_design  8 restarts as 3 shards: each shard holds exactly its restarts (i mod 3 = K-1),
                 every row equal to the single run's row of that design (time_s aside), and the
                 merge equals the single run's --out file (time_s aside)
  shards_map     100 locations as 3 shards of chunks of 16: the same, and the merged --summary
                 equals the single run's
  kill_design    ftk_design --resume killed with SIGKILL after its first rows, then resumed (and
                 a cut last line added by hand, resumed again): the file equals an uninterrupted
                 run's (time_s aside)
  kill_map       the same for ftk_map
  merge_errors   a missing shard (exit 7, the indices named), a shard twice (exit 7), a shard of
                 other parameters (exit 3, the line named), another header (exit 3), a cut row
                 (exit 3), --resume onto another run's file (exit 3)
"""
import os
import pathlib
import signal
import subprocess
import sys
import time

case, bin_dir, work = sys.argv[1], pathlib.Path(sys.argv[2]).resolve(), sys.argv[4]
baselines = str(pathlib.Path(sys.argv[3]).resolve())
work = pathlib.Path(work)
work.mkdir(parents=True, exist_ok=True)
os.chdir(work)
DESIGN, MAP, MERGE = (str(bin_dir / t) for t in ("ftk_design", "ftk_map", "ftk_merge"))
ARM = f"{baselines}/4dof.csv"
DESIGN_ARGS = ["--dh", ARM, "--restarts", "8", "--max-evaluations", "300", "--seed", "5"]
MAP_ARGS = ["--dh", ARM, "--around", "100", "--radius", "0.3", "--ik-starts", "8", "--seed", "2"]
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def run(*args, rc=0):
    p = subprocess.run(list(args), capture_output=True, text=True)
    if p.returncode != rc:
        print(f"command {' '.join(args)}\nexit {p.returncode}, expected {rc}\n{p.stderr}")
        sys.exit(1)
    return p


def parts(path):
    """(metadata lines, header, rows) of a CSV with '#' lines."""
    lines = pathlib.Path(path).read_text().splitlines()
    meta = [x for x in lines if x.startswith("#")]
    rest = [x for x in lines if not x.startswith("#")]
    return meta, rest[0], rest[1:]


def untimed(path):
    """The file's text with the time_s cells blanked."""
    meta, header, rows = parts(path)
    names = header.split(",")
    t = names.index("time_s") if "time_s" in names else None
    out = []
    for r in rows:
        cells = r.split(",")
        if t is not None:
            cells[t] = ""
        out.append(",".join(cells))
    return "\n".join(meta + [header] + out)


def shards(tool, args, n, stem):
    for k in range(1, n + 1):
        run(tool, *args, "--shard", f"{k}/{n}", "--out", f"{stem}{k}.csv", "--quiet")
    return [f"{stem}{k}.csv" for k in range(1, n + 1)]


if case == "shards_design":
    run(DESIGN, *DESIGN_ARGS, "--threads", "2", "--quiet", "--out", "single.csv")
    # The near-duplicates a single run drops are kept by a shard: compare with every restart, each
    # run on its own (--restart K, the documented equivalent of design K of a batch).
    files = shards(DESIGN, DESIGN_ARGS, 3, "shard")
    singles = {}
    for d in range(1, 9):
        out = run(DESIGN, *DESIGN_ARGS, "--restart", str(d), "--quiet").stdout.splitlines()
        singles[d] = out[1]
    for k, f in enumerate(files, 1):
        _, header, rows = parts(f)
        got = [int(r.split(",")[0]) for r in rows]
        check(got == [d for d in range(1, 9) if (d - 1) % 3 == k - 1],
              f"shard {k}/3 holds designs {got}")
        t = header.split(",").index("time_s")
        for r in rows:
            d = int(r.split(",")[0])
            a, b = r.split(","), singles[d].split(",")
            a[t] = b[t] = ""
            check(a == b, f"shard {k}/3 design {d} is the single run's row")
    run(MERGE, "merged.csv", *reversed(files), "--quiet")
    check(untimed("merged.csv") == untimed("single.csv"),
          "ftk_merge of 3 shards = one process's --out (time_s aside)")
    meta, _, rows = parts("single.csv")
    check(meta[0].startswith("# ftk_design ") and "# seed: 5" in meta and "# restarts: 8" in meta,
          "the --out file starts with the run's '#' metadata")
elif case == "shards_map":
    run(MAP, *MAP_ARGS, "--threads", "2", "--quiet", "--out", "single.csv",
        "--summary", "single_summary.csv")
    files = shards(MAP, MAP_ARGS, 3, "shard")
    single_rows = {int(r.split(",")[0]): r for r in parts("single.csv")[2]}
    for k, f in enumerate(files, 1):
        rows = parts(f)[2]
        got = [int(r.split(",")[0]) for r in rows]
        want = [i for i in range(100) if (i // 16) % 3 == k - 1]
        check(got == want, f"shard {k}/3 holds the chunks c mod 3 = {k - 1} ({len(got)} rows)")
        check(all(single_rows[int(r.split(",")[0])] == r for r in rows),
              f"shard {k}/3's rows are the single run's")
    run(MERGE, "merged.csv", *files, "--summary", "merged_summary.csv", "--quiet")
    check(pathlib.Path("merged.csv").read_text() == pathlib.Path("single.csv").read_text(),
          "ftk_merge of 3 map shards = one process's --out, byte for byte")
    check(pathlib.Path("merged_summary.csv").read_text() ==
          pathlib.Path("single_summary.csv").read_text(),
          "the merged --summary = one process's --summary")
elif case in ("kill_design", "kill_map"):
    if case == "kill_design":
        tool, args = DESIGN, ["--dh", ARM, "--restarts", "12", "--max-evaluations", "300",
                              "--seed", "9", "--threads", "1"]
    else:
        tool, args = MAP, ["--dh", f"{baselines}/pa10.csv", "--around", "96", "--radius", "0.2",
                           "--ik-starts", "16", "--seed", "4", "--threads", "1"]
    run(tool, *args, "--shard", "1/1", "--quiet", "--out", "whole.csv")
    for f in ("killed.csv",):
        if pathlib.Path(f).exists():
            os.remove(f)
    p = subprocess.Popen([tool, *args, "--resume", "--quiet", "--out", "killed.csv"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    rows = 0
    while time.time() < deadline and p.poll() is None:
        try:
            rows = len(parts("killed.csv")[2])
        except (FileNotFoundError, IndexError):
            rows = 0
        if rows >= 1:
            break
        time.sleep(0.01)
    killed = p.poll() is None
    if killed:
        p.send_signal(signal.SIGKILL)
    p.wait()
    total = len(parts("whole.csv")[2])
    before = len(parts("killed.csv")[2])
    check(killed and 0 < before < total,
          f"killed with SIGKILL after {before} of {total} rows (whole rows only on disk)")
    run(tool, *args, "--resume", "--quiet", "--out", "killed.csv")
    check(untimed("killed.csv") == untimed("whole.csv"),
          "killed + --resume = an uninterrupted run (time_s aside)")
    # A write cut inside a row: the cut line is dropped and its restart or chunk run again.
    text = pathlib.Path("killed.csv").read_text()
    meta, header, rows = parts("killed.csv")
    keep = rows[: len(rows) // 2]
    pathlib.Path("killed.csv").write_text(
        "\n".join(meta + [header] + keep) + "\n" + rows[len(rows) // 2][:7])
    run(tool, *args, "--resume", "--quiet", "--out", "killed.csv")
    check(untimed("killed.csv") == untimed("whole.csv"),
          "a cut last line + --resume = an uninterrupted run (time_s aside)")
    # Resumed onto a complete file: nothing to do, the file unchanged.
    run(tool, *args, "--resume", "--quiet", "--out", "killed.csv")
    check(untimed("killed.csv") == untimed("whole.csv"), "--resume of a complete file keeps it")
elif case == "merge_errors":
    files = shards(DESIGN, DESIGN_ARGS, 3, "d")
    p = run(MERGE, "m.csv", files[0], files[2], rc=7)
    check("3 index(es) missing: 2, 5, 8" in p.stderr and not pathlib.Path("m.csv").exists(),
          f"a missing shard: exit 7, the designs named, nothing written ({p.stderr.strip()})")
    p = run(MERGE, "m.csv", *files, files[1], rc=7)
    check("index(es) twice: 2 (d2.csv line" in p.stderr, f"a shard twice: exit 7 ({p.stderr.strip()})")
    run(DESIGN, *DESIGN_ARGS[:-1], "6", "--shard", "2/3", "--out", "other.csv", "--quiet")
    p = run(MERGE, "m.csv", files[0], "other.csv", files[2], rc=3)
    check("other.csv:" in p.stderr and "'# seed: 6' differs from d1.csv's '# seed: 5'" in p.stderr,
          f"other parameters: exit 3, the line named ({p.stderr.strip()})")
    meta, header, rows = parts(files[1])
    pathlib.Path("header.csv").write_text(
        "\n".join(meta + [header.replace("status", "state")] + rows) + "\n")
    p = run(MERGE, "m.csv", files[0], "header.csv", files[2], rc=3)
    check("header.csv:" in p.stderr and "the header differs" in p.stderr,
          f"another header: exit 3 ({p.stderr.strip()})")
    pathlib.Path("cut.csv").write_text(pathlib.Path(files[1]).read_text()[:-5])
    p = run(MERGE, "m.csv", files[0], "cut.csv", files[2], rc=3)
    check("cut.csv" in p.stderr and "ends inside a row" in p.stderr,
          f"a cut row: exit 3 ({p.stderr.strip()})")
    p = run(DESIGN, *DESIGN_ARGS[:-1], "6", "--shard", "1/3", "--resume", "--out", files[0],
            "--quiet", rc=3)
    check("'# seed: 5' differs from this run's '# seed: 6'" in p.stderr,
          f"--resume onto another run's file: exit 3 ({p.stderr.strip()})")
    p = run(DESIGN, *DESIGN_ARGS, "--shard", "2/3", "--resume", "--out", files[0], "--quiet", rc=3)
    check("is not one of this run's" in p.stderr,
          f"--resume onto another shard's file: exit 3 ({p.stderr.strip()})")
    for f in files:
        run(MERGE, "ok.csv", *files, "--quiet")
    check(pathlib.Path("ok.csv").exists(), "the three shards merge")
else:
    sys.exit(f"unknown case {case}")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
