"""The repository stands alone: no reference to a document it does not contain, and every
``docs/<file>.md#<anchor>`` cited anywhere resolves to an anchor that exists."""
import os
import re

import pytest

import nurbs_wb

ROOT = nurbs_wb.ROOT_DIR
DOCS = os.path.join(ROOT, "docs")
SCANNED_DIRS = ("nurbs_wb", "tests", "docs", "benchmarks", "scripts", ".ci")
SCANNED_FILES = ("README.md", "Init.py", "InitGui.py", "package.xml", "run.sh", "Makefile")
TEXT_EXT = (".py", ".md", ".txt", ".sh", ".xml", ".csv", ".cfg", ".ini", "")
THIS_FILE = os.path.abspath(__file__)

#: References to documents that are not in the repository (team notes, issue trackers,
#: numbered lists of typos) and the tags of those notes.
ABSENT = [
    r"\bspec\s*(§|&sect;)",
    r"\bspec\.md\b",
    r"\bspec\s+(section|item|\d)",
    r"\bthe\s+spec\b",
    r"\bspec'?s\s+(test|re-?implementation|author|reading)",
    r"\bteapot\s+spec\b",
    r"\bissue\s+#?\d+",
    r"\btypo\s+\d+",
    r"(§|&sect;)\s*\d+(\.\d+)*\s+item",
    r"thesis_methods|teapot_seed|product\.md|freecad_conventions|/work/shared",
    r"(?-i:\[[DR]\])",
]
ABSENT_RE = re.compile("|".join("(?:%s)" % p for p in ABSENT), re.IGNORECASE)
DOC_LINK_RE = re.compile(r"docs/([A-Za-z0-9_]+\.md)#([A-Za-z0-9_-]+)")
MD_LINK_RE = re.compile(r"\]\(([A-Za-z0-9_./-]*?)#([A-Za-z0-9_-]+)\)")
ANCHOR_RE = re.compile(r"<a id=\"([^\"]+)\"></a>")


def _text_files():
    paths = [os.path.join(ROOT, f) for f in SCANNED_FILES]
    for d in SCANNED_DIRS:
        for base, dirs, files in os.walk(os.path.join(ROOT, d)):
            dirs[:] = [x for x in dirs if x not in ("__pycache__", ".pytest_cache")]
            paths += [os.path.join(base, f) for f in files]
    out = []
    for p in paths:
        if os.path.isfile(p) and os.path.splitext(p)[1] in TEXT_EXT \
                and os.path.abspath(p) != THIS_FILE:
            out.append(p)
    return sorted(out)


def _read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


def _anchors(doc_name):
    path = os.path.join(DOCS, doc_name)
    return set(ANCHOR_RE.findall(_read(path))) if os.path.isfile(path) else None


def _where(path, text, pos):
    return "%s:%d" % (os.path.relpath(path, ROOT), text.count("\n", 0, pos) + 1)


def test_scan_covers_the_repository():
    files = {os.path.relpath(p, ROOT) for p in _text_files()}
    for must in ("README.md", "nurbs_wb/core/parameterisation.py", "nurbs_wb/studies/report.py",
                 "docs/methods.md", "docs/design.md", "docs/thesis_errata.md"):
        assert must in files


@pytest.mark.parametrize("sample", [
    "see spec §3.2", "(spec §10 item 18)", "typo 25", "issue 7 item 7", "teapot spec section 6",
    "the spec's test", "(spec &sect;10 item 18)", "spec 8.3", "§10 item 22", "[D] reading",
    "spec.md", "/work/shared/spec"])
def test_the_patterns_catch_absent_references(sample):
    assert ABSENT_RE.search(sample), sample


@pytest.mark.parametrize("sample", [
    "thesis (3.22)", "thesis §5.4", "docs/methods.md#param-w1", "format(x, spec)",
    "spec = getattr(obj, 'VIEW_PROVIDER')", "importlib.util.find_spec(module)", "S_uv[A]",
    "the specified tolerance", "a special case", "N[r] = saved + right[r + 1]"])
def test_the_patterns_spare_ordinary_text(sample):
    assert not ABSENT_RE.search(sample), sample


