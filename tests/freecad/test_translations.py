"""The translation template translations/NurbsWB.ts holds exactly the texts the workbench
shows (scripts/update_translations.py writes it): a text added to the code without
regenerating the template fails here, and so does a stale entry."""
import importlib.util
import os

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(REPO, "scripts", "update_translations.py")


@pytest.fixture(scope="module")
def updater():
    spec = importlib.util.spec_from_file_location("update_translations", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_template_is_up_to_date(updater):
    wanted, present = updater.collect(), updater.read_ts()
    missing = sorted(wanted - present)
    stale = sorted(present - wanted)
    assert not missing and not stale, (
        "translations/NurbsWB.ts is out of date; run scripts/update_translations.py\n"
        "missing: %s\nstale: %s" % (missing[:20], stale[:20]))


def test_the_template_covers_every_kind_of_text(updater):
    present = updater.read_ts()
    contexts = {c for c, _ in present}
    assert {"NurbsWB", "App::Property", "Workbench", "NurbsWB_InterpolateCurve"} <= contexts
    assert ("NurbsWB_InterpolateCurve", "Interpolate curve") in present
    assert ("Workbench", "NURBS curves") in present
    assert ("NurbsWB", "Parameterisation") in present                 # a panel label
    assert ("NurbsWB", "chord length") in present                     # a method label
    assert any(c == "App::Property" and t.startswith("Data parameterisation") for c, t in present)


def test_a_new_text_is_found_and_reported(updater, tmp_path):
    module = tmp_path / "new_panel.py"
    module.write_text('from nurbs_wb.gui.translation import tr, translate\n'
                      'LABEL = tr("A text nobody added to the template")\n'
                      'TIP = translate("Workbench", "An" + " added menu")\n'
                      'obj.addProperty("App::PropertyBool", "Flag", "G", "A new tooltip")\n')
    found = updater.source_texts([str(module)])
    assert found == {("NurbsWB", "A text nobody added to the template"),
                     ("Workbench", "An added menu"), ("App::Property", "A new tooltip")}
    assert not found & updater.read_ts()


def test_the_file_round_trips(updater, tmp_path):
    messages = {("NurbsWB", 'x < y & "z"'), ("App::Property", "a")}
    path = tmp_path / "t.ts"
    path.write_text(updater.ts_text(messages))
    assert updater.read_ts(str(path)) == messages


def test_translate_gives_the_text_when_no_translation_is_installed():
    from nurbs_wb.gui import translation
    assert translation.tr("Interpolate curve") == "Interpolate curve"
    assert translation.QT_TRANSLATE_NOOP("NurbsWB_Help", "Help") == "Help"
    assert os.path.isfile(os.path.join(translation.TRANSLATIONS_DIR, "NurbsWB.ts"))


def test_what_users_read_has_no_equation_numbers(updater):
    """Equation numbers stay in docstrings and docs: no text of the template (tooltips,
    labels, messages, combo items) cites one, nor an outside document."""
    import re
    cited = sorted(t for _, t in updater.read_ts() if re.search(r"\(\d+\.\d+\)|§", t))
    assert not cited, cited[:10]
