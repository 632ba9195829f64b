curve
degree 1
knots -1e308 -1e308 1e308 1e308
cp 0 0 0
cp 1 0 0
end
