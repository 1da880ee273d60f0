"""The course-report study: its claims hold and the section renders."""
import os

import numpy as np

from nurbs_wb.studies import course_demos as cd


def test_runge_diverges_and_chebyshev_converges():
    de, ee, dc, ec = cd.runge_errors(max_equi=30, max_cheb=30, fine_points=801)
    assert ee[29] > 100 * ee[9] and ee[29] > 1e2
    assert ec[29] < 0.1 * ec[9] and ec[29] < 1e-2


def test_local_control_claim():
    lc = cd.local_control()
    assert np.mean(lc["bezier"][2] > 1e-12) > 0.99
    assert np.mean(lc["bspline"][2] > 1e-12) < 0.5


def test_circle_and_report_section(tmp_path):
    _, _, exact, rounded = cd.circle_errors()
    assert exact < 1e-12 and rounded > 0.1
    sec = cd.report_section(str(tmp_path))
    assert "Course demos" in sec["title"] and "<img" in sec["html"]
    for name in ("course_conics.png", "course_circle.png", "course_runge.png",
                 "course_local_control.png"):
        assert os.path.getsize(tmp_path / name) > 1000
