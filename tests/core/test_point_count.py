"""Number of data points (thesis §5.5, docs/methods.md#point-count) and resampling."""
import numpy as np
import pytest

from nurbs_wb.core.curve_source import CircleArc
from nurbs_wb.core.gcs import GCS
from nurbs_wb.core.point_count import (count_for_tolerance, count_for_winding, resample,
                                       winding_rule_count)
from nurbs_wb.errors import InputError


def test_rule_5_12_one_point_per_36_degrees():
    assert count_for_winding(np.radians(35.9)) == 1 + 0
    assert count_for_winding(np.radians(36.0)) == 2
    # 179.97° is treated as 180° (docs/methods.md#decision-winding-tolerance)
    assert count_for_winding(np.radians(179.97)) == 6
    assert count_for_winding(np.pi, factor=6) == 7          # (5.11)/(4.11) on a semicircle


def test_inflecting_curve_sum_minus_shared_plus_one_per_section():
    g = GCS(24.0, -0.58, 0.16, -0.65)                       # Table 5.2
    w = winding_rule_count(g)
    assert w.section_counts == [2, 7] and w.n == 8
    assert winding_rule_count(g, extra_per_section=True).n == 10
    assert winding_rule_count(GCS(1.393465, -0.952602, 0.000002, 20.587628)).n == 6


@pytest.mark.parametrize("k1,n", [(0.1, 3), (0.3, 3), (0.5, 4), (0.7, 5), (1.0, 6),
                                  (1.4, 7), (2.0, 9)])
def test_table_5_3_counts_from_closed_form_winding(k1, n):
    assert winding_rule_count(GCS(3.141, 1.0, 1.0, k1)).n == n


def test_resample_errors_vanish_at_data_and_decrease_with_n():
    g = GCS(3.141, 1.0, 1.0, 1.0)
    r6, r5 = resample(g, 6)[1], resample(g, 5)[1]
    assert np.allclose(r6.positional.errors[:, 0], 0, atol=1e-12)
    assert r6.max_positional_error < r5.max_positional_error
    assert r6.max_curvature_error < r5.max_curvature_error
    assert r6.curve_record.tangent_source == "given"


def test_count_for_tolerance_is_the_smallest_passing_count():
    c = CircleArc((0, 0), 1.0, 0.0, np.pi)
    tc = count_for_tolerance(c, positional_tol=1e-4)
    assert tc.met and tc.result.max_positional_error <= 1e-4
    assert tc.trials[tc.n - 1][0] > 1e-4
    tk = count_for_tolerance(c, curvature_tol=5.0)
    assert tk.result.max_curvature_error <= 5.0 and tk.trials[tk.n - 1][1] > 5.0


def test_count_for_tolerance_bad_input():
    c = CircleArc((0, 0), 1.0, 0.0, np.pi)
    with pytest.raises(InputError, match="tolerance"):
        count_for_tolerance(c)
    with pytest.raises(InputError, match="positive"):
        count_for_tolerance(c, positional_tol=-1.0)


def test_chapter5_study_reproduces_the_thesis_ranking():
    """Thesis §5.4.4: CPD/ICPD beat every other method in all three experiments; ICPD is
    slightly better than CPD on the inflecting curves; ICPD = CPD on test 1."""
    from nurbs_wb.studies import chapter5 as c5
    _, t1 = c5.run_spiral_test(c5.TABLE_5_1, 8)
    _, t2 = c5.run_spiral_test(c5.TABLE_5_2, 10)
    _, t3 = c5.run_damped_test(15)
    for rows in (t1, t2, t3):
        err = {r["method"]: r["positional_error"] for r in rows}
        best = min(err["cpd"], err["icpd"])
        others = [v for k, v in err.items() if k not in ("cpd", "icpd") and v is not None]
        assert best < min(others)
    e1 = {r["method"]: r["positional_error"] for r in t1}
    assert e1["icpd"] == pytest.approx(e1["cpd"], rel=1e-9)
    for rows in (t2, t3):
        e = {r["method"]: r["positional_error"] for r in rows}
        assert e["icpd"] < e["cpd"]
        assert e["mia"] is None                      # not applicable (inflections)


def test_straight_source_has_no_relative_curvature_error():
    from nurbs_wb.core.curve_source import AnalyticCurve
    line = AnalyticCurve(lambda t: np.stack([t, 2 * t], 1),
                         lambda t: np.stack([1 + 0 * t, 2 + 0 * t], 1),
                         lambda t: np.zeros((np.size(t), 2)), 0.0, 1.0)
    r = resample(line, 4)[1]
    assert r.max_curvature_error is None and r.max_positional_error < 1e-12
    assert any("undefined" in w for w in r.warnings)
    tc = count_for_tolerance(line, curvature_tol=1.0)
    assert tc.met


def test_a_source_straight_to_round_off_has_no_relative_curvature_error():
    """Curvature 1e-13 over a length of 2 is straight (``quality.STRAIGHT``, the rule of
    Analyse curve): its relative error would compare round-off with round-off."""
    from nurbs_wb.core.curve_source import AnalyticCurve
    e = 5e-14
    line = AnalyticCurve(lambda t: np.stack([t, 2 * t + e * t * t], 1),
                         lambda t: np.stack([1 + 0 * t, 2 + 2 * e * t], 1),
                         lambda t: np.stack([0 * t, 2 * e + 0 * t], 1), 0.0, 1.0)
    r = resample(line, 4)[1]
    assert r.max_curvature_error is None
    assert any("straight" in w and "undefined" in w for w in r.warnings)


def test_tolerance_search_reports_a_method_that_cannot_apply():
    """MIA on an inflecting spiral is refused with the reason, not 'tolerance not met'."""
    import pytest
    from nurbs_wb.core.gcs import GCS
    from nurbs_wb.core.point_count import count_for_tolerance
    from nurbs_wb.errors import MethodDomainError
    with pytest.raises(MethodDomainError, match="convex"):
        count_for_tolerance(GCS(24.0, -0.58, 0.16, -0.65), positional_tol=1e-3, spacing="mia", n_max=40)
