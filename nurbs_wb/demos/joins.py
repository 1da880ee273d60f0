"""Demo part: a closed curve built from rotated and reversed inputs (the same curve), a G2
join of an interpolated curve to an arc, and a G3/G2 blend between two edges, with their
curvature combs (docs/methods.md#decision-closed-invariant, docs/methods.md#constraints,
docs/methods.md#blend)."""
import math

import numpy as np

import FreeCAD
import Part

from nurbs_wb.features.blend_curve import make_blend_curve
from nurbs_wb.features.curvature_comb import make_curvature_comb
from nurbs_wb.features.interpolated_curve import make_interpolated_curve

V = FreeCAD.Vector


def loop_points():
    """12 points on an ellipse, unevenly spaced (the closed-curve example)."""
    k = np.arange(12)
    t = 2 * np.pi * k / 12 + 0.1 * np.sin(k)
    return np.c_[50 * np.cos(t), 20 * np.sin(t), 0 * t] + [0.0, 150.0, 0.0]


def _feature(doc, name, shape, group):
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = shape
    group.addObject(obj)
    return obj


def _colour(obj, rgb, width=2.0):
    if FreeCAD.GuiUp and obj.ViewObject is not None:
        obj.ViewObject.LineColor = rgb
        obj.ViewObject.LineWidth = width


def build(doc, out_dir):
    group = doc.addObject("App::DocumentObjectGroup", "JoinsDemo")
    lines = []
    # 1. the same loop given from another first point and backwards: the same curve
    Q = loop_points()
    loops = []
    for label, pts in (("as given", Q), ("rolled by 5", np.roll(Q, -5, axis=0)),
                       ("reversed", Q[::-1])):
        obj = make_interpolated_curve(points=[tuple(p) for p in pts], doc=doc,
                                      name="InvariantLoop", closed=True, parameterisation="W1")
        obj.Label = "Closed W1 curve, points %s" % label
        group.addObject(obj)
        loops.append(obj)
    base = loops[0].Shape.Edges[0]
    worst = 0.0
    for other in loops[1:]:
        e = other.Shape.Edges[0]
        for u in np.linspace(e.FirstParameter, e.LastParameter, 200):
            worst = max(worst, base.distToShape(Part.Vertex(e.valueAt(u)))[0])
    size = base.BoundBox.DiagonalLength
    lines.append("Closed W1 curve from the same 12 points as given, rolled by 5, reversed: "
                 "largest distance %.2e (%.1e of its size)" % (worst, worst / size))
    # 2. a G2 join: the curve continues an arc with its position, tangent and curvature
    circle = Part.Circle(V(0, 30, 0), V(0, 0, 1), 30)      # arrives at (0, 0) along +x
    arc = _feature(doc, "LeadArc", Part.Edge(Part.ArcOfCircle(circle, -math.pi / 2 - 0.8,
                                                              -math.pi / 2)), group)
    doc.recompute()
    pts = [(0, 0, 0), (20, 12, 0), (45, 15, 0), (70, 2, 0), (90, -8, 0), (110, -2, 0)]
    joined = make_interpolated_curve(points=pts, doc=doc, name="G2Join",
                                     start_edge=(arc, ["Edge1"]), start_condition="Curvature")
    joined.Label = "Curve matched G2 to the arc"
    group.addObject(joined)
    lines.append("G2 join to an arc: %s" % "; ".join(joined.Continuity))
    # 3. a blend between a line and a B-spline, G3 at the line, G2 at the spline
    line = _feature(doc, "BlendLine", Part.makeLine(V(140, -40, 0), V(160, -10, 0)), group)
    spline = Part.BSplineCurve()
    spline.interpolate([V(200, 20, 0), V(215, 35, 0), V(235, 30, 0), V(250, 45, 0)])
    target = _feature(doc, "BlendSpline", spline.toShape(), group)
    doc.recompute()
    blend = make_blend_curve([(line, "Edge1"), (target, "Edge1")], doc=doc, name="Blend",
                             continuity=(3, 2))
    blend.Label = "Blend G3 / G2"
    group.addObject(blend)
    lines.append("Blend line -> B-spline (degree %d, speeds %.4g, %.4g): %s"
                 % (blend.DegreeUsed, blend.EndSpeeds[0], blend.EndSpeeds[1],
                    "; ".join(blend.Continuity)))
    for pair in ((joined, arc), (blend, target)):   # one scale per join, to compare teeth
        combs = [make_curvature_comb(obj, doc=doc, name="JoinComb") for obj in pair]
        combs[1].Scale = combs[0].Scale
        for comb in combs:
            group.addObject(comb)
    for obj, rgb in ((loops[0], (0.1, 0.2, 0.8)), (loops[1], (0.8, 0.1, 0.1)),
                     (loops[2], (0.1, 0.6, 0.1)), (joined, (0.1, 0.2, 0.8)),
                     (blend, (0.8, 0.1, 0.1))):
        _colour(obj, rgb)
    doc.recompute()
    bad = [o.Label for o in group.Group if not o.isValid()]
    if bad:
        raise RuntimeError("invalid demo objects: %s" % bad)
    return lines
