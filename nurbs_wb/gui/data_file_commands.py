"""*Re-link data file*: confirm or replace the data file of objects that a reopened
document did not read (docs/methods.md#decision-file-safety).

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import Command, ask_open_file, report_error


def objects_to_relink(doc):
    """The selected objects that read a data file, else every object of ``doc`` whose
    file needs confirmation."""
    import FreeCADGui
    from nurbs_wb.features.data_file import data_file_objects, needs_confirmation
    readers = data_file_objects(doc)
    chosen = [o for o in FreeCADGui.Selection.getSelection() if o in readers]
    return chosen or [o for o in readers if needs_confirmation(o)]


class RelinkDataFileCommand(Command):
    """Confirm the data file of an object (read it from now on) or choose another."""

    name = "NurbsWB_RelinkDataFile"
    menu = "Re-link data file"
    tip = ("Confirm the points/grid/patch file of the selected objects (or of every object "
           "whose file was not read when the document was opened), or choose another file")

    def Activated(self):
        from PySide import QtGui
        import FreeCADGui
        doc = FreeCAD.ActiveDocument
        objs = objects_to_relink(doc)
        if not objs:
            report_error("no object of this document waits for a data file; select an "
                         "object to link it to another file")
            return
        for obj in objs:
            proxy = obj.Proxy
            path = proxy.data_file_path(obj)
            answer = QtGui.QMessageBox.question(
                FreeCADGui.getMainWindow(), self.menu,
                "%s reads the file\n%s\n\nRead this file (Yes), choose another one (No) or "
                "leave it (Cancel)?" % (obj.Label, path),
                QtGui.QMessageBox.Yes | QtGui.QMessageBox.No | QtGui.QMessageBox.Cancel)
            if answer == QtGui.QMessageBox.Cancel:
                continue
            new = None
            if answer == QtGui.QMessageBox.No:
                new = ask_open_file("Data file for %s" % obj.Label,
                                    "Data files (*.csv *.txt *.xyz *.bpt);;All files (*)")
                if not new:
                    continue
            proxy.relink(obj, new)
            if not obj.isValid():
                report_error(obj.getStatusString())


COMMANDS = {RelinkDataFileCommand.name: RelinkDataFileCommand()}
TOOLBAR = [RelinkDataFileCommand.name]
