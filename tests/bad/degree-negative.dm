curve
degree -1
