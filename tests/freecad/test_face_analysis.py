"""Headless FreeCAD: face analysis (docs/methods.md#analysis-curvature,
docs/methods.md#analysis-maps, docs/methods.md#analysis-zebra) -- curvature at the vertices of
any Part face against the analytic values (sphere, cylinder, torus; their own surfaces and
their NURBS conversions), the deviation and zebra maps, the display object's life cycle."""
import numpy as np
import pytest
from conftest import assert_valid

import FreeCAD
import Part

from nurbs_wb.errors import NurbsError
from nurbs_wb.fc.face_analysis import analyse_faces, face_mesh
from nurbs_wb.features.face_analysis import make_face_analysis

R, r = 10.0, 3.0
PLACEMENT = FreeCAD.Placement(FreeCAD.Vector(1, 2, 3), FreeCAD.Rotation(FreeCAD.Vector(1, 1, 0), 30))


def _shape(kind):
    s = {"sphere": lambda: Part.makeSphere(R), "cylinder": lambda: Part.makeCylinder(R, 7.0),
         "torus": lambda: Part.makeTorus(R, r)}[kind]()
    s.Placement = PLACEMENT
    return s


def _truth(kind, P):
    """Analytic (K, |H|, max|k|) at global points P."""
    inv = PLACEMENT.inverse()
    Q = np.array([list(inv.multVec(FreeCAD.Vector(*p))) for p in P])
    if kind == "sphere":
        one = np.ones(len(Q))
        return one / R ** 2, one / R, one / R
    if kind == "cylinder":
        z = np.zeros(len(Q))
        return z, z + 0.5 / R, z + 1 / R
    cosv = (np.hypot(Q[:, 0], Q[:, 1]) - R) / r
    k2 = cosv / (R + r * cosv)
    return k2 / r, np.abs(0.5 * (1 / r + k2)), np.full(len(Q), 1 / r)


@pytest.mark.parametrize("kind", ["sphere", "cylinder", "torus"])
@pytest.mark.parametrize("nurbs", [False, True])
def test_curvature_maps_are_analytic(kind, nurbs):
    face = _shape(kind).Faces[0]
    if nurbs:
        face = face.toNurbs().Faces[0]
    got = [analyse_faces([face], m, deflection=0.1).values for m in
           ("Gaussian curvature", "Mean curvature", "Max abs curvature")]
    P = face_mesh(face, 0.1)[0]
    want = _truth(kind, P)
    ok = np.isfinite(got[0])
    if kind == "sphere":          # away from the degenerate poles
        ok &= np.abs((P - np.array([1, 2, 3])) @ np.array(PLACEMENT.Rotation.multVec(
            FreeCAD.Vector(0, 0, 1)))) < 0.99 * R
    assert ok.sum() > 100
    for g, w, unit in zip((got[0], np.abs(got[1]), got[2]), want, (1 / R ** 2, 1 / R, 1 / R)):
        g, w = g[ok], w[ok]
        zero = w == 0
        assert np.all(np.abs(g[~zero] - w[~zero]) <= 1e-9 * np.abs(w[~zero]))
        assert np.all(np.abs(g[zero]) <= 1e-9 * unit)


def test_deviation_zebra_and_point_set(doc):
    big = doc.addObject("Part::Feature", "Sphere")
    big.Shape = Part.makeSphere(R)
    small = doc.addObject("Part::Feature", "Inner")
    small.Shape = Part.makeSphere(R - 0.5)
    dev = make_face_analysis([(small, "Face1")], reference=[(big, "Face1")], mode="Deviation",
                             SymmetricRange=True, doc=doc)
    assert_valid(dev)
    assert dev.Minimum == pytest.approx(-0.5, abs=1e-9)
    assert dev.Maximum == pytest.approx(-0.5, abs=1e-9)
    assert dev.UsedMin == pytest.approx(-0.5, abs=1e-6) and dev.UsedMax == pytest.approx(0.5)
    assert len(dev.VertexColours) == dev.Vertices == len(dev.MeshPoints)
    zebra = make_face_analysis([big], mode="Zebra", stripes=8, doc=doc)
    assert_valid(zebra)
    z = np.array(zebra.ZebraCoordinates)
    assert len(z) == zebra.Vertices and np.ptp(z) > 4       # several stripes on a sphere
    pts = doc.addObject("Part::Feature", "Pts")
    pts.Shape = Part.Compound([Part.Vertex(FreeCAD.Vector(R + d, 0, 0)) for d in (0.1, 0.3)])
    ps = make_face_analysis([big], reference=[pts], mode="Deviation", doc=doc)
    assert_valid(ps)
    assert len(ps.MarkerPoints) == 2 and ps.Maximum == pytest.approx(0.3, abs=1e-9)


