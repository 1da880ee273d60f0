"""Temporary folders do not outlive their process (nurbs_wb.tempdirs)."""
import os
import subprocess
import sys

from nurbs_wb.tempdirs import remove_folder, temporary_folder

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_folders_removed_at_exit_and_on_request(tmp_path):
    code = ("import os, sys; sys.path.insert(0, %r)\n"
            "from nurbs_wb.tempdirs import temporary_folder\n"
            "for what in ('a', 'b'):\n"
            "    p = temporary_folder(what)\n"
            "    open(os.path.join(p, 'f.txt'), 'w').write('x')\n"
            "    os.makedirs(os.path.join(p, 'sub'))\n"
            "print(sorted(os.listdir(%r)))\n") % (ROOT, str(tmp_path))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=dict(os.environ, TMPDIR=str(tmp_path)), timeout=120)
    assert out.returncode == 0, out.stderr
    assert "nurbswb-a-" in out.stdout and "nurbswb-b-" in out.stdout    # made in the run
    assert os.listdir(tmp_path) == []                                   # gone after it
    path = temporary_folder("now")
    open(os.path.join(path, "f.txt"), "w").close()
    remove_folder(path)
    assert not os.path.exists(path)
