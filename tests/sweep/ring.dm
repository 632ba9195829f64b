# the rational circle of radius 3 in the xy-plane (The NURBS Book,
# Ex. 7.2, scaled): closed and planar
curve ring
degree 2
knots 0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1
cp 3 0 0 1
cp 3 3 0 0.70710678118654757
cp 0 3 0 1
cp -3 3 0 0.70710678118654757
cp -3 0 0 1
cp -3 -3 0 0.70710678118654757
cp 0 -3 0 1
cp 3 -3 0 0.70710678118654757
cp 3 0 0 1
end
