"""The parametric objects: App-only FeaturePython proxies and their ``make_*`` factories
(never imports the GUI; docs/design.md#conv-proxies).

Modules:

* ``approximated_curve`` -- least-squares approximated curve through data points.
* ``base`` -- the feature skeleton: ``FeatureProxy`` (property table, defaults, enumerations,
  keywords as class data; ``build``/``assign``; migration on restore; view provider
  attachment), ``FeatureProxy.create`` (factories leave nothing behind on error) and the
  ``factory`` shape ``make_x(source=None, *, doc=None, name=..., **options)``.
* ``blend_curve`` -- the blend curve between two edge ends, G1/G2/G3 at each end, with its
  continuity report.
* ``bezier_patches`` -- Bézier patches of a .bpt file with a continuity report; the Utah
  teapot.
* ``control_polygon_curve`` -- one control polygon as a Bézier, B-spline or NURBS curve, with
  the de Casteljau / de Boor construction.
* ``crosscheck`` -- when an object's OCC cross-check runs (``CrossCheck``) and its outputs.
* ``curve_conditions`` -- the interpolated curve's end conditions, point constraints, seam
  and continuity report: properties, migration, core keywords.
* ``curvature_comb`` -- the curvature comb display object (no shape).
* ``deferred`` -- work done after a recompute, off its critical path (idle time in the GUI,
  on request in scripts, before saving).
* ``face_analysis`` -- curvature, deviation and zebra maps of faces (display object).
* ``faired_curve`` -- *Fair* of a B-spline edge: least energy within a tolerance, ends
  kept G0/G1/G2.
* ``fitted_curve`` -- B-spline within a tolerance of many points: fewest poles or fairest
  curve, with OCC's approximate side by side.
* ``gcs_curve`` -- the generalised Cornu spiral as a B-spline edge.
* ``interpolated_curve`` -- the interpolated curve through sketch points, vertices, Points
  objects, wires or a file.
* ``interpolated_surface`` -- the interpolated surface through a point grid, with twist
  control.
* ``network_surface`` -- the curve-network (Gordon) surface through u- and v-curves.
* ``nsided_fill`` -- the N-sided G1 fill of a hole bounded by edges.
* ``nurbs_curve`` -- NURBS curves from poles/weights/knots, conics and exact circles.
* ``section_surface`` -- the section surface (skinning) through ordered sections, with
  Loft's options and neighbouring faces.
* ``resampled_curve`` -- points spaced on an edge, interpolated, with their errors.
"""
