"""When an object's OCC cross-check is computed, and its outputs (docs/design.md#crosscheck).

The cross-check (:func:`nurbs_wb.fc.curves.occ_crosscheck`,
:func:`nurbs_wb.fc.surface_crosscheck.surface_crosscheck`) is an independent measurement,
not part of the shape, so it leaves the recompute's critical path.  Property
``CrossCheck`` says when it runs:

* ``AfterRecompute`` (default): right after the recompute has delivered the shape
  (:mod:`nurbs_wb.features.deferred`: when FreeCAD is idle again in the GUI; for a new
  object before its factory returns; in scripts on ``nurbs_wb.run_crosschecks()``; before the
  document is saved);
* ``WithRecompute``: inside the recompute, as part of it;
* ``OnDemand``: only when asked (``nurbs_wb.run_crosschecks(obj)``).

``CrossCheckState`` says when and how the values were computed, or that they are pending
(the values are then -1, "not measured": never the previous build's).  A result keeps its
check: a recompute that rebuilds nothing does not measure again.  Changing ``CrossCheck``
rebuilds nothing (a display property of the feature base).
"""
import time

from nurbs_wb.errors import Cancelled
from nurbs_wb.features import deferred

WHEN = ("AfterRecompute", "WithRecompute", "OnDemand")

PROPERTIES = (
    ("App::PropertyEnumeration", "CrossCheck", "Cross-check",
     "When the OCC cross-check runs: AfterRecompute (right after the shape is delivered: "
     "when FreeCAD is idle again, or nurbs_wb.run_crosschecks() in a script), "
     "WithRecompute (as part of the recompute), OnDemand (nurbs_wb.run_crosschecks(obj))"),
    ("App::PropertyString", "CrossCheckState", "Cross-check",
     "When and how the cross-check values were computed, or that they are pending"),
)
OUTPUTS = ("CrossCheckState",)
DEFAULTS = dict(CrossCheck="AfterRecompute")
ENUMERATIONS = dict(CrossCheck=WHEN)
PENDING = "pending: computed when FreeCAD is idle again (in a script: nurbs_wb.run_crosschecks())"
STOPPED = "not computed (stopped by the user): run nurbs_wb.run_crosschecks(obj)"
ON_DEMAND = "not computed (CrossCheck = OnDemand): run nurbs_wb.run_crosschecks(obj)"


class CrossChecked:
    """Mixin of a :class:`~nurbs_wb.features.base.FeatureProxy` whose build result carries an
    OCC cross-check (``result.check``, None until measured).  The feature provides
    ``measure_crosscheck(result)`` (the record), ``crosscheck_outputs(check)`` (its output
    values) and ``blank_crosscheck()`` (the values of a check not computed), and calls
    :meth:`deliver_crosscheck` from its ``assign``."""

    def deliver_crosscheck(self, obj, result):
        """Write ``result``'s cross-check outputs as ``obj.CrossCheck`` says (see the
        module docstring); computed once per result."""
        when = str(getattr(obj, "CrossCheck", "WithRecompute"))
        deferred.cancel(obj)
        if getattr(result, "check", None) is not None:
            self.write_outputs(obj, dict(self.crosscheck_outputs(result.check),
                                         CrossCheckState=result.check_state))
        elif when == "WithRecompute":
            self._measure(obj, result, "with the recompute")
        else:
            self.write_outputs(obj, dict(self.blank_crosscheck(), CrossCheckState=(
                PENDING if when == "AfterRecompute" else ON_DEMAND)))
            if when == "AfterRecompute":
                deferred.queue(obj, lambda o: self._after(o, result))

    def show(self, obj, result):
        """``CrossCheck`` changed: deliver the check as it now says (no rebuild)."""
        self.deliver_crosscheck(obj, result)

    def run_crosscheck(self, obj):
        """Measure the last result's cross-check now if it is not measured; True if done."""
        result = self._state()["result"]
        if result is None or getattr(result, "check", None) is not None:
            return False
        deferred.cancel(obj)
        self._measure(obj, result, "on request")
        return True

    def _measure(self, obj, result, when):
        t0 = time.perf_counter()
        result.check = self.measure_crosscheck(result)
        result.check_state = "computed %s in %.3f s" % (when, time.perf_counter() - t0)
        self.write_outputs(obj, dict(self.crosscheck_outputs(result.check),
                                     CrossCheckState=result.check_state))

    def _after(self, obj, result):
        """The queued job: measure unless the object has been rebuilt since (stopped by the
        user: the state says so, the values stay "not measured")."""
        if self._state()["result"] is result and getattr(result, "check", None) is None:
            try:
                self._measure(obj, result, "after the recompute")
            except Cancelled:
                self.write_outputs(obj, dict(CrossCheckState=STOPPED))


def run_crosschecks(target=None):
    """Run the cross-checks waiting to be computed: of every document (no ``target``), of a
    document, or of one object (also one with ``CrossCheck = OnDemand``).  Returns the
    number computed."""
    import FreeCAD
    if target is None:
        return deferred.run_pending()
    if isinstance(target, FreeCAD.Document):
        return deferred.run_pending(doc=target)
    done = deferred.run_pending(obj=target)
    hook = getattr(getattr(target, "Proxy", None), "run_crosscheck", None)
    if not done and hook is not None:
        done = int(hook(target))
    return done
