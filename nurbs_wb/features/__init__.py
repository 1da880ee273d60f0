"""nurbs_wb.features"""
