"""Demo parts of ``./run.sh demo``: each module has ``build(doc, out_dir) -> list of printable
lines``.

Modules:

* ``curve_surfaces`` -- a section surface through wing profiles (a solid) and a network surface
  through a car-hood-like curve network.
* ``curves`` -- interpolated curves from a sample sketch and sample files, several methods side
  by side.
* ``joins`` -- a closed curve from rotated and reversed inputs, a G2 join to an arc and a
  G3/G2 blend, with their curvature combs.
* ``fill`` -- N-sided G1 fills of 3-, 5- and 7-sided holes.
* ``foundation`` -- curves through sample points with FreeCAD's own interpolator (the OCC
  baseline).
* ``quality`` -- curvature comb and quality numbers on the inflecting spiral of Chapter 4.
* ``spacing`` -- a Cornu spiral resampled by every spacing method.
* ``surfaces`` -- one sample grid interpolated with each twist method, and a surface from
  sketches.
* ``teaching`` -- the Utah teapot, the course report's conics and circle, a control-polygon
  curve, a least-squares curve.

Data: ``data/curve_points.csv``, ``data/closed_loop.txt``.
"""
