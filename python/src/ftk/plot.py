"""Figures of ftk's results (matplotlib).

Each function returns a :class:`matplotlib.figure.Figure` and never calls ``show()``: save it
with ``fig.savefig(...)``, or let Jupyter display it. The figures are made without pyplot (no
global state), unless you pass an ``ax`` of your own, in which case they draw into it and
return its figure.

- :func:`coverage` — one ring per joint: the arcs of its circle that the self-motion manifolds
  cover (``report.arcs``), with the percentage.
- :func:`manifold` — a trace projected onto two joints on the torus [-180°, 180°]², coloured
  by the condition number, singular points marked.
- :func:`arm` — the arm as a 3-D stick figure with its joint axes at a configuration.
- :func:`convergence` — a design run's best objective against evaluations (``design.history``).
- :func:`region` — a map's fraction over a slice of its grid, the fault-tolerant set outlined.

Joints are numbered from 0 in the arguments (as in ``report.ranges[i]``) and from 1 in the
labels (as in the CSV columns ``theta_1_deg``).
"""

from __future__ import annotations

import math
from typing import Optional, Sequence, Tuple

import numpy as np

try:
    import matplotlib
    from matplotlib.colors import LogNorm
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Wedge
    from matplotlib.ticker import FuncFormatter
except ImportError as e:  # pragma: no cover - the message is the point
    raise ImportError("ftk.plot needs matplotlib: pip install matplotlib") from e

from . import Design, Map, Report, Robot, Trace

__all__ = ["coverage", "manifold", "arm", "convergence", "region"]

# Colours: covered arcs, the uncovered rest of a ring, the configuration measured.
COVERED = "#2b7bba"
UNCOVERED = "#e3e3e3"
MARK = "#d62728"
# A map's cells that no IK start reached (region()).
UNREACHABLE = "#bdbdbd"


def _degrees(lo: float, hi: float) -> Tuple[float, float]:
    return math.degrees(lo), math.degrees(hi)


def coverage(report: Report, *, ncols: Optional[int] = None, title: Optional[str] = None,
             fig: Optional[Figure] = None) -> Figure:
    """One ring per joint showing which arcs of its circle the manifolds cover.

    Each ring is the joint's circle of angles (0° to the right, counter-clockwise positive),
    grey where no manifold of the location reaches and blue on the covered arcs A_i
    (``report.arcs[i]``, one wedge patch per arc); the red tick is the joint's angle at the
    configuration measured, and the centre gives |A_i| as a percentage of the full circle.
    The suptitle gives the size against the optimum.

    report: a measured :class:`ftk.Report` (``measure()``, ``Design.report``).
    ncols: rings per row (default: up to 4). title: the suptitle (default: the size).
    fig: draw into this figure instead of a new one.
    """
    if report.arcs is None:
        raise ValueError("coverage: the report has no measure (kinematics_only)")
    n = report.dof
    cols = ncols or min(n, 4)
    rows = math.ceil(n / cols)
    if fig is None:
        fig = Figure(figsize=(2.3 * cols, 2.45 * rows + 0.5), layout="constrained")
    width = 0.28  # of the ring, in units of its outer radius
    for i in range(n):
        ax = fig.add_subplot(rows, cols, i + 1)
        ax.set_aspect("equal")
        ax.set_xlim(-1.3, 1.3)
        ax.set_ylim(-1.3, 1.3)
        ax.axis("off")
        ring = Wedge((0, 0), 1.0, -180, 180, width=width, facecolor=UNCOVERED, edgecolor="none")
        ring.set_gid(f"ring-{i}")
        ax.add_patch(ring)
        for k, (lo, hi) in enumerate(report.arcs[i]):
            t1, t2 = _degrees(lo, hi)
            arc = Wedge((0, 0), 1.0, t1, t2, width=width, facecolor=COVERED, edgecolor="none")
            arc.set_gid(f"arc-{i}-{k}")
            ax.add_patch(arc)
        for deg in (0, 90, 180, 270):  # quarter ticks outside the ring
            c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
            ax.plot([1.02 * c, 1.1 * c], [1.02 * s, 1.1 * s], color="0.45", lw=0.8)
        c, s = math.cos(report.q[i]), math.sin(report.q[i])
        ax.plot([(1 - width - 0.06) * c, 1.06 * c], [(1 - width - 0.06) * s, 1.06 * s],
                color=MARK, lw=1.6, solid_capstyle="butt", gid=f"q-{i}")
        percent = 100 * report.ranges[i] / (2 * math.pi)
        ax.text(0, 0.08, f"joint {i + 1}", ha="center", va="center", fontsize=9)
        ax.text(0, -0.18, f"{percent:.0f} %", ha="center", va="center", fontsize=11,
                fontweight="bold", gid=f"percent-{i}")
    if title is None:
        title = (f"size {report.size:.2f} of {report.optimal_size:.2f} rad "
                 f"({100 * report.fraction:.1f} %), {report.manifolds} manifold"
                 f"{'s' if report.manifolds != 1 else ''}")
    fig.suptitle(title, fontsize=11)
    return fig


