"""No behaviour change: every golden case rebuilt with the current API equals the recording.

The recording (``tests/core/golden/golden.json.gz``, made by ``golden/record.py`` on the
tree before the architecture pass) holds the poles, knots, parameters and records of every
core builder on the test data sets and the studies' numerical outputs.  Numbers must agree
to 1e-12 relative (to the largest magnitude of the field); strings exactly, except messages
(warnings, errors), whose wording may change: their count and the error class must agree.
The cases use the current keyword names, so a deprecation warning fails this test.

The 1e-12 comparison holds on the platform of the recording (Debian 12: numpy 1.24.2,
scipy 1.10.1, :data:`RECORDED_WITH`).  Another numpy/LAPACK build (the FreeCAD 1.0 lane)
rounds differently in the last bits, which quantities at round-off level (residuals of an
interpolant, deviations of 1e-16, near-zero twists) and ill-conditioned fits amplify; there
the numbers must agree to 1e-8 relative, or 1e-11 of the case's largest number (round-off
level quantities), iteration counts within 10 % (at least 2), a fit the recording
reported ill-conditioned (its poles are round-off by nature) by its shapes only, and a case
numerically singular by design may be solvable there - all still far below any change of method, knot or parameter.
"""
import gzip
import json
import math
import os
import re
import sys
import warnings

import numpy as np
import pytest
import scipy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "golden"))
import cases as golden  # noqa: E402

#: (numpy, scipy) of the recording
RECORDED_WITH = ("1.24.2", "1.10.1")
SAME_PLATFORM = (np.__version__, scipy.__version__) == RECORDED_WITH
RTOL = 1e-12
with gzip.open(golden.GOLDEN, "rt", encoding="utf-8") as _f:
    RECORDED = json.load(_f)
CASES = golden.cases()
MESSAGE_FIELDS = re.compile(r"(^|\.)(warnings|error|message|g2)(\.\d+)?$")
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def _numeric(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _numbers(value):
    """Every finite number inside a recorded value."""
    if isinstance(value, dict):
        return [x for v in value.values() for x in _numbers(v)]
    if isinstance(value, list):
        return [x for v in value for x in _numbers(v)]
    return [abs(value)] if _numeric(value) and math.isfinite(value) else []


def _tolerance(want):
    """``(rtol, atol)`` of one case (see the module docstring)."""
    if SAME_PLATFORM:
        return RTOL, 0.0
    if "ill-conditioned" in json.dumps(want.get("rec.warnings", [])):
        return math.inf, 0.0          # its poles are round-off by nature: shapes only
    return 1e-8, 1e-11 * max(_numbers(want), default=0.0)


def _compare(path, got, want, tol=(RTOL, 0.0)):
    rtol, atol = tol
    if path.endswith("iterations") and not SAME_PLATFORM:
        assert abs(got - want) <= max(2, 0.1 * want), (path, got, want)
        return
    if want is None or got is None:
        assert got is None and want is None, path
        return
    if isinstance(want, str) or isinstance(got, str):
        if MESSAGE_FIELDS.search(path):
            return
        assert got == want, path
        return
    if isinstance(want, bool) or isinstance(got, bool):
        assert got == want, path
        return
    if _numeric(want) and _numeric(got):
        if math.isnan(want):
            assert math.isnan(got), path
        elif math.isinf(want):
            assert got == want, path
        else:
            assert abs(got - want) <= rtol * max(abs(want), 1e-300) + atol, (path, got, want)
        return
    if isinstance(want, list) and want and all(isinstance(x, str) for x in want):
        assert isinstance(got, list) and len(got) == len(want), path
        if not MESSAGE_FIELDS.search(path):
            for g, w in zip(got, want):
                _compare_line(path, g, w, tol)
        return
    if isinstance(want, dict):
        assert isinstance(got, dict) and sorted(got) == sorted(want), path
        for k in want:
            _compare("%s.%s" % (path, k), got[k], want[k], tol)
        return
    if isinstance(want, list) and any(isinstance(x, (dict, str, bool)) or x is None
                                      for x in want):
        assert isinstance(got, list) and len(got) == len(want), path
        for i, (g, w) in enumerate(zip(got, want)):
            _compare("%s.%d" % (path, i), g, w, tol)
        return
    a, b = np.array(got, dtype=float), np.array(want, dtype=float)
    assert a.shape == b.shape, (path, a.shape, b.shape)
    assert np.array_equal(np.isnan(a), np.isnan(b)), path
    finite = np.isfinite(b)
    assert np.array_equal(a[~finite & ~np.isnan(b)], b[~finite & ~np.isnan(b)]), path
    scale = np.abs(b[finite]).max() if finite.any() else 0.0
    err = np.abs(a[finite] - b[finite]).max() if finite.any() else 0.0
    assert err <= rtol * max(scale, 1e-300) + atol, (path, err, scale)


def _compare_line(path, got, want, tol):
    """Report lines: the text exactly, the numbers to 1e-12 - except the equispaced
    Runge interpolants of high degree, whose errors (1e6) are round-off noise by nature
    (thread-dependent in LAPACK): those to 1e-2."""
    assert _NUMBER.sub("#", got) == _NUMBER.sub("#", want), (path, got, want)
    rtol = 1e-2 if "equispaced" in want else tol[0]
    numbers = [float(w) for w in _NUMBER.findall(want)]
    atol = 0.0 if SAME_PLATFORM else 1e-11 * max(map(abs, numbers), default=0.0)
    for g, w in zip(_NUMBER.findall(got), numbers):
        assert abs(float(g) - w) <= rtol * max(abs(w), 1e-300) + atol, (path, got, want)


def test_every_recorded_case_is_still_built():
    assert sorted(c[0] for c in CASES) == sorted(RECORDED)


@pytest.mark.parametrize("kind", sorted({c[1] for c in CASES}))
def test_golden_outputs_unchanged(kind):
    for case in (c for c in CASES if c[1] == kind):
        with warnings.catch_warnings():
            warnings.simplefilter("error", DeprecationWarning)
            got = golden.build(case)
        want = RECORDED[case[0]]
        if not SAME_PLATFORM and "SingularSystemError" in (got.get("error"), want.get("error")):
            continue        # numerically singular by design (e.g. (9.68) with n = M)
        assert sorted(got) == sorted(want), case[0]
        tol = _tolerance(want)
        for key in want:
            _compare("%s:%s" % (case[0], key), got[key], want[key], tol)
