curve
degree 2
cp 2 0 0 1
cp 2 2 0 0.7071067811865476
cp 0 2 0 1
end
