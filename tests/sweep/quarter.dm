# the rational quadratic quarter circle of radius 2 in the xy-plane
curve quarter
degree 2
cp 2 0 0 1
cp 2 2 0 0.70710678118654757
cp 0 2 0 1
end