def test_save_reopen_and_recompute_when_the_face_changes(doc, reopen_recompute):
    src = doc.addObject("Part::Feature", "Ball")
    src.Shape = Part.makeSphere(R)
    ana = make_face_analysis([src], mode="Mean curvature", doc=doc)
    assert_valid(ana)
    assert ana.Maximum == pytest.approx(-0.1, rel=1e-9)
    again, = reopen_recompute(doc, ana)
    assert again.Mode == "Mean curvature" and again.Maximum == pytest.approx(-0.1, rel=1e-9)
    d2 = again.Document
    d2.getObject("Ball").Shape = Part.makeSphere(2 * R)
    d2.recompute()
    assert_valid(again)
    assert again.Maximum == pytest.approx(-0.05, rel=1e-9)


def test_bad_input_is_refused_and_leaves_no_object(doc):
    src = doc.addObject("Part::Feature", "Ball")
    src.Shape = Part.makeSphere(R)
    wire = doc.addObject("Part::Feature", "Wire")
    wire.Shape = Part.makeCircle(2.0)
    n = len(doc.Objects)
    for source, kw in (([wire], {}), ([(src, "Edge1")], {}),
                       ([src], dict(mode="Deviation")),
                       ([src], dict(AutoRange=False, RangeMin=1.0, RangeMax=0.0)),
                       ([src], dict(mode="Hue"))):
        with pytest.raises(NurbsError):
            make_face_analysis(source, doc=doc, name="Bad", **kw)
        assert len(doc.Objects) == n


def test_progress_and_cancel():
    from nurbs_wb.core.progress import Progress
    from nurbs_wb.errors import Cancelled
    faces = [Part.makeSphere(R - 0.5).Faces[0]]
    ref = [Part.makeSphere(R).Faces[0]]
    seen = []
    analyse_faces(faces, "Deviation", reference_faces=ref,
                  progress=Progress(report=lambda f, t: seen.append(f), interval=0))
    assert seen[-1] == 1.0 and seen == sorted(seen) and len(seen) > 3
    with pytest.raises(Cancelled):
        analyse_faces(faces, "Deviation", reference_faces=ref,
                      progress=Progress(cancelled=lambda: True))


def _primitive(doc, kind, placement=None):
    obj = doc.addObject("Part::" + kind, kind)
    if placement is not None:
        obj.Placement = placement
    doc.recompute()
    return obj


def _revolved_bspline():
    c = Part.BSplineCurve()
    c.interpolate([FreeCAD.Vector(*p) for p in ((3, 0, 0), (4, 0, 2), (3.5, 0, 4), (5, 0, 6))])
    return c.toShape().revolve(FreeCAD.Vector(), FreeCAD.Vector(0, 0, 1), 360)


def _faces_of_every_kind(doc):
    """``(label, face, centre)``: faces of the primitives' solids (``centre`` inside, for the
    outward normals), with a Placement, mirrored (indirect frames), reversed, revolved."""
    out = []
    for kind in ("Cylinder", "Box", "Cone", "Sphere", "Torus"):
        for pl in (None, PLACEMENT):
            obj = _primitive(doc, kind, pl)
            centre = np.array(list(obj.Shape.BoundBox.Center)) if kind != "Torus" else None
            out += [("%s%s.Face%d" % (kind, "" if pl is None else "+placed", i + 1), f, centre)
                    for i, f in enumerate(obj.Shape.Faces)]
    cyl = doc.getObject("Cylinder")
    mirrored = cyl.Shape.mirror(FreeCAD.Vector(), FreeCAD.Vector(1, 0, 0))
    out += [("mirrored Cylinder.Face%d" % (i + 1), f, np.array(list(mirrored.BoundBox.Center)))
            for i, f in enumerate(mirrored.Faces)]
    out += [("reversed Cylinder.Face1", cyl.Shape.Faces[0].reversed(), None)]
    rev = _revolved_bspline()
    out += [("revolved B-spline", rev.Faces[0], None),
            ("revolved B-spline as NURBS", rev.toNurbs().Faces[0], None)]
    return out


