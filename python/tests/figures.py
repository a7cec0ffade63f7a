"""The figures of the image comparisons, made the same way by the test
(test_plot.py) and by the script that writes the committed PNGs
(python/scripts/make_test_images.py): matplotlib's default style, Agg, a fixed size and dpi."""

import contextlib
import pathlib

import matplotlib
import matplotlib.style

import ftk
import ftk.plot

BASELINES = pathlib.Path(__file__).resolve().parents[2] / "data" / "baselines"
TEST_DATA = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data"
IMAGES = pathlib.Path(__file__).resolve().parent / "baseline_images"
DPI = 60
# RMS difference (0-255 per channel) that compare_images accepts. Measured on coverage_4dof:
# one arc turned by 1° gives 1.35, by 2° 2.29, by 5° 3.94; the exact angles are the content
# tests' (test_plot.py), this one catches a figure that looks different.
TOLERANCE = 2.0


@contextlib.contextmanager
def fixed_style():
    with matplotlib.style.context("default"), matplotlib.rc_context(
            {"font.family": "DejaVu Sans", "svg.hashsalt": "ftk"}):
        yield


def _robot(name):
    return ftk.Robot.from_dh(BASELINES / f"{name}.csv")


def coverage_4dof():
    return ftk.plot.coverage(ftk.measure(_robot("4dof")))


def manifold_pa10():
    return ftk.plot.manifold(ftk.trace(_robot("pa10")), joints=(4, 5))


def arm_4dof():
    return ftk.plot.arm(_robot("4dof"))


def convergence_4dof():
    (d,) = ftk.design(_robot("4dof"))
    return ftk.plot.convergence(d)


def region_map():
    """The 4-joint arm over a 9 x 9 grid of its z = 0.5 m plane, 12 m across: the corners are
    beyond its reach (the links add up to 6.2 m), and with tau = 0.5 part of the rest is fault
    tolerant. Cheap: few IK starts per location."""
    return ftk.map(_robot("4dof"), grid="-6:6:9,-6:6:9,0.5:0.5:1", tolerance=0.5, ik_starts=4,
                   warm_starts=2)


def region_4dof():
    return ftk.plot.region(region_map())


FIGURES = {"coverage_4dof": coverage_4dof, "manifold_pa10": manifold_pa10, "arm_4dof": arm_4dof,
           "convergence_4dof": convergence_4dof, "region_4dof": region_4dof}


def render(name, path):
    with fixed_style():
        FIGURES[name]().savefig(path, dpi=DPI)
