# The rational quadratic full circle of unit radius in the x-y plane
# (The NURBS Book, Ex. 7.2 / Fig. 7.15): nine control points on the corners
# and edge midpoints of the square [-1,1]^2, corner weights sqrt(2)/2, and
# double interior knots so that each quarter is one exact conic arc.
dm 1
curve circle
degree 2
knots 0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1
cp 1 0 0 1
cp 1 1 0 0.70710678118654757
cp 0 1 0 1
cp -1 1 0 0.70710678118654757
cp -1 0 0 1
cp -1 -1 0 0.70710678118654757
cp 0 -1 0 1
cp 1 -1 0 0.70710678118654757
cp 1 0 0 1
end
