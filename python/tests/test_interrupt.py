"""Ctrl-C interrupts a long call: SIGINT to a process running a long design makes it raise
KeyboardInterrupt within about a second, not when the design would have ended."""

import signal
import subprocess
import sys
import time

from conftest import BASELINES

# A design that runs for minutes: the 8-joint arm by coordinate ascent on the union measure,
# several restarts (README, "Benchmarks": the 8-joint coordinate ascent is the slow case).
LONG_DESIGN = f"""
import sys, ftk
robot = ftk.Robot.from_dh({str(BASELINES / "8dof.csv")!r})
print("started", flush=True)
try:
    ftk.design(robot, backend="coordinate", measure="union", restarts=8)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    raise
print("finished", flush=True)
"""


# Python raises KeyboardInterrupt on SIGINT only where it inherits SIGINT's default action; a
# shell without job control that runs a command in the background (`cmd &`, as some CI runners
# do) starts it with SIGINT ignored. The child takes the handler an interactive Python has.
DEFAULT_SIGINT = "import signal; signal.signal(signal.SIGINT, signal.default_int_handler)\n"


def run_and_interrupt(code, delay):
    p = subprocess.Popen([sys.executable, "-c", DEFAULT_SIGINT + code], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "started"
    time.sleep(delay)  # well inside the call
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    return time.monotonic() - sent, p.returncode, out, err


def test_sigint_stops_a_long_design():
    elapsed, code, out, err = run_and_interrupt(LONG_DESIGN, 1.0)
    assert "interrupted" in out and "finished" not in out
    assert "KeyboardInterrupt" in err
    assert code != 0
    assert elapsed < 1.5, f"took {elapsed:.2f} s to stop"


def test_sigint_stops_a_long_measure():
    code = f"""
import ftk
robot = ftk.Robot.from_dh({str(BASELINES / "4dof.csv")!r})
print("started", flush=True)
ftk.measure(robot, find_max=10**7)
print("finished", flush=True)
"""
    elapsed, rc, out, err = run_and_interrupt(code, 0.5)
    assert "finished" not in out and "KeyboardInterrupt" in err and rc != 0
    assert elapsed < 1.5, f"took {elapsed:.2f} s to stop"


def test_sigint_stops_a_long_map():
    # A PA-10 grid of 20^3 locations takes many minutes.
    code = f"""
import ftk
robot = ftk.Robot.from_dh({str(BASELINES / "pa10.csv")!r})
print("started", flush=True)
ftk.map(robot, grid="-1:1:20,-1:1:20,-1:1:20")
print("finished", flush=True)
"""
    elapsed, rc, out, err = run_and_interrupt(code, 0.5)
    assert "finished" not in out and "KeyboardInterrupt" in err and rc != 0
    assert elapsed < 1.5, f"took {elapsed:.2f} s to stop"
