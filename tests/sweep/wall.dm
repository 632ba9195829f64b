# a planar quadratic with the clamped uniform knots (none given): three
# spans of equal length, so dmeval -n samples where dmdxf -n does
curve wall
degree 2
cp 1 0 0
cp 2 1 0
cp 1.5 2 0
cp 1 3 0
cp 2 4 0
end
