"""FreeCAD for the studies that need it (Debian layout), with an isolated user home."""
import os
import sys
import tempfile

LIBS = ("/usr/lib/freecad-python3/lib", "/usr/lib/freecad/lib")


def ensure_freecad():
    """Import and return FreeCAD, adding its library folder to ``sys.path`` if needed (and
    an isolated ``FREECAD_USER_HOME`` if none is set)."""
    try:
        import FreeCAD  # noqa: F401
    except ImportError:
        os.environ.setdefault("FREECAD_USER_HOME", tempfile.mkdtemp(prefix="nurbswb-study-"))
        for lib in LIBS:
            if os.path.isdir(lib) and lib not in sys.path:
                sys.path.append(lib)
        import FreeCAD  # noqa: F401
    import FreeCAD
    return FreeCAD
