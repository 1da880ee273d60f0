"""Pure readers and writers (no FreeCAD; docs/design.md#layers).

Modules:

* ``bpt`` -- Newell-format Bézier patch files (.bpt, the Utah teapot's format).
* ``grid_file`` -- point grids in CSV files (blank-line rows or row/col columns), and
  writing them.
* ``points_file`` -- point lists from CSV / TXT / XYZ files, and writing them.
* ``text_source`` -- the one loader of the readers: a path, a file object or ``text=``, one
  encoding rule.
"""
