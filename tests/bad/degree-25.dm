curve
degree 25
