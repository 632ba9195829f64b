curve
degree 1
knots -0 -0 1 1
cp -0 -0 -0
cp 1 -0 0
end
