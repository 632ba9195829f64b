curve
degree 1
cp 0 0 0
cp 1 0 0
end
stiffness
alpha 1
beta 1
band 2 1
row
end
