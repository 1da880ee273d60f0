"""nurbs_wb.fc"""
