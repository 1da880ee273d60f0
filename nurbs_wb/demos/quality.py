"""Demo part: curvature comb and quality numbers on the thesis's inflecting GCS (case 4)."""

from nurbs_wb.core import quality
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.fc.convert import curve_to_part
from nurbs_wb.fc.edge_analysis import analyse_edge
from nurbs_wb.features.curvature_comb import make_curvature_comb
from nurbs_wb.studies.chapter4 import case_data


def build(doc, out_dir):
    data = case_data(4)
    curve, build_info = interpolate_curve(
        data.points, parameterisation="W1", magnitudes="FO", tangents=data.tangents,
        end_tangents=(data.tangents[0], data.tangents[-1]))
    obj = doc.addObject("Part::Feature", "QualityGCS_W1_FO")
    obj.Label = "GCS case 4 (W1 + FO)"
    obj.Shape = curve_to_part(curve).toShape()
    comb = make_curvature_comb((obj, ["Edge1"]), density=150, doc=doc)
    doc.recompute()
    for o in (obj, comb):
        if not o.isValid():
            raise RuntimeError("%s is invalid after recompute" % o.Name)
    pos = quality.positional_error(curve, data.source, build_info.parameters, data.lengths)
    curv = quality.curvature_error(curve, data.source, build_info.parameters, data.lengths,
                                   positional=pos)
    occ = analyse_edge(obj.Shape.Edges[0], None, data.points)
    return ["GCS S=10 r=2 k0=0.4 k1=-0.4, 10 CPD points, W1 + FO",
            "max positional error (4.7) vs the GCS: %.4e" % pos.max,
            "max curvature error (4.9): %.2f %% (%s)" % (curv.max_percent, curv.variant),
            "max positional error vs OCC's interpolant through the same points: %.4e"
            % occ.positional.max,
            "curvature comb %s: max curvature %.4f, scale %.3f"
            % (comb.Name, comb.MaxCurvature, comb.Scale)]
