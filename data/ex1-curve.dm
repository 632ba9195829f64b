# The curve of the paper's Example 1: a cubic B-spline with knots
# 0 0 0 0 0.3 0.7 1 1 1 1 (six control points).  The paper does not give
# the control points; these are ours: an arch in the x-y plane.
dm 1
curve ex1
degree 3
knots 0 0 0 0 0.3 0.7 1 1 1 1
cp 0 0 0
cp 1 2 0
cp 3 3 0
cp 5 3 0
cp 7 2 0
cp 8 0 0
end
