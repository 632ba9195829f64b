curve
degree 1
cp -1e308 8 0
cp 1e308 1e308 0
end
