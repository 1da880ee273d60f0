"""Qt translation of the workbench's texts (docs/design.md#conv-translation).

Every text the GUI shows goes through :func:`translate` (``FreeCAD.Qt.translate``, present
on 0.20.2 and 1.0) in context :data:`CONTEXT`; command texts are marked with
:func:`QT_TRANSLATE_NOOP` in the command's own context (FreeCAD translates a command's
menu text and tooltip in the context of the command name), property tooltips are
translated by FreeCAD's property editor in the context ``App::Property``, toolbar and
menu titles in ``Workbench``.  ``translations/NurbsWB.ts`` is the template of all of them,
written by ``scripts/update_translations.py`` (a test fails when it is out of date);
:func:`install` registers the folder, so a ``NurbsWB_<language>.qm`` placed there is used.

The numerical core, ``io`` and ``fc`` stay Qt-free: their error messages and warnings
(:class:`~nurbs_wb.errors.NurbsError`, ``BuildWarning``) carry numbers and names of the
data and stay English; the GUI translates the sentence that frames them.
"""
import os

#: the translation context of the workbench's own texts
CONTEXT = "NurbsWB"
#: where the .ts template (and any compiled .qm translation) lives
TRANSLATIONS_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "translations")


def translate(context, text):
    """``text`` in the user's language (``context`` as in the .ts file); the text itself
    when no translation is installed or no Qt application runs."""
    try:
        from FreeCAD import Qt
    except ImportError:
        return text
    return Qt.translate(context, text)


def tr(text):
    """:func:`translate` in the workbench's context :data:`CONTEXT`."""
    return translate(CONTEXT, text)


def property_tip(obj, prop):
    """The tooltip of ``obj``'s property ``prop`` translated as FreeCAD's property editor
    does (context ``App::Property``)."""
    return translate("App::Property", obj.getDocumentationOfProperty(prop))


def QT_TRANSLATE_NOOP(context, text):  # noqa: N802 (Qt's name, which lupdate knows)
    """Mark ``text`` for the template (context ``context``); FreeCAD translates it later."""
    return text


def install():
    """Register :data:`TRANSLATIONS_DIR` with FreeCAD (``addLanguagePath``) and load the
    translation of the current language if there is one."""
    import FreeCADGui
    FreeCADGui.addLanguagePath(TRANSLATIONS_DIR)
    update = getattr(FreeCADGui, "updateLocale", None)
    if update is not None:
        update()
