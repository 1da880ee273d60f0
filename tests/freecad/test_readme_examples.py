"""The README's console-API example runs as written (in a temporary folder)."""
import os
import re

import nurbs_wb


def test_readme_console_example_runs(tmp_path, monkeypatch):
    text = open(os.path.join(nurbs_wb.ROOT_DIR, "README.md"), encoding="utf-8").read()
    section = text.split("## Console API", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    (tmp_path / "points.csv").write_text("x,y,z\n0,0,0\n10,4,1\n20,5,0\n30,2,-1\n40,0,0\n")
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    import FreeCAD
    assert namespace["res"].isValid() and namespace["spiral"].isValid()
    for name in list(FreeCAD.listDocuments()):
        if name.startswith("Curves"):
            doc = FreeCAD.getDocument(name)
            assert all(o.isValid() for o in doc.Objects), [o.Name for o in doc.Objects if not o.isValid()]
            FreeCAD.closeDocument(name)
