curve
degree 2
knots 0 0 0 1e-300 2e-300 2e-300 2e-300
cp 0 0 0
cp 1 1 0
cp 2 0 0
cp 3 1 0
end
point 1e-300 1 1 0
