#!/usr/bin/env python3
"""Writes the figures the README shows (docs/img/), from the installed package:

    python python/scripts/make_docs_images.py

pa10_coverage.png  the PA-10 at its table configuration: which arcs of each joint's circle
                   its self-motion manifolds cover (docs/theory.md §4: 35.90 of 43.98 rad)
4dof_manifold.png  the 4-joint arm's manifolds at its table configuration, projected onto
                   joints 1 and 4, coloured by the condition number
"""

import pathlib

import matplotlib.style

import ftk
import ftk.plot

REPO = pathlib.Path(__file__).resolve().parents[2]
OUT = REPO / "docs" / "img"


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    baselines = REPO / "data" / "baselines"
    pa10 = ftk.Robot.from_dh(baselines / "pa10.csv")
    four = ftk.Robot.from_dh(baselines / "4dof.csv")
    with matplotlib.style.context("default"):
        figures = {
            "pa10_coverage.png": ftk.plot.coverage(ftk.measure(pa10)),
            "4dof_manifold.png": ftk.plot.manifold(ftk.trace(four), joints=(0, 3)),
        }
        for name, fig in figures.items():
            fig.savefig(OUT / name, dpi=90)
            print(OUT / name)


if __name__ == "__main__":
    main()
