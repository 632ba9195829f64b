surface s
degree 1 2
size 2 3
cp 0 0 0
cp 0 1 0
cp 0 2 1
cp 1 0 0
cp 1 1 1
cp 1 2 0
end
