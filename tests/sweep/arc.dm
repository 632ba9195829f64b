# an unnamed rational cubic with uneven weights, not planar
curve
degree 3
knots 0 0 0 0 0.4 1 1 1 1
cp 0 0 0 1
cp 1 2 0 2.5
cp 3 2 1 0.5
cp 4 0 1 1
cp 5 1 2 3
end
