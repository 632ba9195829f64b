surface
degree 1 1
size 2 2
cp 0 0 0
cp 0 1 0
cp 1 0 0
cp 1 1 1
end
stiffness
