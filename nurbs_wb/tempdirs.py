"""Temporary folders that do not outlive their process (pure Python).

:func:`temporary_folder` makes a ``nurbswb-<what>-*`` folder in the system's temporary
directory and removes it when the process exits (or earlier, by :func:`remove_folder`), so
tests, studies, benchmarks and panels leave nothing behind.
"""
import atexit
import shutil
import tempfile

_folders = []


def temporary_folder(what):
    """A new temporary folder ``nurbswb-<what>-*``, removed at process exit."""
    path = tempfile.mkdtemp(prefix="nurbswb-%s-" % what)
    _folders.append(path)
    return path


def remove_folder(path):
    """Remove a folder of :func:`temporary_folder` now (missing is fine)."""
    shutil.rmtree(path, ignore_errors=True)
    if path in _folders:
        _folders.remove(path)


@atexit.register
def _remove_all():
    for path in list(_folders):
        remove_folder(path)
