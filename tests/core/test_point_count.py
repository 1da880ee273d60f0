"""Number of data points (thesis §5.5, spec §6.6) and resampling."""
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
    assert count_for_winding(np.radians(179.97)) == 6      # treated as 180 (spec §10 item 18)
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
    r6, r5 = resample(g, 6), resample(g, 5)
    assert np.allclose(r6.positional.errors[:, 0], 0, atol=1e-12)
    assert r6.max_positional_error < r5.max_positional_error
    assert r6.max_curvature_error < r5.max_curvature_error
    assert r6.build.tangent_source == "given"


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
