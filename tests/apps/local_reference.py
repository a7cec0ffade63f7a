#!/usr/bin/env python3
"""Independent check of ftk_analyze's local fault-tolerance columns (docs/theory.md §6.2) on a
planar arm (every DH row with alpha = 0 and d = 0, task planar), for tests/apps/cli_tests.cmake.

    local_reference.py EXE --dh FILE [ARGS...]

runs `EXE --dh FILE ARGS... --trace T --quiet`, then recomputes, without ftk code, at every row
of the trace: the planar Jacobian from the link angles (column i = (-(y - y_i), x - x_i), (x_i,
y_i) the origin of joint i) and min_i rho_i from the determinant formula
rho_i^2 = det(iJ iJ^T) / det(J J^T), the determinants of 2 x k matrices by Cauchy-Binet (the sum
of the squared 2 x 2 minors). It requires:
  - the trace's rel_manipulability equal to it (1e-9, or its square to 1e-12, since both sides
    compute rho_i^2 by a difference; 1e-5 and 1e-8 within sigma_m/sigma_1 < 1e-4 of a
    singularity, where both lose digits), or empty only where J is (nearly) singular;
  - the row's rel_manipulability equal to the largest of them over the trace (1e-9), and to the
    value at the row's rel_manipulability_theta_i_deg (1e-9);
  - post_failure_sigma_min equal to min_i sigma_min(iJ) there, sigma_min of a 2 x k matrix A in
    closed form from the eigenvalues of A A^T (1e-9);
  - rel_manipulability_bound = sqrt(r/n);
  - for three joints (r = 1), the row's value within 0.02 below the maximum over the whole
    self-motion manifolds of the location (and not above it), found independently by their
    closed-form parametrization: the last link's direction phi sweeps the circle, the wrist
    w = p - l3 (cos phi, sin phi) and the two elbow solutions of the first two links.
Prints one line "local: ..." and exits 0, or says what differs and exits 1.
"""
import csv
import io
import math
import os
import subprocess
import sys
import tempfile


def fail(msg):
    print("local_reference: FAIL: " + msg)
    sys.exit(1)


def read_planar_table(path):
    lengths, header = [], None
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            cells = [c.strip() for c in line.split(",")]
            if header is None:
                header = cells
                continue
            row = dict(zip(header, cells))
            if float(row["alpha_deg"]) != 0 or float(row["d_m"]) != 0:
                fail("%s: not a planar arm (alpha and d must be 0)" % path)
            if float(row.get("offset_deg", "0") or 0) != 0:
                fail("%s: offsets are not supported here" % path)
            lengths.append(float(row["a_m"]))
    return lengths


def jacobian(lengths, q):
    """Columns (-(y - y_i), x - x_i) of the tool point p, with (x_i, y_i) the origin of joint i."""
    origins, x, y, a = [], 0.0, 0.0, 0.0
    for l, qi in zip(lengths, q):
        origins.append((x, y))
        a += qi
        x += l * math.cos(a)
        y += l * math.sin(a)
    return [(-(y - oy), x - ox) for ox, oy in origins]


def gram_det(cols):
    """det(A A^T) of the 2 x k matrix with these columns (Cauchy-Binet)."""
    s = 0.0
    for j in range(len(cols)):
        for k in range(j + 1, len(cols)):
            minor = cols[j][0] * cols[k][1] - cols[j][1] * cols[k][0]
            s += minor * minor
    return s


def sigma(cols):
    """(sigma_max, sigma_min) of the 2 x k matrix with these columns: the eigenvalues of A A^T."""
    a = sum(c[0] * c[0] for c in cols)
    b = sum(c[0] * c[1] for c in cols)
    d = sum(c[1] * c[1] for c in cols)
    mean, diff = 0.5 * (a + d), math.hypot(0.5 * (a - d), b)
    return math.sqrt(mean + diff), math.sqrt(max(mean - diff, 0.0))


def local(lengths, q):
    """(min_i rho_i, min_i sigma_min(iJ), sigma_min/sigma_max of J); rho None where singular."""
    J = jacobian(lengths, q)
    s1, s2 = sigma(J)
    ratio = s2 / s1 if s1 > 0 else 0.0
    if ratio <= 1e-9:
        return None, None, ratio
    den = gram_det(J)
    rho = min(math.sqrt(max(gram_det(J[:i] + J[i + 1:]) / den, 0.0)) for i in range(len(J)))
    post = min(sigma(J[:i] + J[i + 1:])[1] for i in range(len(J)))
    return rho, post, ratio


