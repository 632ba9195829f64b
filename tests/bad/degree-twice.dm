curve
degree 2
degree 2
