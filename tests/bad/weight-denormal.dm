curve
degree 1
cp 0 0 0 4.9e-324
cp 1 0 0 1
end
