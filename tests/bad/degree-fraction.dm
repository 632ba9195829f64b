curve
degree 2.0
