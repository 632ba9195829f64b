# The straight line of the paper's Example 4 (data/ex4), alone: the
# curve the README's first pipeline bends with data/edits.dm.
curve pot
degree 3
cp 1.5 0 0 1
cp 1.5 0.6666666666666666 0 1
cp 1.5 1.3333333333333333 0 1
cp 1.5 2 0 2
cp 1.5 2.6666666666666665 0 2
cp 1.5 3.3333333333333335 0 2
cp 1.5 4 0 2
cp 1.5 4.666666666666667 0 1
cp 1.5 5.333333333333333 0 1
cp 1.5 6 0 1
end
