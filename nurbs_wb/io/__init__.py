"""Pure readers and writers (no FreeCAD; docs/design.md#layers).

Modules:

* ``bpt`` -- Newell-format Bézier patch files (.bpt, the Utah teapot's format).
* ``points_file`` -- point lists from CSV / TXT / XYZ files, and writing them.
"""
