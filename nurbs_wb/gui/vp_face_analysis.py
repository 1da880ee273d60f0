"""View provider of the face analysis: the coloured (or striped) triangulation and a legend,
drawn with Coin nodes (docs/methods.md#analysis-maps, docs/methods.md#analysis-zebra).

The object stores the triangulation and per-vertex colours or stripe coordinates
(:mod:`nurbs_wb.features.face_analysis`); ``updateData`` rebuilds

* the map: ``SoCoordinate3`` + ``SoNormal`` + ``SoMaterial`` (one diffuse colour per vertex,
  ``PER_VERTEX_INDEXED``) + ``SoIndexedFaceSet``; for zebra stripes a black-and-white
  ``SoTexture2`` with one ``SoTextureCoordinate2`` per vertex instead of the colours;
* the legend: a colour bar beside the faces' bounding box, turned towards the camera
  (``SoVRMLBillboard``), with the range's values as ``SoText2`` labels (not for zebra
  stripes);
* the reference points of a point-set deviation as coloured markers.
"""
from nurbs_wb.gui.vp_base import EditableViewProvider

#: stripe texture: pixels per half period (black, then white)
STRIPE_PIXELS = 32
#: legend: colour bar segments and labelled ticks
LEGEND_SEGMENTS = 32
LEGEND_TICKS = 5


def legend_labels(obj):
    """``[(value, text)]`` of the legend ticks (empty for zebra stripes)."""
    import numpy as np
    if obj.Mode == "Zebra":
        return []
    vals = np.linspace(obj.UsedMin, obj.UsedMax, LEGEND_TICKS)
    return [(float(v), "%.4g" % v) for v in vals]


