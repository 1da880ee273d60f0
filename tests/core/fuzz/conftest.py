"""Property-based tests (hypothesis) of the core builders, spacing, least squares and every
reader (docs/methods.md#decision-fuzzing).

The oracle of every function: a valid result that passes through its constraints (least
squares: satisfies its normal equations), possibly with warnings, or a ``NurbsError``; any
other exception, a NaN/inf or an unwarned miss fails the test.  In the normal test run the
examples are derandomised (the same few thousand every run) with no deadline and no
example database; ``./run.sh fuzz`` runs many more, new each time
(``NURBS_WB_FUZZ_EXAMPLES``, ``NURBS_WB_FUZZ_RANDOM``).  Each example's outcome is counted
per function and printed as a table at the end (and written to ``NURBS_WB_FUZZ_TABLE``).
Every numpy ``RuntimeWarning`` (overflow, division by zero, invalid value) is an error
here: in FreeCAD it would be a meaningless red line in the Report view, and it usually
means a value went to inf or NaN on the way (docs/methods.md#decision-scale-safe).
"""
import collections
import os

import pytest

from nurbs_wb.errors import NurbsError

OUTCOMES = collections.defaultdict(collections.Counter)
#: the mark every fuzz test carries (a RuntimeWarning from the code under test fails it)
RUNTIME_WARNINGS_FAIL = pytest.mark.filterwarnings("error::RuntimeWarning")


def pytest_collection_modifyitems(config, items):
    here = os.path.dirname(os.path.abspath(__file__))
    for item in items:
        if os.path.dirname(os.path.abspath(str(item.fspath))) == here:
            item.add_marker(RUNTIME_WARNINGS_FAIL)


def record(function, call):
    """Run ``call()``; count its outcome for ``function``: ``ok``, ``ok, warned`` or the
    ``NurbsError`` subclass.  Returns the result, or None after a ``NurbsError``."""
    try:
        result = call()
    except NurbsError as exc:
        OUTCOMES[function][type(exc).__name__] += 1
        return None
    warned = bool(getattr(result[1], "warnings", None)) if isinstance(result, tuple) and \
        len(result) == 2 else False
    OUTCOMES[function]["ok, warned" if warned else "ok"] += 1
    return result


def outcome_table():
    """The outcome counts as a text table (one row per function)."""
    kinds = sorted({k for c in OUTCOMES.values() for k in c})
    head = ["function", "examples"] + kinds
    rows = [[f, str(sum(c.values()))] + [str(c.get(k, 0)) for k in kinds]
            for f, c in sorted(OUTCOMES.items())]
    widths = [max(len(r[i]) for r in [head] + rows) for i in range(len(head))]
    fmt = lambda r: "  ".join(x.rjust(w) if i else x.ljust(w)
                              for i, (x, w) in enumerate(zip(r, widths)))
    return "\n".join([fmt(head)] + [fmt(r) for r in rows])


def pytest_terminal_summary(terminalreporter):
    if not OUTCOMES:
        return
    table = outcome_table()
    terminalreporter.write_sep("-", "fuzz outcomes (examples per function and outcome)")
    terminalreporter.write_line(table)
    path = os.environ.get("NURBS_WB_FUZZ_TABLE")
    if path:
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(table + "\n")
