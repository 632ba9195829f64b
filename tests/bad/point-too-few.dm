curve
degree 2
knots 0 0 0 0.5 1 1 1
cp 0 0 0
cp 1 1 0
cp 2 0 0
cp 3 1 0
end
point 0.5 1 1