def manifold(trace: Trace, joints: Sequence[int] = (0, 1), *, ax=None,
             cmap: str = "viridis", cond_range: Optional[Tuple[float, float]] = None,
             markersize: float = 3.0) -> Figure:
    """A trace projected onto two joints, on the torus [-180°, 180°]².

    Every row of the trace (``trace.theta[:, joints]``, in degrees) is one point, coloured by
    the condition number of the task Jacobian there (logarithmic scale from the smallest to at
    most 100 times that; ``cond_range=(lo, hi)`` sets the limits). Rows where the Jacobian is singular (infinite condition number) are
    black dots, and the singular points the tracer met (``trace.report``'s
    ``singular_configurations``) red crosses. The axes wrap: a manifold leaving at 180° comes
    back at -180°.

    joints: the two joints (0-based) on the horizontal and vertical axis.
    ax: draw into this Axes instead of a new figure.
    """
    i, j = (int(joints[0]), int(joints[1]))
    n = trace.theta.shape[1]
    if not (0 <= i < n and 0 <= j < n) or i == j:
        raise ValueError(f"manifold: joints must be two different indices in 0..{n - 1}")
    if ax is None:
        fig = Figure(figsize=(5.2, 4.4), layout="constrained")
        ax = fig.add_subplot()
    fig = ax.figure
    deg = np.degrees(trace.theta[:, [i, j]])
    regular = np.isfinite(trace.cond)
    if regular.any():
        c = trace.cond[regular]
        if cond_range:
            lo, hi = cond_range
        else:  # near a singular point cond grows without bound: keep the scale readable
            lo = max(1.0, float(c.min()))
            hi = max(min(float(c.max()), 100 * lo), 1.01 * lo)
        points = ax.scatter(deg[regular, 0], deg[regular, 1], c=c, s=markersize, cmap=cmap,
                            norm=LogNorm(vmin=lo, vmax=hi), linewidths=0, gid="samples")
        bar = fig.colorbar(points, ax=ax, label="condition number of J", shrink=0.85,
                           extend="max" if c.max() > hi else "neither")
        # Plain numbers (2, 5, 10, not 2×10⁰); over more than a decade only 2 and 5 between.
        def minor(v, _):
            mantissa = round(v / 10 ** math.floor(math.log10(v)), 6)
            return f"{v:g}" if hi / lo < 10 or mantissa in (2, 5) else ""

        bar.ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        bar.ax.yaxis.set_minor_formatter(FuncFormatter(minor))
    if (~regular).any():
        ax.scatter(deg[~regular, 0], deg[~regular, 1], color="black", s=markersize,
                   linewidths=0, gid="singular-samples")
    sp = trace.report.singular_configurations
    if len(sp):
        ax.scatter(np.degrees(sp[:, i]), np.degrees(sp[:, j]), marker="x", color=MARK,
                   s=40, linewidths=1.5, gid="singular-points", label="singular points",
                   zorder=3)
        ax.legend(loc="upper right", fontsize=8, framealpha=0.8)
    ax.set_xlim(-180, 180)
    ax.set_ylim(-180, 180)
    ax.set_aspect("equal")
    ticks = [-180, -90, 0, 90, 180]
    ax.set_xticks(ticks)
    ax.set_yticks(ticks)
    ax.grid(True, color="0.85", lw=0.6)
    ax.set_xlabel(f"θ{i + 1} [deg]")
    ax.set_ylabel(f"θ{j + 1} [deg]")
    r = trace.report
    if r.size is not None:
        ax.set_title(f"{len(trace)} samples, {r.manifolds} manifold"
                     f"{'s' if r.manifolds != 1 else ''}; size {r.size:.2f} rad", fontsize=10)
    return fig


