"""Work done after a recompute, off its critical path: the OCC cross-checks
(docs/design.md#crosscheck).

A feature's ``assign`` delivers the shape and queues ``job(obj)`` with :func:`queue`; the
job computes and writes its outputs on the main thread.  It runs

* with the GUI up, when FreeCAD is idle again (the scheduler installed by
  ``nurbs_wb.gui.progress``: a zero-delay Qt timer, i.e. after the recompute has returned
  and the view shows the new shape; it waits while a long job runs);
* headless, on :func:`run_pending` (``nurbs_wb.run_crosschecks()``), for a new object before
  its factory returns, and before its document is saved.

A newer job of the same object replaces an older one (a stale result is never written); the
job of a deleted object is dropped.
"""
import FreeCAD

_PENDING = {}            # (document name, object name) -> job
_STATE = {"scheduler": None, "observer": None, "scheduled": False}
_LISTENERS = []          # called with the object after each job


def set_scheduler(scheduler):
    """Install ``scheduler(callback, delay)``, which calls ``callback()`` once FreeCAD is idle
    and ``delay`` milliseconds have passed (the GUI's); None: jobs wait for
    :func:`run_pending`.  Returns the previous one."""
    old = _STATE["scheduler"]
    _STATE["scheduler"] = scheduler
    return old


def _key(obj):
    return obj.Document.Name, obj.Name


def queue(obj, job):
    """Run ``job(obj)`` after the current recompute (see the module docstring)."""
    _PENDING[_key(obj)] = job
    _watch_saves()
    scheduler = _STATE["scheduler"]
    if scheduler is not None and not _STATE["scheduled"]:
        _STATE["scheduled"] = True
        scheduler(_run_scheduled, 0)


def add_listener(listener):
    """Call ``listener(obj)`` after every job that ran (a task panel refreshes)."""
    if listener not in _LISTENERS:
        _LISTENERS.append(listener)


def remove_listener(listener):
    """Stop calling ``listener``."""
    if listener in _LISTENERS:
        _LISTENERS.remove(listener)


def _ran(obj):
    for listener in list(_LISTENERS):
        listener(obj)


def has_pending():
    """True while jobs are queued."""
    return bool(_PENDING)


def cancel(obj):
    """Drop the job queued for ``obj`` (if any)."""
    _PENDING.pop(_key(obj), None)


def is_pending(obj):
    """True if a job is queued for ``obj``."""
    return _key(obj) in _PENDING


def run_pending(doc=None, obj=None):
    """Run the queued jobs now: all, those of ``doc``, or the one of ``obj``.  Returns the
    number run."""
    keys = [k for k in list(_PENDING) if
            (obj is None or k == _key(obj)) and (doc is None or k[0] == doc.Name)]
    done = 0
    for key in keys:
        job = _PENDING.pop(key, None)
        target = _object(key)
        if job is None or target is None:
            continue
        job(target)
        _ran(target)
        done += 1
    return done


def _object(key):
    try:
        doc = FreeCAD.getDocument(key[0])
    except Exception:           # the document was closed
        return None
    return doc.getObject(key[1])


def _run_scheduled():
    """The idle callback: run the jobs one at a time, giving the GUI back in between."""
    from nurbs_wb.fc.jobs import busy
    _STATE["scheduled"] = False
    if not _PENDING:
        return
    scheduler = _STATE["scheduler"]
    waiting = busy()
    if not waiting:
        key = next(iter(_PENDING))
        job, target = _PENDING.pop(key), _object(key)
        if target is not None:
            try:
                job(target)
                _ran(target)
            except Exception as exc:    # never let an idle callback raise into Qt
                FreeCAD.Console.PrintError("%s: %s\n" % (key[1], exc))
    if _PENDING and scheduler is not None and not _STATE["scheduled"]:
        _STATE["scheduled"] = True
        scheduler(_run_scheduled, 200 if waiting else 0)


class _SaveObserver:
    """Runs a document's pending jobs before it is written."""

    def slotStartSaveDocument(self, doc, filename):
        run_pending(doc)


def _watch_saves():
    if _STATE["observer"] is None:
        _STATE["observer"] = _SaveObserver()
        FreeCAD.addDocumentObserver(_STATE["observer"])
