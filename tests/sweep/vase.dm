# a non-planar cubic with uneven knots (a double one), its second control
# point on the y axis
dm 1
curve vase
degree 3
knots 0 0 0 0 0.3 0.5 0.5 1 1 1 1
cp 1 0 0
cp 0 0.5 0
cp 2 1 1
cp 1.5 2 -1
cp 0.5 3 0.2
cp 3 4 0.1
cp 2 5 0
end