def test_no_reference_to_an_absent_document():
    bad = []
    for path in _text_files():
        text = _read(path)
        bad += ["%s: %r" % (_where(path, text, m.start()), m.group(0))
                for m in ABSENT_RE.finditer(text)]
    assert not bad, "references to documents outside the repository:\n" + "\n".join(bad)


def test_docs_anchors_are_unique():
    for name in sorted(os.listdir(DOCS)):
        if name.endswith(".md"):
            ids = ANCHOR_RE.findall(_read(os.path.join(DOCS, name)))
            dup = sorted({i for i in ids if ids.count(i) > 1})
            assert not dup, "%s: duplicate anchors %s" % (name, dup)


def test_every_cited_docs_anchor_exists():
    bad = []
    for path in _text_files():
        text = _read(path)
        links = [(m.start(), m.group(1), m.group(2)) for m in DOC_LINK_RE.finditer(text)]
        if path.startswith(DOCS + os.sep):               # relative links inside docs/
            for m in MD_LINK_RE.finditer(text):
                target = m.group(1) or os.path.basename(path)
                if "/" not in target and target.endswith(".md"):
                    links.append((m.start(), target, m.group(2)))
        for pos, doc, anchor in links:
            anchors = _anchors(doc)
            if anchors is None:
                bad.append("%s: docs/%s does not exist" % (_where(path, text, pos), doc))
            elif anchor not in anchors:
                bad.append("%s: docs/%s has no anchor %r" % (_where(path, text, pos), doc, anchor))
    assert not bad, "\n".join(bad)


README_KINDS = (("parameterisation", "param"), ("magnitude", "mag"), ("knots", "knots"),
                ("tangent", "tangent"), ("twist", "twist"), ("spacing", "spacing"),
                ("blend", "blend"))


def _readme_methods():
    """``{kind: [identifiers]}`` from the README's list of method identifiers."""
    text = _read(os.path.join(ROOT, "README.md"))
    start = text.index("Method identifiers")
    block = text[start:text.index("\n\n", text.index("\n* ", start))]
    out = {}
    for part in re.split(r";|\n\*", block):
        if ":" not in part:
            continue
        label, ids = part.split(":", 1)
        for word, kind in README_KINDS:
            if word in label.lower():
                out[kind] = re.findall(r"`([^`]+)`", ids)
    return out


def test_every_method_of_the_readme_has_its_anchor():
    """The anchor scheme the method registry links to: ``<kind>-<identifier lowercased>``."""
    methods = _readme_methods()
    assert set(methods) == {k for _, k in README_KINDS}, methods
    assert "W1" in methods["param"] and "FO" in methods["mag"] and "cpd" in methods["spacing"]
    anchors = _anchors("methods.md")
    missing = ["%s-%s" % (kind, i.lower()) for kind, ids in methods.items() for i in ids
               if "%s-%s" % (kind, i.lower()) not in anchors]
    assert not missing, "docs/methods.md lacks the anchors %s" % missing


def test_readme_links_the_docs():
    text = _read(os.path.join(ROOT, "README.md"))
    for name in ("docs/design.md", "docs/methods.md", "docs/thesis_errata.md"):
        assert name in text


PACKAGES = ("", "core", "io", "fc", "features", "gui", "studies", "demos")


@pytest.mark.parametrize("package", PACKAGES)
def test_package_docstring_lists_its_modules(package):
    """Each package's ``__init__`` docstring is its module map: one line per module."""
    import ast
    import pkgutil
    path = os.path.join(nurbs_wb.PACKAGE_DIR, package)
    doc = ast.get_docstring(ast.parse(_read(os.path.join(path, "__init__.py")))) or ""
    names = [m.name for m in pkgutil.iter_modules([path])]
    assert names
    missing = [n for n in names if "* ``%s`` -- " % n not in doc]
    assert not missing, "nurbs_wb.%s's docstring does not list %s" % (package, missing)
    listed = re.findall(r"^\* ``(\w+)`` -- ", doc, re.MULTILINE)
    assert not set(listed) - set(names), "listed but absent: %s" % (set(listed) - set(names))
