"""Task panel "Analyse curve": positional and curvature error of a B-spline edge against a
reference (thesis (4.1)-(4.9)), the curvature plot and the data parameters.

The reference is chosen in a combo box: OCC's interpolant through the same data points,
or any edge of the document.  The computation is :func:`nurbs_wb.fc.edge_analysis.
analyse_object_edge`; the plot is a matplotlib figure rendered to PNG (Agg) and shown in a
label that scales it to the panel's width, keeping its aspect (no matplotlib Qt backend
needed).  The panel changes nothing in the document.
"""
import os

import numpy as np

from nurbs_wb.errors import NurbsError
from nurbs_wb.fc.edge_analysis import analyse_object_edge
from nurbs_wb.gui.translation import CONTEXT, QT_TRANSLATE_NOOP, tr

#: the default reference: its combo text (short enough for the 264 px Combo View) and tooltip
OCC_CHOICE = QT_TRANSLATE_NOOP(CONTEXT, "OCC interpolant")
OCC_TIP = QT_TRANSLATE_NOOP(CONTEXT, "OCC's interpolant through the same data points "
                                     "(Part.BSplineCurve.interpolate)")


def reference_choices(doc, exclude=None):
    """``[(label, (obj, "EdgeN") or None)]``: the OCC option plus every edge in ``doc``."""
    out = [(OCC_CHOICE, None)]
    for o in doc.Objects:
        shape = getattr(o, "Shape", None)
        if shape is None or shape.isNull() or not o.isDerivedFrom("Part::Feature"):
            continue
        for i, _ in enumerate(shape.Edges[:50]):
            name = "Edge%d" % (i + 1)
            if exclude is not None and (o, name) == exclude:
                continue
            out.append(("%s.%s" % (o.Label, name), (o, name)))
    return out


#: inches and dpi of the plot: drawn for a narrow task pane, scaled to its width
PLOT_SIZE, PLOT_DPI = (3.6, 4.0), 100


#: values below this fraction of the plot's natural scale are round-off, drawn as zero
ROUND_OFF = 1e-9


def _plotted(values, unit):
    """``values`` with round-off (below ``ROUND_OFF * unit``) set to zero."""
    v = np.abs(np.asarray(values, dtype=float).ravel())
    return np.where(v <= ROUND_OFF * unit, 0.0, v)


def _zero_floor(ax, values, top):
    """Axis from 0; up to ``top`` when every value is zero (not a round-off scale)."""
    if not values.max() > 0:
        ax.set_ylim(0.0, top)
    else:
        ax.set_ylim(bottom=0.0)


def curvature_figure(result, title="Curvature"):
    """Matplotlib figure (Agg) of the curvature (curve vs reference) and the positional
    error; round-off (a straight reference's curvature, the error of an exact match) is
    drawn as zero."""
    from matplotlib.figure import Figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    fig = Figure(figsize=PLOT_SIZE, dpi=PLOT_DPI)
    FigureCanvasAgg(fig)
    ax1, ax2 = fig.add_subplot(211), fig.add_subplot(212)
    xi = result.curvature.xi.ravel()
    length = max(float(xi.max()), 1e-300)
    k_ref = _plotted(result.curvature.kappa_true, 1.0 / length)
    k_cur = _plotted(result.curvature.kappa_curve, 1.0 / length)
    ax1.plot(xi, k_ref, "k", lw=2, label="reference")
    ax1.plot(xi, k_cur, "r", lw=1, label="curve")
    for x in result.data_lengths:
        ax1.axvline(x, color="0.8", lw=0.5)
    _zero_floor(ax1, np.maximum(k_ref, k_cur), 1.0 / length)
    if result.curvature.straight:
        title += " (straight reference)"
    ax1.set_ylabel("absolute curvature", fontsize=8)
    ax1.set_title(title, fontsize=9)
    ax1.legend(fontsize=7)
    err = _plotted(result.positional.errors, length)
    ax2.plot(xi, err, "b", lw=1)
    _zero_floor(ax2, err, 1e-3 * length)
    ax2.set_xlabel("arc length along the reference", fontsize=8)
    ax2.set_ylabel("positional error", fontsize=8)
    for ax in (ax1, ax2):
        ax.tick_params(labelsize=7)
    fig.tight_layout()
    return fig


def curvature_plot_png(result, path, title="Curvature"):
    """Write :func:`curvature_figure` to ``path``."""
    curvature_figure(result, title).savefig(path)
    return path


_SCALED_LABEL = []


