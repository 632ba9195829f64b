curve
degree 1
cp 0x1p3 0 0
cp 1 0 0
end
