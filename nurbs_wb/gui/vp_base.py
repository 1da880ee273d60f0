"""What the view providers share: icon, no pickled state, editing in a task panel, and
the Coin nodes of point markers and polylines.

* :class:`ViewProviderBase`: keeps ``Object``/``ViewObject`` on attach, ``getIcon`` from
  the class attribute ``icon``, ``dumps``/``loads`` save nothing
  (:class:`nurbs_wb.features.base.NoSavedState`).
* :class:`EditableViewProvider`: ``setEdit`` shows ``task_panel(obj)`` (double click or
  the context-menu action ``edit_text``), ``unsetEdit`` closes it.
* :class:`PolesAndPointsViewProvider`: an editable one that overlays the poles and the
  data points (curves, surfaces).
* :func:`polyline_switch`, :func:`markers_switch`, :func:`set_points`,
  :func:`set_polylines`, :func:`show`: the Coin pieces (``pivy.coin`` passed in, so this
  module imports without a GUI).
"""
import nurbs_wb
from nurbs_wb.features.base import NoSavedState, add_properties


class ViewProviderBase(NoSavedState):
    """Icon ``icon`` (a name under resources/icons), no state of its own."""

    icon = "NurbsWB"

    def __init__(self, vobj):
        vobj.Proxy = self

    def attach(self, vobj):
        from nurbs_wb.gui.progress import install
        install()           # a document opened without the workbench: GUI progress too
        self.Object = vobj.Object
        self.ViewObject = vobj

    def getIcon(self):
        return nurbs_wb.icon_path(self.icon)


class EditableViewProvider(ViewProviderBase):
    """Edits the object in ``task_panel(obj)`` (double click, or ``edit_text`` in the menu)."""

    edit_text = "Edit"

    def task_panel(self, obj):
        """The task panel editing ``obj`` (opened by ``setEdit``)."""
        raise NotImplementedError

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        from nurbs_wb.gui.taskpanel_base import show_panel
        show_panel(self.task_panel(vobj.Object))
        return True

    def unsetEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        import FreeCADGui
        from nurbs_wb.gui.edit_session import stop_sessions
        stop_sessions(vobj.Object)      # the 3D edit mode ends with the edit
        FreeCADGui.Control.closeDialog()
        return True

    def doubleClicked(self, vobj):
        import FreeCADGui
        if FreeCADGui.Control.activeDialog():
            return False
        FreeCADGui.ActiveDocument.setEdit(vobj.Object.Name, 0)
        return True

    def setupContextMenu(self, vobj, menu):
        from PySide import QtGui
        action = QtGui.QAction(self.edit_text, menu)
        action.triggered.connect(lambda: self.doubleClicked(vobj))
        menu.addAction(action)


# -- Coin nodes ---------------------------------------------------------------------------

def _switch(coin, nodes):
    switch = coin.SoSwitch()
    sep = coin.SoSeparator()
    for node in nodes:
        sep.addChild(node)
    switch.addChild(sep)
    return switch


def _color(coin, rgb):
    color = coin.SoBaseColor()
    color.rgb.setValue(*rgb)
    return color


def _markers(coin, kind):
    markers = coin.SoMarkerSet()
    markers.markerIndex = getattr(coin.SoMarkerSet, kind, 0)
    return markers


def polyline_switch(coin, rgb, line_width=1.0, pattern=None, marker=None):
    """``(switch, coords, lines)``: polylines in colour ``rgb``, optionally dashed
    (``pattern``) and with a ``marker`` (e.g. ``"SQUARE_FILLED_7_7"``) at each vertex."""
    style = coin.SoDrawStyle()
    style.lineWidth = line_width
    if pattern is not None:
        style.linePattern = pattern
    coords, lines = coin.SoCoordinate3(), coin.SoLineSet()
    nodes = [_color(coin, rgb), style, coords, lines]
    if marker:
        nodes.append(_markers(coin, marker))
    return _switch(coin, nodes), coords, lines


def markers_switch(coin, rgb, marker="CIRCLE_FILLED_7_7"):
    """``(switch, coords)``: point markers in colour ``rgb``."""
    coords = coin.SoCoordinate3()
    return _switch(coin, [_color(coin, rgb), coords, _markers(coin, marker)]), coords


