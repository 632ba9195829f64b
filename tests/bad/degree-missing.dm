curve
cp 0 0 0
cp 1 0 0
end