def manifold_maximum(lengths, q, coarse=20000, fine=20000):
    """max of min_i rho_i over every configuration of a planar 3-link arm reaching f(q): the
    last link's direction phi on a grid of the circle, then a finer grid around the best."""
    l1, l2, l3 = lengths
    a, x, y = 0.0, 0.0, 0.0
    for l, qi in zip(lengths, q):
        a += qi
        x += l * math.cos(a)
        y += l * math.sin(a)

    def at(phi, sign):
        wx, wy = x - l3 * math.cos(phi), y - l3 * math.sin(phi)
        c2 = (wx * wx + wy * wy - l1 * l1 - l2 * l2) / (2 * l1 * l2)
        if abs(c2) > 1:
            return None
        q2 = sign * math.acos(c2)
        q1 = math.atan2(wy, wx) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2))
        return local(lengths, (q1, q2, phi - q1 - q2))[0]

    h = 2 * math.pi / coarse
    best, where = -1.0, None
    for k in range(coarse):
        for sign in (1, -1):
            rho = at(k * h, sign)
            if rho is not None and rho > best:
                best, where = rho, (k * h, sign)
    phi0, sign = where
    for k in range(fine + 1):
        rho = at(phi0 - 2 * h + 4 * h * k / fine, sign)
        if rho is not None and rho > best:
            best = rho
    return best


def main():
    if len(sys.argv) < 4 or sys.argv[2] != "--dh":
        fail("usage: local_reference.py EXE --dh FILE [ARGS...]")
    exe, table = sys.argv[1], sys.argv[3]
    lengths = read_planar_table(table)
    n = len(lengths)
    with tempfile.TemporaryDirectory() as tmp:
        trace_path = os.path.join(tmp, "trace.csv")
        run = subprocess.run([exe] + sys.argv[2:] + ["--trace", trace_path, "--quiet"],
                             capture_output=True, text=True)
        if run.returncode != 0:
            fail("ftk_analyze exited %d: %s" % (run.returncode, run.stderr))
        with open(trace_path) as f:
            trace = list(csv.DictReader(f))
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    if len(rows) != 1:
        fail("expected one row, got %d" % len(rows))
    row = rows[0]
    best, compared = None, 0
    for number, t in enumerate(trace, start=2):
        q = [math.radians(float(t["theta_%d_deg" % (i + 1)])) for i in range(n)]
        rho, _, ratio = local(lengths, q)
        cell = t["rel_manipulability"]
        if cell == "":
            if rho is not None and ratio > 1e-6:
                fail("trace line %d: rel_manipulability empty where J is regular "
                     "(sigma ratio %.3g, rho %.17g)" % (number, ratio, rho))
            continue
        if rho is None:
            fail("trace line %d: rel_manipulability %s where J is singular" % (number, cell))
        # Near a singular point both sides lose digits (~1e-16 / ratio): a looser check there.
        # Both compute rho_i^2 (a difference of near-equal numbers for a tiny rho_i): compare
        # the squares too, to 1e-12.
        tol = 1e-9 if ratio > 1e-4 else 1e-5
        if abs(float(cell) - rho) > tol and abs(float(cell) ** 2 - rho ** 2) > 1e-3 * tol:
            fail("trace line %d: rel_manipulability %s, closed form %.17g" % (number, cell, rho))
        compared += 1
        best = rho if best is None else max(best, rho)
    if best is None:
        fail("no trace row has a rel_manipulability")
    value = float(row["rel_manipulability"])
    if abs(value - best) > 1e-9:
        fail("rel_manipulability %.17g, the largest over the trace %.17g" % (value, best))
    q = [math.radians(float(row["rel_manipulability_theta_%d_deg" % (i + 1)])) for i in range(n)]
    rho, post, _ = local(lengths, q)
    if rho is None or abs(rho - value) > 1e-9:
        fail("rel_manipulability %.17g, closed form at its configuration %r" % (value, rho))
    if abs(float(row["post_failure_sigma_min"]) - post) > 1e-9:
        fail("post_failure_sigma_min %s, closed form %.17g" % (row["post_failure_sigma_min"], post))
    bound = math.sqrt((n - 2) / n)
    if abs(float(row["rel_manipulability_bound"]) - bound) > 1e-15:
        fail("rel_manipulability_bound %s, sqrt(r/n) = %.17g" % (row["rel_manipulability_bound"],
                                                                 bound))
    message = "local: %d trace rows agree; rel_manipulability %.6f, post_failure_sigma_min %.6f" % (
        compared, value, post)
    if n == 3:
        q0 = [math.radians(float(row["theta_%d_deg" % (i + 1)])) for i in range(n)]
        top = manifold_maximum(lengths, q0)
        if not (top - 0.02 <= value <= top + 1e-9):
            fail("rel_manipulability %.17g, the manifolds' maximum %.17g" % (value, top))
        message += "; the manifolds' maximum %.6f" % top
    print(message)


if __name__ == "__main__":
    main()
