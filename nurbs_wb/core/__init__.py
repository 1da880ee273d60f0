"""nurbs_wb.core"""
