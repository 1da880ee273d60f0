"""Progress and cancel protocol of long core computations."""
import pytest

from nurbs_wb.core.progress import NO_PROGRESS, Progress, as_progress
from nurbs_wb.errors import Cancelled, NurbsError


def test_spans_map_onto_the_parent_range_and_done_reaches_one():
    seen = []
    p = Progress(report=lambda f, t: seen.append((round(f, 6), t)), interval=0)
    first, second = p.span(0.0, 0.25), p.span(0.25, 1.0)
    first.update(0.5, "a")
    second.span(0.5, 1.0).update(0.0, "b")
    p.done("end")
    assert seen == [(0.125, "a"), (0.625, "b"), (1.0, "end")]
    assert p.fraction == 1.0
    assert NO_PROGRESS.fraction == 0.0


def test_reports_are_throttled_but_the_final_one_is_not():
    now = [0.0]
    seen = []
    p = Progress(report=lambda f, t: seen.append(f), interval=1.0, clock=lambda: now[0])
    for k in range(16):
        now[0] = 0.1 * k
        p.update(k / 20)
    p.done()
    assert seen == [0.0, 0.5, 1.0]


def test_cancel_raises_a_nurbs_error_on_the_next_update():
    stop = [False]
    p = Progress(cancelled=lambda: stop[0]).span(0.2, 0.4)
    p.update(0.1)
    stop[0] = True
    with pytest.raises(Cancelled) as exc:
        p.update(0.2)
    assert isinstance(exc.value, NurbsError)
    with pytest.raises(Cancelled):
        p.check()


def test_no_progress_never_reports_or_cancels():
    assert as_progress(None) is NO_PROGRESS
    p = Progress()
    assert as_progress(p) is p
    NO_PROGRESS.update(0.5)
    NO_PROGRESS.done()
