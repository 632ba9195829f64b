curve
degree 1
cp 1e309 0 0
cp 1 0 0
end
