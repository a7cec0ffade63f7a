"""The lines both reference scripts print: the tool position, the unit quaternion of the tool
rotation (qw >= 0) and the task Jacobian's singular values, in the `name value` form the CLI
tests' expected figures were copied from (tests/apps/dh_reference.py, urdf_reference.py)."""
import mpmath as mp


def print_pose_and_sigma(T, p, sigma):
    """T: the 4 x 4 tool transform, p: its position, sigma: the singular values, descending."""
    R = T[0:3, 0:3]
    w = mp.sqrt(max(0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = mp.sqrt(max(0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2
    y = mp.sqrt(max(0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2
    z = mp.sqrt(max(0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2
    x = mp.sign(R[2, 1] - R[1, 2]) * x if x else x
    y = mp.sign(R[0, 2] - R[2, 0]) * y if y else y
    z = mp.sign(R[1, 0] - R[0, 1]) * z if z else z
    for name, v in [("x_m", p[0]), ("y_m", p[1]), ("z_m", p[2]), ("qw", w), ("qx", x), ("qy", y),
                    ("qz", z)] + [("sigma_%d" % (i + 1), s) for i, s in enumerate(sigma)]:
        print("%-8s %s" % (name, mp.nstr(v, 16)))