class ViewProviderFaceAnalysis(EditableViewProvider):
    """Coin display of a :class:`nurbs_wb.features.face_analysis.FaceAnalysis`."""

    icon = "NurbsWB_FaceAnalysis"
    edit_text = "Edit face analysis"

    #: height of the colour bar relative to the faces' size
    LEGEND_SIZE = 0.6

    def task_panel(self, obj):
        from nurbs_wb.gui.analysis_taskpanel import AnalysisTaskPanel
        return AnalysisTaskPanel(obj, via_edit=True)

    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        self.root = coin.SoSeparator()
        hints = coin.SoShapeHints()
        hints.vertexOrdering = coin.SoShapeHints.COUNTERCLOCKWISE
        hints.shapeType = coin.SoShapeHints.UNKNOWN_SHAPE_TYPE
        self.root.addChild(hints)
        self.map = coin.SoSeparator()
        self.legend = coin.SoSeparator()
        self.markers = coin.SoSeparator()
        for node in (self.map, self.legend, self.markers):
            self.root.addChild(node)
        vobj.addDisplayMode(self.root, "Analysis")
        self._refresh(vobj.Object)

    def getDisplayModes(self, vobj):
        return ["Analysis"]

    def getDefaultDisplayMode(self):
        return "Analysis"

    def setDisplayMode(self, mode):
        return mode

    def updateData(self, obj, prop):
        if prop in ("VertexColours", "ZebraCoordinates", "MeshPoints", "MarkerColours",
                    "UsedMin", "UsedMax", "ShowLegend"):
            self._refresh(obj)

    # -- nodes ---------------------------------------------------------------------------
    def _refresh(self, obj):
        if not hasattr(self, "map") or obj is None:
            return
        self.map.removeAllChildren()
        self.legend.removeAllChildren()
        self.markers.removeAllChildren()
        pts = [(p.x, p.y, p.z) for p in obj.MeshPoints]
        if not pts:
            return
        self._build_map(obj, pts)
        if obj.Mode != "Zebra" and getattr(obj, "ShowLegend", True):
            self._build_legend(obj, pts, self.LEGEND_SIZE)
        if obj.MarkerPoints:
            self._build_markers(obj)

    def _build_map(self, obj, pts):
        from pivy import coin
        coords = coin.SoCoordinate3()
        coords.point.setValues(0, len(pts), pts)
        normals = coin.SoNormal()
        nrm = [(n.x, n.y, n.z) for n in obj.MeshNormals]
        normals.vector.setValues(0, len(nrm), nrm)
        nbind = coin.SoNormalBinding()
        nbind.value = coin.SoNormalBinding.PER_VERTEX_INDEXED
        tri = list(obj.MeshTriangles)
        index = []
        for i in range(0, len(tri), 3):
            index.extend((tri[i], tri[i + 1], tri[i + 2], -1))
        faces = coin.SoIndexedFaceSet()
        faces.coordIndex.setValues(0, len(index), index)
        for node in (coords, normals, nbind):
            self.map.addChild(node)
        if obj.Mode == "Zebra":
            mat = coin.SoMaterial()
            mat.diffuseColor = (1.0, 1.0, 1.0)
            mat.specularColor = (0.0, 0.0, 0.0)
            self.map.addChild(mat)
            tex = coin.SoTexture2()
            img = (b"\x00" * STRIPE_PIXELS) + (b"\xff" * STRIPE_PIXELS)
            tex.image.setValue(coin.SbVec2s(2 * STRIPE_PIXELS, 1), 1, img)
            tex.wrapS = coin.SoTexture2.REPEAT
            tex.model = coin.SoTexture2.MODULATE
            self.map.addChild(tex)
            tc = coin.SoTextureCoordinate2()
            z = [(0.5 * float(s), 0.5) for s in obj.ZebraCoordinates]
            tc.point.setValues(0, len(z), z)
            self.map.addChild(tc)
            tb = coin.SoTextureCoordinateBinding()
            tb.value = coin.SoTextureCoordinateBinding.PER_VERTEX_INDEXED
            self.map.addChild(tb)
        else:
            mat = coin.SoMaterial()
            cols = [tuple(c[:3]) for c in obj.VertexColours]
            mat.diffuseColor.setValues(0, len(cols), cols)
            mat.specularColor = (0.0, 0.0, 0.0)
            self.map.addChild(mat)
            mb = coin.SoMaterialBinding()
            mb.value = coin.SoMaterialBinding.PER_VERTEX_INDEXED
            self.map.addChild(mb)
        self.map.addChild(faces)

    def _build_legend(self, obj, pts, rel):
        """Colour bar beside the faces, always facing the camera (``SoVRMLBillboard``)."""
        import numpy as np
        from pivy import coin
        from nurbs_wb.core.analysis_maps import colours
        P = np.array(pts)
        lo, hi = P.min(axis=0), P.max(axis=0)
        size = float(np.linalg.norm(hi - lo)) or 1.0
        h, w = rel * size, 0.06 * size
        place = coin.SoTranslation()
        place.translation = tuple(float(x) for x in 0.5 * (lo + hi) + 0.5 * size * np.array(
            [1.0, 0.0, 0.0]))
        board = coin.SoVRMLBillboard()
        board.axisOfRotation = (0.0, 0.0, 0.0)
        self.legend.addChild(place)
        self.legend.addChild(board)
        x0, y0 = 0.0, -0.5 * h
        t = np.linspace(0.0, 1.0, LEGEND_SEGMENTS + 1)
        vals = obj.UsedMin + t * (obj.UsedMax - obj.UsedMin)
        cols = colours(vals, obj.UsedMin, obj.UsedMax, obj.ColourScheme.lower())
        verts, vcols = [], []
        for ti, c in zip(t, cols):
            y = y0 + ti * h
            verts += [(x0, y, 0.0), (x0 + w, y, 0.0)]
            vcols += [tuple(c), tuple(c)]
        light = coin.SoLightModel()
        light.model = coin.SoLightModel.BASE_COLOR
        coords = coin.SoCoordinate3()
        coords.point.setValues(0, len(verts), verts)
        mat = coin.SoMaterial()
        mat.diffuseColor.setValues(0, len(vcols), vcols)
        mb = coin.SoMaterialBinding()
        mb.value = coin.SoMaterialBinding.PER_VERTEX
        strip = coin.SoQuadMesh()
        strip.verticesPerRow = 2
        strip.verticesPerColumn = len(t)
        text_col = coin.SoBaseColor()
        text_col.rgb = (0.0, 0.0, 0.0)
        for node in (light, coords, mat, mb, strip, text_col):
            board.addChild(node)
        span = obj.UsedMax - obj.UsedMin
        labels = legend_labels(obj)
        items = [((x0 + 1.3 * w, y0 + (0.0 if span == 0 else (v - obj.UsedMin) / span) * h),
                  label + ("   " + obj.Mode if i == len(labels) - 1 else ""))
                 for i, (v, label) in enumerate(labels)]
        for (x, y), label in items:
            sep = coin.SoSeparator()
            tr = coin.SoTranslation()
            tr.translation = (x, y, 0.0)
            txt = coin.SoText2()
            txt.string = label
            sep.addChild(tr)
            sep.addChild(txt)
            board.addChild(sep)

    def _build_markers(self, obj):
        from pivy import coin
        pts = [(p.x, p.y, p.z) for p in obj.MarkerPoints]
        cols = [tuple(c[:3]) for c in obj.MarkerColours]
        style = coin.SoDrawStyle()
        style.pointSize = 7
        coords = coin.SoCoordinate3()
        coords.point.setValues(0, len(pts), pts)
        mat = coin.SoMaterial()
        mat.diffuseColor.setValues(0, len(cols), cols)
        mb = coin.SoMaterialBinding()
        mb.value = coin.SoMaterialBinding.PER_VERTEX
        ps = coin.SoPointSet()
        for node in (style, coords, mat, mb, ps):
            self.markers.addChild(node)
