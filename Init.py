# SPDX-License-Identifier: LGPL-2.1-or-later
# NURBS Interpolation Workbench: App-side start-up (runs headless too).
# Kept tiny: FreeCAD exec()s this file; imports happen inside the registered modules.
import FreeCAD

FreeCAD.addImportType("Bezier patches (*.bpt *.BPT)", "nurbs_wb.fc.bpt_import")
FreeCAD.addImportType("Point files (*.csv *.txt *.xyz *.CSV *.TXT *.XYZ)",
                      "nurbs_wb.features.points_import")
FreeCAD.__unit_test__ += ["nurbs_wb.test_suite"]
