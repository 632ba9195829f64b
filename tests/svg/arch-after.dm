# An "after" written by hand: another curve of the same name, followed by
# records of the kinds dmsolve writes after it.
curve arch
degree 3
knots 0 0 0 0 0.3 0.7 1 1 1 1
cp 0 0 0
cp 1 2.5 0
cp 3 4 0
cp 5 3.5 0
cp 7 2 0
cp 8 0 0
end
point 0.5 4 3.6 0
point 0.9 7.5 0.9 0
deriv 1 0.2 1 1 0
