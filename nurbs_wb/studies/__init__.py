"""nurbs_wb.studies"""
