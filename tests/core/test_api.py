"""The console API resolves lazily and every advertised name exists."""
import importlib

import nurbs_wb
import nurbs_wb.api as api


def test_import_is_light(python_exe):
    import subprocess
    code = ("import sys; sys.path.insert(0, %r); import nurbs_wb; "
            "assert 'numpy' not in sys.modules and 'FreeCAD' not in sys.modules" % nurbs_wb.ROOT_DIR)
    assert subprocess.run([python_exe, "-c", code]).returncode == 0


def test_every_api_name_points_at_a_real_function():
    for name, module in api._FUNCTIONS.items():
        src = open(importlib.util.find_spec(module).origin).read()
        assert "def %s(" % name in src, (name, module)


def test_core_entry_points_resolve_without_freecad():
    assert nurbs_wb.interpolate_curve is api.interpolate_curve or callable(nurbs_wb.interpolate_curve)
    assert callable(nurbs_wb.interpolate_surface)
    assert callable(nurbs_wb.space_points)
    curve, build = nurbs_wb.interpolate_curve([[0, 0, 0], [1, 1, 0], [2, 0, 0], [3, 1, 0]])
    assert build.parameterisation == "W1" and build.magnitudes == "FO"
