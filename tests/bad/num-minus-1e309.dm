curve
degree 1
cp 0 0 0
cp 1 -1e309 0
end
