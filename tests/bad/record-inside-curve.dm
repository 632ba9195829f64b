curve
degree 1
cp 0 0 0
point 0.5 0 0 0
