#!/usr/bin/env python3
"""Independent figures for the DH command-line tests (tests/apps/cli_tests.cmake).

Prints, for a standard-DH CSV table at joint angles Q (degrees; default: its theta_deg column),
what `ftk_analyze --kinematics-only --task TASK` prints: tool position, unit quaternion
(qw >= 0) and the singular values of the task rows of the geometric Jacobian, descending.
Computed in 50-digit arithmetic (mpmath) as the product of the 4x4 matrices
Rz(theta) Tz(d) Tx(a) Rx(alpha) of the rows, each built from its elementary factors, with the
Jacobian columns z_{i-1} x (p - o_{i-1}) and z_{i-1}: no ftk code, so the tests compare ftk
against something it did not produce. Tasks: position (rows x, y, z), orientation (the three
angular rows), pose (all six), planar (x, y).

    python3 tests/apps/dh_reference.py data/baselines/pa10.csv pose 10,-30,20,60,-45,15,5
"""
import sys

import mpmath as mp

from mp_report import print_pose_and_sigma

mp.mp.dps = 50


def rot(axis, q):
    c, s = mp.cos(q), mp.sin(q)
    T = mp.eye(4)
    i, j = {"x": (1, 2), "z": (0, 1)}[axis]
    T[i, i], T[i, j], T[j, i], T[j, j] = c, -s, s, c
    return T


def trans(axis, v):
    T = mp.eye(4)
    T["xyz".index(axis), 3] = v
    return T


def read_table(path):
    rows = []
    header = None
    for line in open(path, encoding="utf-8-sig"):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        cells = [c.strip() for c in line.split(",")]
        if header is None:
            header = cells
            continue
        rows.append(dict(zip(header, cells)))
    return rows


def main(path, task, q_deg=None):
    rows = read_table(path)
    if q_deg:
        q = [mp.mpf(v) for v in q_deg.split(",")]
    else:
        q = [mp.mpf(r["theta_deg"]) for r in rows]
    T = mp.eye(4)
    axes = []  # (z_{i-1}, o_{i-1}) in the base frame
    for r, qi in zip(rows, q):
        axes.append((T[0:3, 2], T[0:3, 3]))
        theta = mp.radians(qi + mp.mpf(r.get("offset_deg") or 0))
        T = (T * rot("z", theta) * trans("z", mp.mpf(r["d_m"])) * trans("x", mp.mpf(r["a_m"])) *
             rot("x", mp.radians(mp.mpf(r["alpha_deg"]))))
    p = T[0:3, 3]
    n = len(rows)
    J = mp.matrix(6, n)
    for i, (z, o) in enumerate(axes):
        d = p - o
        lin = [z[1] * d[2] - z[2] * d[1], z[2] * d[0] - z[0] * d[2], z[0] * d[1] - z[1] * d[0]]
        for k in range(3):
            J[k, i] = lin[k]
            J[k + 3, i] = z[k]
    task_rows = {"position": [0, 1, 2], "orientation": [3, 4, 5], "pose": list(range(6)),
                 "planar": [0, 1]}[task]
    Jt = mp.matrix(len(task_rows), n)
    for a, k in enumerate(task_rows):
        for i in range(n):
            Jt[a, i] = J[k, i]
    sigma = sorted(mp.svd_r(Jt, compute_uv=False), reverse=True)

    print_pose_and_sigma(T, p, sigma)


if __name__ == "__main__":
    main(*sys.argv[1:4])
