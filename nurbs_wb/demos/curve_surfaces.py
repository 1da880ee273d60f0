"""Surfaces through curves demo: a section surface through the profiles of a tapered,
swept, twisted wing (closed NACA 2412 sections with a sharp trailing edge), and a network
surface through a car-hood-like curve network (6 cross sections x 5 lengthwise lines).

Printed: the sections' and curves' largest distance to their surface (OCC projection), the
pole counts, and for the wing the same measure of ``Part.makeLoft`` on the same sections.
"""
import numpy as np

from nurbs_wb.studies import surface_cases as cases

#: where the demo objects go (away from the other parts of the demo document)
OFFSET = np.array([0.0, 14.0, 0.0])


def _curve_objects(doc, curves, prefix, group, offset):
    from nurbs_wb.core.bspline import BSplineCurve
    from nurbs_wb.fc.convert import curve_to_part
    out = []
    for k, c in enumerate(curves):
        moved = BSplineCurve(c.degree, c.knots, c.poles + offset, c.weights)
        obj = doc.addObject("Part::Feature", "%s%d" % (prefix, k))
        obj.Shape = curve_to_part(moved).toShape()
        group.addObject(obj)
        out.append(obj)
    return out


def _check(obj):
    if not obj.isValid():
        raise RuntimeError("%s did not recompute: %s" % (obj.Name, obj.getStatusString()))


def build(doc, out_dir):
    import Part
    from nurbs_wb.features.network_surface import make_network_surface
    from nurbs_wb.features.section_surface import make_section_surface
    from nurbs_wb.fc.curve_checks import curve_deviations
    lines = []
    wing = doc.addObject("App::DocumentObjectGroup", "SectionSurfaceDemo")
    sections = _curve_objects(doc, cases.wing_sections(5), "WingProfile", wing,
                              OFFSET + [0.0, 0.0, 0.0])
    doc.recompute()
    obj = make_section_surface(sections, doc=doc, name="WingSectionSurface", solid=True)
    _check(obj)
    wing.addObject(obj)
    loft = Part.makeLoft([s.Shape.Wires[0] if s.Shape.Wires else Part.Wire(s.Shape.Edges)
                          for s in sections], False, False, False)
    loft_dev = curve_deviations(loft.Faces[0].Surface, [s.Shape.Edges[0] for s in sections])
    size = max(s.Shape.BoundBox.DiagonalLength for s in sections)
    lines.append("section surface: wing, 5 closed NACA 2412 profiles, W1 + FO across, solid "
                 "%.4g volume; poles %d x %d; sections to surface (OCC) %.2e relative; "
                 "Part.makeLoft on the same sections: %.2e relative"
                 % (obj.Shape.Volume, obj.PolesU, obj.PolesV, obj.SectionRelative,
                    loft_dev.max() / size))
    hood = doc.addObject("App::DocumentObjectGroup", "NetworkSurfaceDemo")
    u, v = cases.hood_network()
    shift = OFFSET + [8.0, -3.0, 0.0]
    u_objs = _curve_objects(doc, u, "HoodSection", hood, shift)
    v_objs = _curve_objects(doc, v, "HoodLine", hood, shift)
    doc.recompute()
    net = make_network_surface(u_objs, v_curves=v_objs, doc=doc, name="HoodNetworkSurface")
    _check(net)
    hood.addObject(net)
    lines.append("network surface: car hood, %d x %d curves, crossings 'curves', smooth "
                 "reparameterisation (%d curves moved); poles %d x %d; curves to surface "
                 "(OCC) %.2e relative; largest gap %.1e"
                 % (len(u), len(v), net.Reparameterised, net.PolesU, net.PolesV,
                    net.CurveRelative, net.MaxGap))
    return lines