def test_every_kind_of_face_matches_occ(doc):
    """Every face kind (seams, caps, indirect frames of Part::Cylinder and mirrored shapes,
    Placements, reversed faces, surfaces of revolution): the maps build, the curvatures
    equal OCC's (GeomLProp, at the same parameters), the normals equal the face's own
    ``normalAt`` (orientation included) and point out of the solids."""
    for label, face, centre in _faces_of_every_kind(doc):
        P, T, uv = face_mesh(face, 0.05)
        K = analyse_faces([face], "Gaussian curvature", deflection=0.05).values
        rec = analyse_faces([face], "Mean curvature", deflection=0.05)
        zebra = analyse_faces([face], "Zebra", deflection=0.05)
        assert np.allclose(zebra.points, P) and np.all(np.isfinite(zebra.zebra)), label
        sign = -1.0 if face.Orientation == "Reversed" else 1.0
        s = face.Surface
        pick = np.linspace(0, len(P) - 1, 60).astype(int)
        for i in pick:
            if not np.isfinite(K[i]):
                continue
            a, b = map(float, uv[i])
            scale = 1.0 / max(1.0, face.BoundBox.DiagonalLength) ** 2
            assert abs(K[i] - s.curvature(a, b, "Gauss")) <= 1e-7 * scale, label
            assert abs(rec.values[i] - sign * s.curvature(a, b, "Mean")) <= 1e-7, label
            assert np.allclose(rec.normals[i], list(face.normalAt(a, b)), atol=1e-9), label
        if centre is not None:
            good = np.isfinite(rec.normals[:, 0])
            assert np.all(np.einsum("ij,ij->i", rec.normals[good], P[good] - centre) > 0), label


@pytest.mark.parametrize("pl", [None, PLACEMENT])
def test_cylinder_and_sphere_primitives_have_the_analytic_curvature(doc, pl):
    """``Part::Cylinder`` (its lateral face has an indirect frame) and ``Part::Sphere`` as
    whole objects: K = 0, H = −1/(2r) on the lateral face (outward normal), 0 on the caps;
    K = 1/r², H = −1/r on the sphere; the display objects recompute."""
    from nurbs_wb.fc.face_analysis import shape_faces
    cyl, sph = _primitive(doc, "Cylinder", pl), _primitive(doc, "Sphere", pl)
    rc, rs = cyl.Radius.Value, sph.Radius.Value
    faces = shape_faces([(cyl, ())])
    K = analyse_faces(faces, "Gaussian curvature", deflection=0.02).values
    H = analyse_faces(faces, "Mean curvature", deflection=0.02).values
    lateral = np.concatenate([np.full(len(face_mesh(f, 0.02)[0]), i == 0)
                              for i, f in enumerate(faces)])
    assert np.allclose(K, 0, atol=1e-12)
    assert np.allclose(H[lateral], -0.5 / rc, rtol=1e-12) and np.allclose(H[~lateral], 0)
    faces = shape_faces([(sph, ())])
    K = analyse_faces(faces, "Gaussian curvature", deflection=0.02).values
    H = analyse_faces(faces, "Mean curvature", deflection=0.02).values
    ok = np.isfinite(K)
    assert ok.sum() > 100
    assert np.allclose(K[ok], 1 / rs ** 2, rtol=1e-9)
    assert np.allclose(H[ok], -1 / rs, rtol=1e-9)
    for obj, sub in ((cyl, ()), (cyl, ("Face1",)), (sph, ())):
        for mode in ("Gaussian curvature", "Zebra"):
            fa = make_face_analysis([(obj, sub)], mode=mode)
            doc.recompute()
            assert_valid(fa)
            assert fa.Vertices > 100