def set_points(coords, xyz):
    """Replace the points of an ``SoCoordinate3`` by ``xyz`` ``[(x, y, z)]``."""
    coords.point.deleteValues(0)
    if len(xyz):
        coords.point.setValues(0, len(xyz), xyz)


def set_polylines(coords, lines, xyz, counts):
    """Polylines of ``counts`` consecutive points of ``xyz`` each."""
    set_points(coords, xyz)
    lines.numVertices.deleteValues(0)
    if len(xyz) and len(counts):
        lines.numVertices.setValues(0, len(counts), counts)


def show(switch, visible):
    """Show or hide the children of an ``SoSwitch``."""
    switch.whichChild = 0 if visible else -1


#: objects with more data points than this start with their point and pole overlays hidden
#: (thousands of markers make every redraw of the 3D view slow; the view properties turn
#: them on)
OVERLAY_LIMIT = 5000


class PolesAndPointsViewProvider(EditableViewProvider):
    """Editable view provider that overlays the poles (as polylines) and the data points.

    Both overlays are Coin nodes under the object's ``RootNode``, each behind an
    ``SoSwitch`` driven by a boolean view property (``poles_property``,
    ``"ShowDataPoints"``) *and* the object's visibility.  With ``overlays_on_top`` they sit
    in an ``SoAnnotation`` (drawn after the scene, without depth test), so that a surface
    does not hide its own control net.  Subclasses give
    ``pole_polylines(obj) -> (xyz, counts)``, the name of the object's point list
    (``points_property``) and the properties (``view_properties``, ``shown_by_default``:
    on for a new object, except the two overlays of one with more than
    :data:`OVERLAY_LIMIT` points).
    """

    poles_property = "ShowControlPolygon"
    points_property = "DataPoints"
    view_properties = ()
    shown_by_default = ()
    poles_style = {"rgb": (0.85, 0.3, 0.1)}
    overlays_on_top = False

    def __init__(self, vobj):
        self._add_view_properties(vobj)
        vobj.Proxy = self

    def _add_view_properties(self, vobj):
        names = add_properties(vobj, self.view_properties)
        large = bool(names) and len(getattr(getattr(vobj, "Object", None), self.points_property,
                                            ())) > OVERLAY_LIMIT
        for name in names:
            if name in self.shown_by_default and not (
                    large and name in (self.poles_property, "ShowDataPoints")):
                setattr(vobj, name, True)

    def pole_polylines(self, obj):
        """``(points [(x, y, z)], polyline lengths)`` of the poles to draw."""
        raise NotImplementedError

    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        self._add_view_properties(vobj)
        self.poles_switch, self.poles_coords, self.poles_lines = polyline_switch(
            coin, **self.poles_style)
        self.points_switch, self.points_coords = markers_switch(coin, (0.1, 0.2, 0.9))
        parent = vobj.RootNode
        if self.overlays_on_top:
            parent = coin.SoAnnotation()
            vobj.RootNode.addChild(parent)
        parent.addChild(self.poles_switch)
        parent.addChild(self.points_switch)
        self._refresh(vobj.Object)
        self.apply_switches(vobj)

    def apply_switches(self, vobj):
        if not hasattr(self, "poles_switch"):
            return
        # the overlays hang under RootNode, so they follow the object's visibility here
        visible = bool(getattr(vobj, "Visibility", True))
        show(self.poles_switch, visible and getattr(vobj, self.poles_property, False))
        show(self.points_switch, visible and getattr(vobj, "ShowDataPoints", False))

    def _refresh(self, obj):
        if not hasattr(self, "poles_coords"):
            return
        set_polylines(self.poles_coords, self.poles_lines, *self.pole_polylines(obj))
        set_points(self.points_coords,
                   [(v.x, v.y, v.z) for v in getattr(obj, self.points_property, [])])

    def updateData(self, obj, prop):
        if prop in ("Shape", self.points_property):
            self._refresh(obj)
        if prop == "Shape":
            from nurbs_wb.gui.edit_session import object_changed
            object_changed(obj)         # a running 3D edit mode follows the object

    def onChanged(self, vobj, prop):
        if prop in (self.poles_property, "ShowDataPoints", "Visibility"):
            self.apply_switches(vobj)
