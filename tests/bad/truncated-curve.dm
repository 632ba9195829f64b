curve
degree 2
knots 0 0 0 1 1 1
cp 0 0 0
cp 1 1 0
