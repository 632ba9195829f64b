CURVE
degree 2
