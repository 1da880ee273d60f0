"""G1/G2 ends of a tolerance fit on noisy data, the end vectors taken from the curve.

The Fit panel fills a G1/G2 end's tangent and curvature vector from the current curve (the
G0 fit): on noisy data that curvature is the noise's.  The fit must still build, keep every
point within the tolerance and meet the end conditions."""
import math
import random

import numpy as np
import pytest

from nurbs_wb.core.fit_tolerance import fit_curve
from dense_checks import dense_distances

SIZE = 60.0
TOL = 1e-3 * SIZE


def sine_data(noise, count):
    """``y = 10 sin(x / 10)`` at ``count`` points over 0..60, plus uniform noise."""
    random.seed(1)
    x = np.arange(count) * SIZE / count
    y = np.array([10 * math.sin(v / 10) + random.uniform(-noise, noise) for v in x])
    return np.c_[x, y, 0 * x]


def end_vectors(curve, which):
    """Unit tangent and curvature vector of ``curve`` at its start (0) or end (1)."""
    u = curve.domain[which]
    d = curve.derivatives(np.array([u]), 2)[0]
    t = d[1] / np.linalg.norm(d[1])
    return t, (d[2] - (d[2] @ t) * t) / float(d[1] @ d[1])




@pytest.mark.parametrize("noise,count", [(0.3, 15), (0.3, 30), (0.3, 60), (0.0, 30)])
@pytest.mark.parametrize("which", [0, 1])
@pytest.mark.parametrize("kind", ["G1", "G2"])
def test_g1_g2_end_from_the_curve_on_noisy_data(noise, count, which, kind):
    Q = sine_data(noise, count)
    first, _ = fit_curve(Q, TOL)
    t, k = end_vectors(first, which)
    ends, tangents, curvatures = ["G0", "G0"], [None, None], [None, None]
    ends[which], tangents[which] = kind, t
    if kind == "G2":
        curvatures[which] = k
    curve, rec = fit_curve(Q, TOL, ends=tuple(ends), end_tangents=tangents,
                           end_curvatures=curvatures)
    assert rec.max_deviation <= TOL
    assert dense_distances(Q, curve, 40001).max() <= TOL * (1 + 1e-6)
    t1, k1 = end_vectors(curve, which)
    assert np.linalg.norm(t1 - t) < 1e-9
    if kind == "G2":
        assert np.linalg.norm(k1 - k) <= 1e-6 * max(1.0, np.linalg.norm(k))
    # the other end keeps its point, and the curve follows the data (no loops between
    # the points: its length is close to the data polyline's)
    other = 1 - which
    assert np.linalg.norm(curve.evaluate(np.array([curve.domain[other]]))[0]
                          - Q[-other]) < 1e-9
    S = curve.evaluate(np.linspace(*curve.domain, 20001))
    length = np.linalg.norm(np.diff(S, axis=0), axis=1).sum()
    polyline = np.linalg.norm(np.diff(Q, axis=0), axis=1).sum()
    assert length < 1.2 * polyline
