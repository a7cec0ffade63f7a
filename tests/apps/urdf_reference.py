#!/usr/bin/env python3
"""Independent figures for the URDF command-line tests (tests/apps/cli_tests.cmake).

Prints, for the chain from BASE to TIP of a URDF at joint angles Q (degrees), what
`ftk_analyze --kinematics-only` prints: tool position, unit quaternion (qw >= 0) and the
singular values of the 6 x n geometric Jacobian, descending. Computed straight from the URDF's
<origin> and <axis> elements in 50-digit arithmetic (mpmath), with no DH conversion and no ftk
code, so the tests compare ftk against something it did not produce.

    python3 tests/apps/urdf_reference.py data/robots/kuka_iiwa7.urdf world tcp 20,-35,...
"""
import sys
import xml.etree.ElementTree as ET

import mpmath as mp

from mp_report import print_pose_and_sigma

mp.mp.dps = 50


def rot_axis(u, q):
    """Rotation by q about the unit vector u (Rodrigues)."""
    x, y, z = u
    c, s = mp.cos(q), mp.sin(q)
    C = 1 - c
    return mp.matrix([[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
                      [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
                      [z * x * C - y * s, z * y * C + x * s, c + z * z * C]])


def transform(R, p):
    T = mp.eye(4)
    for i in range(3):
        for j in range(3):
            T[i, j] = R[i, j]
        T[i, 3] = p[i]
    return T


def origin(joint):
    """The joint's <origin>: translation, then R = Rz(yaw) Ry(pitch) Rx(roll)."""
    o = joint.find("origin")
    xyz = [mp.mpf(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
    rpy = [mp.mpf(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
    R = rot_axis((0, 0, 1), rpy[2]) * rot_axis((0, 1, 0), rpy[1]) * rot_axis((1, 0, 0), rpy[0])
    return transform(R, xyz)


def main(path, base, tip, q_deg):
    joints = {j.find("child").get("link"): j for j in ET.parse(path).getroot().findall("joint")}
    path_joints = []
    link = tip
    while link != base:
        j = joints[link]
        path_joints.append(j)
        link = j.find("parent").get("link")
    path_joints.reverse()
    q = [mp.radians(mp.mpf(v)) for v in q_deg.split(",")]

    T = mp.eye(4)
    axes = []  # (z, o) of every revolute joint in the base frame
    k = 0
    for j in path_joints:
        T = T * origin(j)
        if j.get("type") in ("revolute", "continuous"):
            a = [mp.mpf(v) for v in j.find("axis").get("xyz").split()]
            n = mp.sqrt(sum(v * v for v in a))
            a = [v / n for v in a]
            R = T[0:3, 0:3]
            axes.append((R * mp.matrix(a), T[0:3, 3]))
            T = T * transform(rot_axis(a, q[k]), [0, 0, 0])
            k += 1
    assert k == len(q), "one angle per revolute joint"
    p = T[0:3, 3]
    J = mp.matrix(6, k)
    for i, (z, o) in enumerate(axes):
        r = p - o
        lin = [z[1] * r[2] - z[2] * r[1], z[2] * r[0] - z[0] * r[2], z[0] * r[1] - z[1] * r[0]]
        for row in range(3):
            J[row, i] = lin[row]
            J[row + 3, i] = z[row]
    sigma = sorted(mp.svd_r(J, compute_uv=False), reverse=True)

    print_pose_and_sigma(T, p, sigma)


if __name__ == "__main__":
    main(*sys.argv[1:5])
