# The rational quadratic unit circle (The NURBS Book, Ex. 7.2), unnamed.
curve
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
