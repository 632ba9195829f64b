curve
degree 1
cp nan 0 0
cp 1 0 0
end
