curve
degree 2
knots 0 0 0 0.5 1 1 1
cp 0 0 0
cp 1 1 0
cp 2 0 0
cp 3 1 0
end
stiffness
alpha 1
beta 0.5
band 4 2
row 0 1 2 3
row 1 4 5 6
row 2 7 8
row 3 9
end
stiffness
