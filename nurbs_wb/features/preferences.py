"""The user's defaults for new objects (Edit > Preferences > NURBS), in FreeCAD's parameter
store (docs/design.md#conv-preferences).

A proxy names the settings it reads in ``PREFERENCES = {setting: property}``;
:func:`new_object_defaults` gives a new object's defaults with the stored settings applied
(an unset setting, or a value that is not one of the property's choices, keeps the
built-in default).  Objects restored from a file keep their own values, and options given
to a ``make_*`` factory win over both.  The GUI page is ``nurbs_wb.gui.preferences_page``.
"""
import FreeCAD

#: the workbench's group in FreeCAD's parameter store (the GUI's last folders live there too)
PARAMETERS = "User parameter:BaseApp/Preferences/Mod/NurbsWB"

#: setting -> (value type, built-in default, what it is, in words)
SETTINGS = {
    "Parameterisation": (str, "W1", "parameterisation of new curves and surfaces"),
    "Magnitudes": (str, "FO", "end-derivative magnitudes of new curves and surfaces"),
    "Knots": (str, "natural", "knot vector of new curves and surfaces"),
    "Twist": (str, "improved", "corner twist of new surfaces"),
    "Spacing": (str, "cpd", "spacing method of new resampled curves"),
    "CombScale": (float, 20.0, "longest tooth of a new curvature comb, % of the shape's size"),
    "CrossCheck": (bool, True, "compare new curves and surfaces with OpenCASCADE's (on: "
                   "CrossCheck = AfterRecompute; off: OnDemand)"),
    "PointFileImport": (str, "Points", "what File > Open/Import makes of a point file: a "
                        "Points object or an interpolated curve"),
    "AskPointFileImport": (bool, True, "ask which on each import of a point file"),
}


#: a setting's value -> the property value it stands for (cross-check on/off -> when)
SETTING_VALUES = {"CrossCheck": {True: "AfterRecompute", False: "OnDemand"}}


def parameters():
    """The workbench's parameter group."""
    return FreeCAD.ParamGet(PARAMETERS)


def setting(name):
    """The stored value of the setting ``name`` (its built-in default when unset)."""
    kind, default, _ = SETTINGS[name]
    group = parameters()
    if kind is bool:
        return group.GetBool(name, default)
    if kind is float:
        return group.GetFloat(name, default)
    return group.GetString(name, "") or default


def set_setting(name, value):
    """Store the setting ``name``."""
    kind = SETTINGS[name][0]
    group = parameters()
    if kind is bool:
        group.SetBool(name, bool(value))
    elif kind is float:
        group.SetFloat(name, float(value))
    else:
        group.SetString(name, str(value))


def reset_settings():
    """Forget every stored setting (back to the built-in defaults)."""
    group = parameters()
    for name, (kind, _, _) in SETTINGS.items():
        remove = {bool: group.RemBool, float: group.RemFloat}.get(kind, group.RemString)
        remove(name)


def new_object_defaults(proxy):
    """``proxy.DEFAULTS`` with the settings of ``proxy.PREFERENCES`` applied (see the
    module docstring)."""
    defaults = dict(proxy.DEFAULTS)
    for name, prop in getattr(proxy, "PREFERENCES", {}).items():
        value = setting(name)
        value = SETTING_VALUES.get(name, {}).get(value, value)
        choices = proxy.ENUMERATIONS.get(prop)
        if choices is not None and value not in choices:
            FreeCAD.Console.PrintLog("NURBS preferences: %s %r is not offered for %s; "
                                     "using %r\n" % (name, value, type(proxy).__name__,
                                                     defaults.get(prop)))
            continue
        defaults[prop] = value
    return defaults
