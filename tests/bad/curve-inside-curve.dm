curve
degree 1
curve
