"""Network surfaces: ours vs the Curves workbench's Gordon surface, same networks.

The Curves workbench (https://github.com/tomate44/CurvesWB, LGPL; its Gordon code is a port
of DLR's TiGL, Apache-2.0) is a comparison peer only: it is loaded here, from a checkout
given by ``--curveswb PATH`` or the ``CURVESWB`` environment variable (default: a
``shared/peers/CurvesWB`` folder next to the repository), never from the workbench itself.
Its ``InterpolateCurveNetwork(profiles, guides, tol3d, tol2d)`` takes ``Part.BSplineCurve``
lists in any order and orientation.  Without the checkout only our rows are printed.

Run: ``/usr/bin/python3 benchmarks/bench_network_vs_curveswb.py [--tol3d 1e-4]``; the table
is :func:`nurbs_wb.studies.network_surfaces.comparison_rows` with the peer added, then ours
with boundary faces (:func:`~nurbs_wb.studies.network_surfaces.face_rows`; the peer has no
such option).
"""
import argparse
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_PEER = os.path.join(os.path.dirname(ROOT), "shared", "peers", "CurvesWB")
sys.path.insert(0, ROOT)
sys.dont_write_bytecode = True          # write nothing into the peer's folder


def load_peer(path, tol3d, tol2d):
    """``build(u_curves, v_curves) -> Part.Face`` of the Curves workbench, or None."""
    if not os.path.isdir(os.path.join(path, "freecad", "Curves")):
        return None
    sys.path.insert(0, path)            # before FreeCAD is imported (FreeCAD 1.0)
    os.environ.setdefault("FREECAD_USER_HOME", tempfile.mkdtemp(prefix="nurbswb-bench-"))
    from nurbs_wb.studies.freecad_env import ensure_freecad
    ensure_freecad()
    import freecad
    if os.path.join(path, "freecad") not in list(freecad.__path__):
        freecad.__path__.append(os.path.join(path, "freecad"))
    from freecad.Curves.gordon import InterpolateCurveNetwork

    def build(u_curves, v_curves):
        return InterpolateCurveNetwork(u_curves, v_curves, tol3d, tol2d).surface().toShape()
    return build


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--curveswb", default=os.environ.get("CURVESWB", DEFAULT_PEER))
    ap.add_argument("--tol3d", type=float, default=1e-4)
    ap.add_argument("--tol2d", type=float, default=1e-10)
    args = ap.parse_args(argv)
    peer = load_peer(args.curveswb, args.tol3d, args.tol2d)
    from nurbs_wb.studies.network_surfaces import comparison_rows, format_rows
    if peer is None:
        print("Curves workbench not found at %s: our rows only" % args.curveswb)
    print("Network surfaces: ours vs Curves workbench Gordon (tol3d=%g)" % args.tol3d)
    print(format_rows(comparison_rows(peer, "Curves WB Gordon")))
    from nurbs_wb.studies.comparison import markdown_table
    from nurbs_wb.studies.network_surfaces import FACE_HEADER, face_cells, face_rows
    print("\nOurs with boundary faces (the peer takes none): a bumped patch of a sheet")
    print(markdown_table(FACE_HEADER, [face_cells(r) for r in face_rows()]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
