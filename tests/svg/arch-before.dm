# An arch before a manipulation.
curve arch
degree 3
knots 0 0 0 0 0.3 0.7 1 1 1 1
cp 0 0 0
cp 1 2 0
cp 3 3 0
cp 5 3 0
cp 7 2 0
cp 8 0 0
end