def scaled_pixmap_label():
    """A ``QLabel`` that shows its pixmap at its own width, keeping the aspect ratio (so the
    plot follows the task pane's width); ``set_image(pixmap)`` sets it."""
    if not _SCALED_LABEL:
        from PySide import QtCore, QtGui

        class ScaledPixmapLabel(QtGui.QLabel):
            def __init__(self, parent=None):
                super().__init__(parent)
                self.original = None
                self.setMinimumSize(120, 80)
                policy = QtGui.QSizePolicy(QtGui.QSizePolicy.Ignored,
                                           QtGui.QSizePolicy.Preferred)
                policy.setHeightForWidth(True)
                self.setSizePolicy(policy)
                self.setAlignment(QtCore.Qt.AlignCenter)

            def set_image(self, pixmap):
                self.original = pixmap
                self.updateGeometry()
                self._rescale()

            def clear_image(self):
                self.original = None
                self.clear()

            def hasHeightForWidth(self):
                return self.original is not None

            def heightForWidth(self, width):
                if self.original is None or self.original.width() == 0:
                    return super().heightForWidth(width)
                return int(width * self.original.height() / self.original.width())

            def sizeHint(self):
                return QtCore.QSize(200, self.heightForWidth(200))

            def resizeEvent(self, event):
                super().resizeEvent(event)
                self._rescale()

            def _rescale(self):
                if self.original is not None and self.width() > 0:
                    self.setPixmap(self.original.scaled(
                        self.width(), self.heightForWidth(self.width()),
                        QtCore.Qt.KeepAspectRatio, QtCore.Qt.SmoothTransformation))

        _SCALED_LABEL.append(ScaledPixmapLabel)
    return _SCALED_LABEL[0]()


class AnalysisPanel:
    """Task panel for one edge ``(obj, sub)``; ``reference`` preselects ``(obj, sub)``."""

    #: the panel opened last (for scripts and tests)
    last_instance = None

    def __init__(self, obj, sub, reference=None):
        from PySide import QtGui
        self.obj, self.sub = obj, sub
        type(self).last_instance = self
        self.result = None
        from nurbs_wb.tempdirs import temporary_folder
        self.png = os.path.join(temporary_folder("analysis"), "curvature.png")
        self.form = QtGui.QWidget()
        self.form.setWindowTitle(tr("Analyse curve"))
        lay = QtGui.QVBoxLayout(self.form)
        lay.addWidget(QtGui.QLabel(tr("Curve: %s.%s") % (obj.Label, sub or "Edge1")))
        lay.addWidget(QtGui.QLabel(tr("Reference:")))
        from PySide import QtCore
        self.combo = QtGui.QComboBox()
        self.choices = reference_choices(obj.Document, exclude=(obj, sub or "Edge1"))
        for i, (label, ref) in enumerate(self.choices):
            self.combo.addItem(tr(label) if ref is None else label)
            self.combo.setItemData(i, tr(OCC_TIP) if ref is None else label,
                                   QtCore.Qt.ToolTipRole)
        if reference is not None:
            for i, (_, ref) in enumerate(self.choices):
                if ref is not None and ref[0] == reference[0] and ref[1] == reference[1]:
                    self.combo.setCurrentIndex(i)
        lay.addWidget(self.combo)
        self.text = QtGui.QPlainTextEdit()
        self.text.setReadOnly(True)
        self.text.setMinimumHeight(140)
        lay.addWidget(self.text)
        self.plot = scaled_pixmap_label()
        lay.addWidget(self.plot)
        self.combo.currentIndexChanged.connect(self.update)
        self.update()

    def current_reference(self):
        return self.choices[max(0, self.combo.currentIndex())][1]

    def update(self, *args):
        """Recompute the analysis for the chosen reference and refresh the widgets."""
        from PySide import QtCore, QtGui
        self.combo.setToolTip(self.combo.itemData(max(0, self.combo.currentIndex()),
                                                  QtCore.Qt.ToolTipRole) or "")
        try:
            self.result = analyse_object_edge(self.obj, self.sub, self.current_reference())
        except NurbsError as exc:
            self.result = None
            self.text.setPlainText(tr("Cannot analyse: %s") % exc)
            self.plot.clear_image()
            return
        self.text.setPlainText("\n".join(self.result.summary_lines()))
        curvature_plot_png(self.result, self.png, "Curvature of %s" % self.obj.Label)
        self.plot.set_image(QtGui.QPixmap(self.png))

    def getStandardButtons(self):
        from PySide import QtGui
        return int(QtGui.QDialogButtonBox.Close)

    def accept(self):
        return self.reject()

    def reject(self):
        import FreeCADGui
        from nurbs_wb.tempdirs import remove_folder
        remove_folder(os.path.dirname(self.png))
        FreeCADGui.Control.closeDialog()
        return True


def show_panel(obj, sub, reference=None):
    """Open the panel (GUI only); returns it."""
    from nurbs_wb.gui.taskpanel_base import show_panel
    return show_panel(AnalysisPanel(obj, sub, reference))

