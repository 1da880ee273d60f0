"""Record the golden outputs of every case in :mod:`cases` (run from the repository root):

    /usr/bin/python3 tests/core/golden/record.py [--only REGEX]

Writes ``tests/core/golden/golden.json.gz``.  The committed file was recorded on the tree
before the architecture pass (registry, one API shape); ``tests/core/test_golden.py``
rebuilds every case with the current code and compares to 1e-12 relative.  Re-record only
for an intended change of results, and say so in the commit message.
"""
import gzip
import json
import re
import os
import sys
import warnings

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import cases as golden  # noqa: E402


def main(argv=None):
    """``--only PATTERN``: re-record only the cases whose name matches the regular expression
    (the others keep their recorded values), for an intended change of those results."""
    argv = sys.argv[1:] if argv is None else argv
    only = re.compile(argv[argv.index("--only") + 1]) if "--only" in argv else None
    out = {}
    if only is not None:
        with gzip.open(golden.GOLDEN, "rt", encoding="utf-8") as f:
            out = json.load(f)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for case in golden.cases():
            if only is None or only.search(case[0]):
                out[case[0]] = json.loads(json.dumps(golden.build(case), default=_plain))
    text = json.dumps(out, separators=(",", ":"), sort_keys=True)
    # 15 significant digits: 1e-15 relative, well inside the test's 1e-12
    text = re.sub(r"-?\d+\.\d{15,}(?:e[-+]?\d+)?|-?\d\.\d+e[-+]?\d+",
                  lambda m: "%.15g" % float(m.group(0)), text)
    with gzip.GzipFile(golden.GOLDEN, "wb", mtime=0) as f:
        f.write(text.encode("utf-8"))
    errors = sum("error" in v for v in out.values())
    print("%d cases (%d raise a NurbsError) -> %s (%d bytes)"
          % (len(out), errors, golden.GOLDEN, os.path.getsize(golden.GOLDEN)))


def _plain(value):
    """numpy values as JSON (the builders return arrays)."""
    import numpy as np
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(type(value))


if __name__ == "__main__":
    main()
