"""Workbench set-up: registers every command module, builds toolbars and menus, the
preferences page and the translations.

Each command module exposes ``COMMANDS`` (name -> command instance) and
``TOOLBAR`` (ordered names; ``"Separator"`` allowed).  ``COMMAND_MODULES`` lists
them with the toolbar/menu title they go in.
"""
import importlib

import FreeCAD
import FreeCADGui

MENU = "&NURBS"

COMMAND_MODULES = (
    ("nurbs_wb.gui.curve_commands", "NURBS curves"),
    ("nurbs_wb.gui.fit_commands", "NURBS fitting"),
    ("nurbs_wb.gui.blend_commands", "NURBS joins"),
    ("nurbs_wb.gui.spacing_commands", "NURBS spacing"),
    ("nurbs_wb.gui.surface_commands", "NURBS surfaces"),
    ("nurbs_wb.gui.edit_commands", "NURBS edit"),
    ("nurbs_wb.gui.fill_commands", "NURBS fill"),
    ("nurbs_wb.gui.quality_commands", "NURBS quality"),
    ("nurbs_wb.gui.analysis_commands", "NURBS face analysis"),
    ("nurbs_wb.gui.teaching_commands", "NURBS fundamentals"),
    ("nurbs_wb.gui.data_file_commands", "NURBS data files"),
    ("nurbs_wb.gui.help_commands", "NURBS help"),
)
#: commands in the NURBS menu itself (below the sub-menus), not in a toolbar
MENU_COMMANDS = ["Separator", "NurbsWB_Help"]

_registered = {}


def load_command_modules():
    """Import every command module and register its commands (once). Returns
    ``[(title, toolbar_names)]``.  A module that is absent is reported, not fatal."""
    groups = []
    for module_name, title in COMMAND_MODULES:
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            if exc.name != module_name:
                raise
            FreeCAD.Console.PrintWarning("NURBS workbench: %s is not installed\n" % module_name)
            continue
        for name, command in module.COMMANDS.items():
            if name not in _registered:
                FreeCADGui.addCommand(name, command)
                _registered[name] = command
        groups.append((title, list(module.TOOLBAR)))
    return groups


def registered_commands():
    """Names of all commands this workbench registered."""
    return list(_registered)


def initialize(workbench):
    """Called from ``NurbsWorkbench.Initialize``: commands, toolbars, menus."""
    import nurbs_wb
    from nurbs_wb.gui import preferences_page, translation
    from nurbs_wb.gui.progress import install
    install()
    FreeCADGui.addIconPath(nurbs_wb.ICONS_DIR)
    translation.install()
    preferences_page.register()
    for title, names in load_command_modules():
        if not names:
            continue
        workbench.appendToolbar(title, names)
        workbench.appendMenu([MENU, title.replace("NURBS ", "").capitalize()], names)
    workbench.appendMenu(MENU, [n for n in MENU_COMMANDS if n == "Separator"
                                or n in _registered])


def context_menu(workbench, recipient):
    """Context menu: the curve and quality commands for the current selection."""
    names = [n for n in ("NurbsWB_InterpolateCurve", "NurbsWB_EditPoints",
                         "NurbsWB_ToggleCurvatureComb", "NurbsWB_AnalyseCurve")
             if n in _registered]
    if names:
        workbench.appendContextMenu("NURBS", names)
