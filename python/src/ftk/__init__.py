"""ftk: design of optimally fault-tolerant redundant manipulators.

Measure how much of each joint's circle the self-motion manifolds of a location cover (the
size, docs/theory.md §1), trace the manifolds, drive an arm to a singularity and design arms
whose manifolds cover every circle, with numpy arrays in and out::

    import ftk
    pa10 = ftk.Robot.from_dh("data/baselines/pa10.csv")
    report = ftk.measure(pa10)          # at the table's configuration
    report.size, report.ranges          # 35.90 rad, per-joint ranges [rad]

:func:`map` measures a whole region of locations (a grid, a file, a ball, random samples)
and :func:`design` records each run's history (``Design.history``).

Angles in arrays are radians and lengths metres; arguments named ``..._deg`` take degrees.
Long calls release the GIL, and Ctrl-C interrupts them (KeyboardInterrupt). Bad files raise
:class:`ParseError` (with ``file``, ``line``, ``column``, ``reason``), impossible arguments
:class:`InvalidArgument`; both are ValueErrors. Figures: :mod:`ftk.plot` (matplotlib).
"""

from ._ftk import (
    HAVE_NLOPT,
    HAVE_URDF,
    Design,
    History,
    InvalidArgument,
    Map,
    ParseError,
    RegionSummary,
    Report,
    Robot,
    Singularity,
    Trace,
    __version__,
    design,
    find_singularity,
    map,
    measure,
    trace,
)

__all__ = [
    "HAVE_NLOPT",
    "HAVE_URDF",
    "Design",
    "History",
    "InvalidArgument",
    "Map",
    "ParseError",
    "RegionSummary",
    "Report",
    "Robot",
    "Singularity",
    "Trace",
    "__version__",
    "design",
    "find_singularity",
    # not "map": `from ftk import *` would hide the builtin; call it as ftk.map
    "measure",
    "trace",
]
