curve
degree 3
cp 0 0 0
cp 1 0 0
cp 2 0 0
end
