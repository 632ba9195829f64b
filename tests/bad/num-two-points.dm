curve
degree 1
cp 1.5.2 0 0
cp 1 0 0
end
