"""Workbench set-up: registers every command module, builds toolbars and menus.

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
    ("nurbs_wb.gui.fill_commands", "NURBS fill"),
    ("nurbs_wb.gui.quality_commands", "NURBS quality"),
    ("nurbs_wb.gui.analysis_commands", "NURBS face analysis"),
    ("nurbs_wb.gui.teaching_commands", "NURBS fundamentals"),
)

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
    from nurbs_wb.gui.progress import install
    install()
    FreeCADGui.addIconPath(nurbs_wb.ICONS_DIR)
    for title, names in load_command_modules():
        if not names:
            continue
        workbench.appendToolbar(title, names)
        workbench.appendMenu([MENU, title.replace("NURBS ", "").capitalize()], names)


def context_menu(workbench, recipient):
    """Context menu: the curve and quality commands for the current selection."""
    names = [n for n in ("NurbsWB_InterpolateCurve", "NurbsWB_ToggleCurvatureComb",
                         "NurbsWB_AnalyseCurve") if n in _registered]
    if names:
        workbench.appendContextMenu("NURBS", names)
