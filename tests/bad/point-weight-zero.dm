curve arc
degree 2
knots 0 0 0 1 1 1
cp 1 0 0 1
cp 1 1 0 0.7071067811865476
cp 0 1 0 1
end
point 0.5 1 1 0 0
