# an unnamed quadratic whose control points lie on a line
curve
degree 2
cp 0 0 0
cp 1 1 1
cp 3 3 3
end
