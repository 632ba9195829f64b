surface
degree 1 1
cp 0 0 0
end
