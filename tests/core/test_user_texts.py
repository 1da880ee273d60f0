"""The texts users read name no equation numbers or internal references (they stay in
docstrings, comments and docs/): every string literal of the product code that is not a
docstring, except the method registry's ``equations`` field (what docs/methods.md and the
report print) and the studies/demos, which write the thesis-comparison report."""
import ast
import os
import re

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGES = ("core", "fc", "features", "gui", "io")
CITED = re.compile(r"\(\d+\.\d+\)|§|\bspec\b|\bissue \d|\btypo \d")
EQUATIONS = re.compile(r"\(\d+\.\d+\)(-\(\d+\.\d+\))?(, \(\d+\.\d+\))*")


def _docstrings(tree):
    nodes = (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)
    return {id(n.body[0].value) for n in ast.walk(tree) if isinstance(n, nodes) and n.body
            and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}


def cited_literals(paths):
    """``[(path, line, text)]`` of the non-docstring literals in ``paths`` that cite."""
    found = []
    for path in paths:
        with open(path, encoding="utf-8") as f:
            tree = ast.parse(f.read())
        docs = _docstrings(tree)
        for n in ast.walk(tree):
            if isinstance(n, ast.Constant) and isinstance(n.value, str) and \
                    id(n) not in docs and CITED.search(n.value) and \
                    not EQUATIONS.fullmatch(n.value):
                found.append((os.path.relpath(path, REPO), n.lineno, n.value[:80]))
    return found


def _product_files():
    for pkg in PACKAGES:
        for root, _, files in os.walk(os.path.join(REPO, "nurbs_wb", pkg)):
            yield from (os.path.join(root, f) for f in sorted(files) if f.endswith(".py"))


def test_no_user_text_cites_an_equation_or_a_spec():
    assert cited_literals(_product_files()) == []


def test_a_cited_message_is_found(tmp_path):
    module = tmp_path / "m.py"
    module.write_text('"""Doc (3.22) is fine."""\n'
                      'def f():\n    """So is this (2.19)."""\n'
                      '    raise ValueError("no positive b (3.22)")\n'
                      'EQ = "(2.23)-(2.25)"\n')
    assert [(line, text) for _, line, text in cited_literals([str(module)])] == [
        (4, "no positive b (3.22)")]
