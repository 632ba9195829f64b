dm 1
curve arc
degree 2
knots 0 0 0 1 1 1
cp 1 0 0 1
cp 1 1 0 0.7071067811865476
cp 0 1 0 1
end
point 0.5 0.8 0.8 0
tangent 0 0 1 0
pin 1
force 0.25 0 0 1
