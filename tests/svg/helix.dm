# A non-planar cubic with uneven knots: the test curve of dmsvg.bats and
# interop/svg.bats.
curve helix
degree 3
knots 0 0 0 0 0.2 0.5 0.6 1 1 1 1
cp 1 0 0
cp 1 1 0.5
cp 0 1.5 1
cp -1 1 1.5
cp -1 0 2
cp 0 -1 2.5
cp 1 -0.5 3
end
