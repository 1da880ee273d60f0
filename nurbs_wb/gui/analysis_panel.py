"""Task panel "Analyse curve": positional and curvature error of a B-spline edge against a
reference (thesis (4.1)-(4.9)), the curvature plot and the data parameters.

The reference is chosen in a combo box: OCC's interpolant through the same data points,
or any edge of the document.  The computation is :func:`nurbs_wb.fc.edge_analysis.
analyse_object_edge`; the plot is a matplotlib figure rendered to PNG (Agg) and shown in a
``QLabel`` (no matplotlib Qt backend needed).  The panel changes nothing in the document.
"""
import os

from nurbs_wb.errors import NurbsError
from nurbs_wb.fc.edge_analysis import analyse_object_edge
from nurbs_wb.gui.translation import tr

OCC_CHOICE = "OCC interpolant through the same points"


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


def curvature_plot_png(result, path, title="Curvature"):
    """Write the curvature (interpolant vs reference) and error plot to ``path``."""
    from matplotlib.figure import Figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    fig = Figure(figsize=(6.4, 4.2), dpi=80)
    FigureCanvasAgg(fig)
    ax1, ax2 = fig.add_subplot(211), fig.add_subplot(212)
    xi = result.curvature.xi.ravel()
    ax1.plot(xi, abs(result.curvature.kappa_true.ravel()), "k", lw=2, label="reference")
    ax1.plot(xi, abs(result.curvature.kappa_curve.ravel()), "r", lw=1, label="curve")
    for x in result.data_lengths:
        ax1.axvline(x, color="0.8", lw=0.5)
    ax1.set_ylabel("|curvature|")
    ax1.set_title(title)
    ax1.legend(fontsize=8)
    ax2.plot(xi, result.positional.errors.ravel(), "b", lw=1)
    ax2.set_xlabel("arc length along the reference")
    ax2.set_ylabel("positional error")
    fig.tight_layout()
    fig.savefig(path)
    return path


class AnalysisPanel:
    """Task panel for one edge ``(obj, sub)``; ``reference`` preselects ``(obj, sub)``."""

    def __init__(self, obj, sub, reference=None):
        from PySide import QtGui
        self.obj, self.sub = obj, sub
        self.result = None
        from nurbs_wb.tempdirs import temporary_folder
        self.png = os.path.join(temporary_folder("analysis"), "curvature.png")
        self.form = QtGui.QWidget()
        self.form.setWindowTitle(tr("Analyse curve"))
        lay = QtGui.QVBoxLayout(self.form)
        lay.addWidget(QtGui.QLabel(tr("Curve: %s.%s") % (obj.Label, sub or "Edge1")))
        lay.addWidget(QtGui.QLabel(tr("Reference:")))
        self.combo = QtGui.QComboBox()
        self.choices = reference_choices(obj.Document, exclude=(obj, sub or "Edge1"))
        for label, _ in self.choices:
            self.combo.addItem(label)
        if reference is not None:
            for i, (_, ref) in enumerate(self.choices):
                if ref is not None and ref[0] == reference[0] and ref[1] == reference[1]:
                    self.combo.setCurrentIndex(i)
        lay.addWidget(self.combo)
        self.text = QtGui.QPlainTextEdit()
        self.text.setReadOnly(True)
        self.text.setMinimumHeight(140)
        lay.addWidget(self.text)
        self.plot = QtGui.QLabel()
        self.plot.setMinimumSize(320, 200)
        lay.addWidget(self.plot)
        self.combo.currentIndexChanged.connect(self.update)
        self.update()

    def current_reference(self):
        return self.choices[max(0, self.combo.currentIndex())][1]

    def update(self, *args):
        """Recompute the analysis for the chosen reference and refresh the widgets."""
        from PySide import QtGui
        try:
            self.result = analyse_object_edge(self.obj, self.sub, self.current_reference())
        except NurbsError as exc:
            self.result = None
            self.text.setPlainText(tr("Cannot analyse: %s") % exc)
            self.plot.clear()
            return
        self.text.setPlainText("\n".join(self.result.summary_lines()))
        curvature_plot_png(self.result, self.png, "Curvature of %s" % self.obj.Label)
        self.plot.setPixmap(QtGui.QPixmap(self.png))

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
    import FreeCADGui
    panel = AnalysisPanel(obj, sub, reference)
    FreeCADGui.Control.showDialog(panel)
    return panel

