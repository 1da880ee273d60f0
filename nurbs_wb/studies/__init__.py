"""Reproducible studies of the thesis and the course report, collected into the HTML report
(docs/methods.md#studies).  Each runs on its own: ``python3 -m nurbs_wb.studies.<name>``.

Modules:

* ``blend_comparison`` -- blend curves compared with the Curves workbench's and FreeCAD's own
  (continuity, curvature variation, length, time).
* ``chapter4`` -- Chapter 4: every parameterisation/magnitude pair on the test cases.
* ``chapter5`` -- Chapter 5: spacing methods and point counts on spirals and a damped
  oscillation.
* ``chapter6`` -- Chapter 6: twist methods on four primitives in six configurations.
* ``chapter7`` -- Chapter 7: the G1 algorithm on lifted N-gons, and fills compared with
  FreeCAD's Surface Filling.
* ``closed_invariance`` -- closed curves rolled and reversed: the same curve for every
  parameterisation.
* ``fill_neighbours`` -- fills that meet their neighbours on holes in a free-form surface, a
  sphere and a torus, compared with FreeCAD's Surface Filling.
* ``comparison`` -- timing and tables shared by the side-by-side comparison studies.
* ``course_demos`` -- the course report's demonstrations (conics, circle, Runge, local
  control, de Casteljau, least squares).
* ``freecad_env`` -- FreeCAD for the studies that need it.
* ``network_surfaces`` -- network surfaces measured (curve deviation, poles, time, creases),
  with an optional peer Gordon surface.
* ``report`` -- writes ``index.html`` from every study's ``report_section``.
* ``section_surfaces`` -- section surfaces side by side with Part Loft and Surface
  Sections.
* ``screenshots`` -- report section with the screenshots of the demo document.
* ``surface_cases`` -- test data: a wing-like section set and network, a car-hood-like
  network, height-field grids.
"""
