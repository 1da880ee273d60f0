"""nurbs_wb.gui"""
