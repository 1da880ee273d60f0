"""*NURBS > Help*: the workbench's help page (``docs/help.html``) in the web browser.

``COMMANDS`` is registered by :mod:`nurbs_wb.gui.workbench` (menu only, no toolbar).
"""
import os

import nurbs_wb
from nurbs_wb.gui.command_base import Command, report_error
from nurbs_wb.gui.translation import QT_TRANSLATE_NOOP

#: the help page
HELP_PAGE = os.path.join(nurbs_wb.ROOT_DIR, "docs", "help.html")


def open_in_browser(path):
    """Open the local file ``path`` in the user's web browser; False if that failed."""
    from PySide import QtCore, QtGui
    return bool(QtGui.QDesktopServices.openUrl(QtCore.QUrl.fromLocalFile(path)))


class HelpCommand(Command):
    """Open the help page."""

    name = "NurbsWB_Help"
    menu = QT_TRANSLATE_NOOP("NurbsWB_Help", "Help")
    tip = QT_TRANSLATE_NOOP("NurbsWB_Help", "How the NURBS workbench's commands, task "
                            "panels, preferences and point files work (opens in the web "
                            "browser)")
    needs_document = False
    open_page = staticmethod(open_in_browser)     # replaceable in tests
    icon = "NurbsWB"

    def Activated(self):
        from nurbs_wb.gui.translation import tr
        if not self.open_page(HELP_PAGE):
            report_error(tr("No web browser could open the help page; it is the file %s")
                         % HELP_PAGE, tr("Help"))


COMMANDS = {"NurbsWB_Help": HelpCommand()}
TOOLBAR = []
