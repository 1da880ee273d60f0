"""The numerical core: pure numpy/scipy, never imports FreeCAD or Qt (docs/design.md#layers).

Modules:

* ``analysis_maps`` -- colour maps, legends and zebra stripes for face analysis.
* ``approximate`` -- least-squares B-spline approximation with any parameterisation, and
  polynomial least squares (``polyfit``).
* ``banded`` -- banded collocation systems, factorised once by LAPACK and solved for many
  right-hand sides.
* ``basis`` -- B-spline basis functions and their derivatives, collocation rows and dense
  basis matrices: the one basis module, argument order ``(degree, knots, u)``.
* ``blend`` -- blend curves: one Bézier between two curve ends with G1, G2 or G3 at each end.
* ``bezier`` -- Bézier curves and surfaces: Bernstein form, de Casteljau, subdivision, degree
  elevation, rational curves, the bicubic matrix form.
* ``bspline`` -- knot vectors and the ``BSplineCurve`` value type.
* ``bspline_surface`` -- the tensor-product ``BSplineSurface`` value type.
* ``compatibility`` -- exact compatibility of B-splines: knot refinement, degree elevation,
  clamping, pieces, seams, joins, common knot vectors.
* ``conics`` -- conics as rational quadratic segments, exact circles, arcs and ellipses.
* ``constraints`` -- end conditions (free, tangent, tangent + curvature) and tangent or
  curvature constraints at data points: the Hermite rows, their knots and values, as pure
  functions.
* ``continuity`` -- C0/C1/C2/G1/G2 and Kahmann joins of Bézier patches, and continuity
  measured along shared edges.
* ``curve_source`` -- the ``CurveSource`` protocol (arc-length queries, native-parameter
  frames and jets, winding table) and its sources: analytic curves, B-splines, circles,
  dense point strings.
* ``deviation`` -- the distance between two interpolants of the same data (the OCC
  cross-check's measurement).
* ``editing`` -- the editing model of the 3D edit mode: drag planes, snapping, inserting
  and deleting points, the tangent and twist handle scales, grid row/column moves.
* ``fair_curve`` -- *Fair* an existing B-spline: least energy within a tolerance, ends kept
  G0/G1/G2.
* ``fair_energy`` -- fairness energies: parametric (second and third derivative) and
  geometric (bending, curvature variation).
* ``fair_interpolation`` -- the interpolant whose intervals and end magnitudes minimise a
  fairness energy, against the thesis's methods.
* ``fair_smoothing`` -- the least-energy curve within a tolerance of every point
  (log-barrier on banded systems).
* ``fill_sides`` -- sides of the multi-span fill: exact, sampled and approximated sides,
  neighbour tangent planes and the cross-derivative fields fitted into them.
* ``fit_samples`` -- test and benchmark data: NACA 4-digit airfoils, a digitised spiral, a
  noisy ellipse with outliers.
* ``fit_system`` -- spline spaces and banded constrained least-squares systems for fitting
  and fairing.
* ``fit_tolerance`` -- tolerance fitting with a locally minimal pole count: ``fit_curve``.
* ``foot_points`` -- true point-to-curve distances (vectorised foot points).
* ``gcs`` -- the generalised Cornu spiral as a curve source, and its B-spline approximation.
* ``interpolate`` -- global curve interpolation, open and periodic: ``interpolate_curve``.
* ``intersections`` -- closest points between curves and between a curve and a point.
* ``join_continuity`` -- arc-length jets and the G0/G1/G2/G3 measures where two curves meet.
* ``knots`` -- knot vectors for interpolation (natural, averaged, uniform, periodic) and the
  Schoenberg-Whitney check.
* ``limits`` -- the documented limits on input sizes and coordinate magnitudes, checked
  before allocation.
* ``magnitudes`` -- end-derivative magnitudes (TCL, TAL, FSimp, Own, FO, Custom).
* ``methods`` -- the method registry: one record per parameterisation, magnitude method,
  knot rule, tangent estimator, twist and spacing method, read by every dispatch, the
  feature enumerations, the task panels, the studies and the README's list.
* ``network`` -- curve-network (Gordon) surfaces: crossings, order, common parameters,
  the Boolean sum: ``network_surface``.
* ``network_fields`` -- cross-derivative fields of a network surface along boundaries with a
  neighbouring face, fitted in its tangent planes, and the corner twists they share.
* ``nsided`` -- N-sided G1 fills with N bicubic Bézier patches, and the G2 diagnostic.
* ``nsided_bspline`` -- multi-span N-sided G1 fills that keep their sides and meet
  neighbour faces G1.
* ``parameterisation`` -- data parameterisations (ES ... W2c, CO, Custom), vectorised over
  segments.
* ``point_count`` -- the winding rule for the number of points, resampling, the smallest count
  for a tolerance.
* ``point_numbers`` -- the numbers messages give data points and segments: as the user gave
  them, also when a curve object dropped repeated points before the build.
* ``pole_spread`` -- the check that an interpolant's poles stay within a few times its data
  (a warning naming the close points and the fix otherwise).
* ``progress`` -- progress reports and cancellation for long computations.
* ``quality`` -- positional and curvature errors against a true curve, deviation helpers.
* ``records`` -- what the builders return: ``(geometry, record)`` and ``BuildWarning``.
* ``reparameterise`` -- exact reparameterisation of a curve by a monotone C1 quadratic map.
* ``scale`` -- exact power-of-four rescaling for scale-free computations (no overflow).
* ``skinning`` -- section surfaces through ordered section curves: ``skin_sections``.
* ``spacing`` -- spacing of data points on a curve source (distance ... CPD, ICPD).
* ``spline_spaces`` -- functions represented exactly in spline spaces, curves moved into a
  space, halves, span refinement (on top of ``compatibility``).
* ``surface_curvature`` -- Gaussian, mean and principal curvatures from exact partials;
  elementary surfaces in OCC's parameterisations.
* ``surface_interpolate`` -- tensor-product interpolation of point grids:
  ``interpolate_surface``.
* ``tangents`` -- unit tangent estimates for point-only data (circle, Bessel).
* ``twist`` -- corner twist vectors (zero, Adini, Bessel, Improved) and the λ constants.

The methods are described in docs/methods.md.
"""
