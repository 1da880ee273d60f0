"""nurbs_wb.io"""
