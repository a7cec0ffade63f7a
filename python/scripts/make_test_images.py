#!/usr/bin/env python3
"""Writes the PNGs that python/tests/test_plot.py compares the figures with
(python/tests/baseline_images/NAME.png). Run it with the installed package after a change
that is meant to change a figure, look at the new images, and commit them:

    python python/scripts/make_test_images.py
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))

import figures  # noqa: E402

figures.IMAGES.mkdir(exist_ok=True)
for name in figures.FIGURES:
    path = figures.IMAGES / f"{name}.png"
    figures.render(name, path)
    print(path)
