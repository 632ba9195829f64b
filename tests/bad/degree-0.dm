curve
degree 0
