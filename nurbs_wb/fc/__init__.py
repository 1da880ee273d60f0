"""The FreeCAD bridge: core <-> Part geometry, inputs read from document objects, OCC
checks.  Imports FreeCAD and Part, never FreeCADGui (docs/design.md#layers).

Modules:

* ``bpt_import`` -- .bpt files as sewn ``Part.BezierSurface`` faces; FreeCAD's importer
  hooks ``open``/``insert``.
* ``comb_data`` -- curvature-comb teeth of edges and face iso-curves (no GUI).
* ``convert`` -- core curves and surfaces <-> ``Part.BSpline*``/``Part.Bezier*``, vectors <->
  arrays.
* ``crosscheck`` -- OCC's own interpolants (``occ_interpolant``, curves and grids) and the
  ``CrossCheckRecord`` of a comparison with them.
* ``curve_checks`` -- OCC checks of surfaces through curves: each curve's distance to the
  surface.
* ``curve_inputs`` -- curves (exact B-splines, wires joined) read from sketches, wires and
  edges.
* ``curves`` -- interpolated ``Part.BSplineCurve`` from vectors, and the cross-check against
  OCC's interpolant.
* ``edge_analysis`` -- positional and curvature errors of an edge against a reference edge or
  OCC's interpolant.
* ``edge_source`` -- any FreeCAD edge as a curve source for spacing.
* ``face_analysis`` -- triangulated faces with exact curvature, deviation and zebra values
  at the vertices.
* ``fill_measure`` -- OCC continuity of a fill: normal angles to neighbour faces and across
  shared edges.
* ``fill_neighbours`` -- boundary edges and neighbour faces as sides and tangent planes of
  the multi-span fill.
* ``fitting`` -- the OCC side of fitting and fairing: an edge's B-spline, OCC's
  ``approximate`` at a tolerance measured by true distance.
* ``fill_sources`` -- boundary edges of an N-sided hole as cubic Bézier sides, checked to form
  one loop.
* ``jobs`` -- long computations with progress and cancel (``run_job``; console or GUI
  presenter).
* ``joins`` -- an edge's end jet (OCC), which end touches a point, and the measured
  continuity of a join.
* ``links`` -- the one normaliser of links ``obj`` / ``(obj, subs)`` / lists of them into the
  forms the properties and readers take.
* ``neighbour_faces`` -- neighbouring faces: tangent planes as cross directions, normal
  angles.
* ``points`` -- data points and end tangents read from sketches, shapes, Points objects and
  Draft wires (global coordinates).
* ``property_io`` -- per-point properties (vector lists, Points objects) read and written in
  bulk.
* ``surface_crosscheck`` -- an interpolated surface against OCC's grid interpolant.
* ``surface_projection`` -- fast projection of points onto OCC surfaces (Gauss-Newton on
  B-splines).
* ``surface_shapes`` -- faces and solids of surfaces through curves.
* ``surface_sources`` -- point grids from CSV grid files, rows of sketches/wires/edges and
  Points objects.
"""
