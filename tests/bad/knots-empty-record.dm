curve
degree 1
knots