def arm(robot: Robot, q=None, *, ax=None, axis_length: Optional[float] = None,
        elev: float = 25.0, azim: float = -60.0) -> Figure:
    """The arm at configuration q [rad] (default: its configuration) as a 3-D stick figure.

    The links join the origins of the DH frames base, 1, ..., n and the tool point
    (``robot.frames(q)``, ``robot.fk(q)``); each joint's axis is drawn as a short red segment
    through its point (``robot.joint_axes(q)``), the base as a square and the tool as a
    triangle. The axes have equal scale.

    axis_length: length of the drawn joint axes [m] (default: a fifth of the arm's reach).
    ax: a 3-D Axes to draw into. elev, azim: the view.
    """
    frames = robot.frames(q)
    tool = robot.fk(q)[:3, 3]
    axes, origins = robot.joint_axes(q)
    points = np.vstack([frames[:, :3, 3], tool])
    reach = float(np.max(np.linalg.norm(points - points[0], axis=1)))
    span = max(reach, 1e-3)
    length = axis_length if axis_length is not None else 0.2 * span
    if ax is None:
        fig = Figure(figsize=(5.2, 5.0), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    fig = ax.figure
    ax.plot(points[:, 0], points[:, 1], points[:, 2], color="0.2", lw=2.5, marker="o",
            markersize=4, gid="links")
    for k in range(robot.dof):
        a = origins[k] - 0.5 * length * axes[k]
        b = origins[k] + 0.5 * length * axes[k]
        ax.plot([a[0], b[0]], [a[1], b[1]], [a[2], b[2]], color=MARK, lw=2, gid=f"axis-{k}")
    ax.scatter(*points[0], marker="s", s=60, color="0.3", gid="base")
    ax.scatter(*tool, marker="^", s=60, color=COVERED, gid="tool")
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    half = 0.5 * max(np.ptp(points, axis=0).max(), length) + 0.1 * span
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.view_init(elev=elev, azim=azim)
    qd = np.degrees(robot.configuration if q is None else np.asarray(q, dtype=float))
    ax.set_title("q = (" + ", ".join(f"{x:.1f}" for x in qd) + ")°", fontsize=9)
    return fig


def convergence(design: Design, *, ax=None, title: Optional[str] = None,
                ylabel: str = "objective: size [rad]", values: bool = True) -> Figure:
    """A design run's convergence: the best objective so far against the evaluations.

    The line (a step after each evaluation) is ``design.history.best`` against
    ``design.history.evaluation``; a marker sits at each improvement (``history.improved``),
    the dashed line is the optimum, and with ``values`` every evaluation's own value
    (``history.value``) is a small grey dot, which shows how noisy the objective is (eq. 7 at
    redundancy >= 2). Evaluations that reached no singularity have no value and no dot.

    design: a :class:`ftk.Design` of ``ftk.design()``. ylabel: the objective's name (the
    designer maximizes the size unless told otherwise). ax: draw into this Axes.
    """
    h = design.history
    if len(h) == 0:
        raise ValueError("convergence: the design has no history (not-redundant, or no evaluation)")
    if ax is None:
        fig = Figure(figsize=(5.6, 3.8), layout="constrained")
        ax = fig.add_subplot()
    fig = ax.figure
    x = np.asarray(h.evaluation, dtype=float)
    if values:
        measured = np.isfinite(h.value)
        ax.scatter(x[measured], h.value[measured], s=4, color="0.6", linewidths=0,
                   label="evaluated", gid="values", zorder=1)
    ax.plot(x, h.best, drawstyle="steps-post", color=COVERED, lw=1.8, label="best so far",
            gid="best", zorder=2)
    up = np.asarray(h.improved, dtype=bool)
    ax.scatter(x[up], h.best[up], s=18, color=COVERED, edgecolors="white", linewidths=0.5,
               label="improvement", gid="improvements", zorder=3)
    ax.axhline(design.optimal_size, color=MARK, lw=1, ls="--", label="optimum", gid="optimum")
    ax.set_xlim(0, max(x[-1], 1) * 1.02)
    ax.set_xlabel("evaluation")
    ax.set_ylabel(ylabel)
    ax.grid(True, color="0.9", lw=0.6)
    ax.legend(loc="lower right", fontsize=8, framealpha=0.85)
    if title is None:
        best = h.best[-1]
        title = (f"design {design.design} ({design.status}): best "
                 + (f"{best:.3f}" if np.isfinite(best) else "none")
                 + f" of {design.optimal_size:.3f} after {len(h)} evaluations")
    ax.set_title(title, fontsize=10)
    return fig


_AXES = "xyz"


def _slice_plane(shape: Sequence[int], plane: Optional[str]) -> Tuple[int, int]:
    """The grid axes (horizontal, vertical) of the slice: `plane` ('xy', 'xz', 'yz'), or by
    default the first two axes with more than one point (xy when fewer than two have)."""
    if plane is None:
        wide = [k for k, c in enumerate(shape) if c > 1]
        return (wide[0], wide[1]) if len(wide) >= 2 else (0, 1)
    if plane not in ("xy", "xz", "yz") or _AXES.index(plane[1]) >= len(shape):
        choices = "'xy'" if len(shape) == 2 else "'xy', 'xz' or 'yz'"
        raise ValueError(f"region: plane must be {choices}, got {plane!r}")
    return _AXES.index(plane[0]), _AXES.index(plane[1])


def region(map: Map, *, plane: Optional[str] = None, index: Optional[int] = None, ax=None,
           cmap: str = "viridis", title: Optional[str] = None) -> Figure:
    """A map's fraction (size / optimum) over one slice of its grid, as a heat map.

    Each cell is one grid location, coloured by ``map.fraction`` (0 to 1); cells that no IK
    start reached are grey (no figure). The fault-tolerant set (``map.fault_tolerant``:
    fraction >= 1 - ``map.tolerance``) is outlined in red: the contour of the fraction at that
    threshold, the slice bordered by cells of fraction 0 so that the outline closes at its
    edges.

    map: a :class:`ftk.Map` of ``ftk.map(grid=...)``. plane: 'xy', 'xz' or 'yz' for a 3-D grid
    (default: the first two axes with more than one point); index: the slice's point on the
    third axis, from 0 (default: the middle one). ax: draw into this Axes.
    """
    if map.grid is None:
        raise ValueError("region: the map is not of a grid (map(grid=...))")
    shape = list(map.grid_shape)
    h, v = _slice_plane(shape, plane)
    rest = [k for k in range(len(shape)) if k not in (h, v)]
    # Location ix + NX*(iy + NY*iz): as an array [iz, iy, ix] (C order, reversed axes).
    cube = lambda a: np.asarray(a).reshape(shape[::-1])  # noqa: E731
    if rest:
        (w,) = rest
        k = shape[w] // 2 if index is None else int(index)
        if not 0 <= k < shape[w]:
            raise ValueError(f"region: index must lie in 0..{shape[w] - 1}")
    else:
        w, k = None, None
        if index not in (None, 0):
            raise ValueError("region: a 2-D grid has no index")

    def cut(a):  # the slice as [vertical, horizontal]
        c = cube(a)
        if w is not None:
            c = np.take(c, k, axis=len(shape) - 1 - w)
        # c's axes are the remaining grid axes in reverse order: v before h when v > h.
        return c if v > h else c.T

    frac = cut(map.fraction)
    reach = cut(map.reachable)
    tolerant = cut(map.fault_tolerant)
    axes = map.grid
    lo_h, hi_h, n_h = axes[h]
    lo_v, hi_v, n_v = axes[v]
    step = [(hi - lo) / (n - 1) if n > 1 else 0.0 for lo, hi, n in axes]
    fallback = max([s for s in step if s > 0], default=0.1)
    half_h = 0.5 * (step[h] or fallback)
    half_v = 0.5 * (step[v] or fallback)
    if ax is None:
        fig = Figure(figsize=(5.6, 4.6), layout="constrained")
        ax = fig.add_subplot()
    fig = ax.figure
    colours = matplotlib.colormaps[cmap].with_extremes(bad=UNREACHABLE)
    image = ax.imshow(np.ma.masked_invalid(frac), origin="lower", cmap=colours, vmin=0, vmax=1,
                      extent=(lo_h - half_h, hi_h + half_h, lo_v - half_v, hi_v + half_v),
                      interpolation="nearest", aspect="equal", gid="fraction")
    fig.colorbar(image, ax=ax, label="size / optimum", shrink=0.85)
    threshold = 1 - map.tolerance
    if tolerant.any():
        cx = np.linspace(lo_h, hi_h, n_h) if n_h > 1 else np.array([lo_h])
        cy = np.linspace(lo_v, hi_v, n_v) if n_v > 1 else np.array([lo_v])
        # A border of cells of fraction 0 one step outside closes the outline at the edges.
        px = np.concatenate([[cx[0] - 2 * half_h], cx, [cx[-1] + 2 * half_h]])
        py = np.concatenate([[cy[0] - 2 * half_v], cy, [cy[-1] + 2 * half_v]])
        padded = np.zeros((len(py), len(px)))
        padded[1:-1, 1:-1] = np.where(np.isfinite(frac), frac, 0.0)
        outline = ax.contour(px, py, padded, levels=[threshold], colors=[MARK], linewidths=1.6)
        outline.set_gid("fault-tolerant")
    ax.set_xlim(lo_h - half_h, hi_h + half_h)
    ax.set_ylim(lo_v - half_v, hi_v + half_v)
    ax.set_xlabel(f"{_AXES[h]} [m]")
    ax.set_ylabel(f"{_AXES[v]} [m]")
    label = f"fault tolerant (≥ {100 * threshold:g} %)"
    handles = [Line2D([], [], color=MARK, lw=1.6, label=label)]
    if not reach.all():
        handles.append(Patch(facecolor=UNREACHABLE, label="unreachable"))
    ax.legend(handles=handles, loc="upper right", fontsize=8, framealpha=0.85)
    if title is None:
        where = ""
        if w is not None:
            lo_w, hi_w, n_w = axes[w]
            at = lo_w + step[w] * k if n_w > 1 else lo_w
            where = f" at {_AXES[w]} = {at:.3g} m"
        title = (f"{_AXES[h]}{_AXES[v]} slice{where}: {int(tolerant.sum())} of "
                 f"{int(reach.sum())} reachable cells fault tolerant")
    ax.set_title(title, fontsize=10)
    return fig
