"""No behaviour change: every golden case rebuilt with the current API equals the recording.

The recording (``tests/core/golden/golden.json.gz``, made by ``golden/record.py`` on the
tree before the architecture pass) holds the poles, knots, parameters and records of every
core builder on the test data sets and the studies' numerical outputs.  Numbers must agree
to 1e-12 relative (to the largest magnitude of the field); strings exactly, except messages
(warnings, errors), whose wording may change: their count and the error class must agree.
The cases use the current keyword names, so a deprecation warning fails this test.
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

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "golden"))
import cases as golden  # noqa: E402

RTOL = 1e-12
with gzip.open(golden.GOLDEN, "rt", encoding="utf-8") as _f:
    RECORDED = json.load(_f)
CASES = golden.cases()
MESSAGE_FIELDS = re.compile(r"(^|\.)(warnings|error|message|g2)(\.\d+)?$")
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def _numeric(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _compare(path, got, want):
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
            assert abs(got - want) <= RTOL * max(abs(want), 1e-300), (path, got, want)
        return
    if isinstance(want, list) and want and all(isinstance(x, str) for x in want):
        assert isinstance(got, list) and len(got) == len(want), path
        if not MESSAGE_FIELDS.search(path):
            for g, w in zip(got, want):
                _compare_line(path, g, w)
        return
    if isinstance(want, dict):
        assert isinstance(got, dict) and sorted(got) == sorted(want), path
        for k in want:
            _compare("%s.%s" % (path, k), got[k], want[k])
        return
    if isinstance(want, list) and any(isinstance(x, (dict, str, bool)) or x is None
                                      for x in want):
        assert isinstance(got, list) and len(got) == len(want), path
        for i, (g, w) in enumerate(zip(got, want)):
            _compare("%s.%d" % (path, i), g, w)
        return
    a, b = np.array(got, dtype=float), np.array(want, dtype=float)
    assert a.shape == b.shape, (path, a.shape, b.shape)
    assert np.array_equal(np.isnan(a), np.isnan(b)), path
    finite = np.isfinite(b)
    assert np.array_equal(a[~finite & ~np.isnan(b)], b[~finite & ~np.isnan(b)]), path
    scale = np.abs(b[finite]).max() if finite.any() else 0.0
    err = np.abs(a[finite] - b[finite]).max() if finite.any() else 0.0
    assert err <= RTOL * max(scale, 1e-300), (path, err, scale)


def _compare_line(path, got, want):
    """Report lines: the text exactly, the numbers to 1e-12 - except the equispaced
    Runge interpolants of high degree, whose errors (1e6) are round-off noise by nature
    (thread-dependent in LAPACK): those to 1e-2."""
    assert _NUMBER.sub("#", got) == _NUMBER.sub("#", want), (path, got, want)
    tol = 1e-2 if "equispaced" in want else RTOL
    for g, w in zip(_NUMBER.findall(got), _NUMBER.findall(want)):
        assert abs(float(g) - float(w)) <= tol * max(abs(float(w)), 1e-300), (path, got, want)


def test_every_recorded_case_is_still_built():
    assert sorted(c[0] for c in CASES) == sorted(RECORDED)


@pytest.mark.parametrize("kind", sorted({c[1] for c in CASES}))
def test_golden_outputs_unchanged(kind):
    for case in (c for c in CASES if c[1] == kind):
        with warnings.catch_warnings():
            warnings.simplefilter("error", DeprecationWarning)
            got = golden.build(case)
        want = RECORDED[case[0]]
        assert sorted(got) == sorted(want), case[0]
        for key in want:
            _compare("%s:%s" % (case[0], key), got[key], want[key])
