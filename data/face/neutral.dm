# The neutral pose: the rig as it stands (dmwarp(1)).
dm 1
curve eye/brow-left@2.5
degree 3
cp 7 16.5 9
cp 9 17 9.6
cp 11 17 10
cp 13.5 16.5 10.3
end
curve eye/brow-right@2.5
degree 3
cp 16.5 16.5 10.3
cp 19 17 10
cp 21 17 9.6
cp 23 16.5 9
end
curve eye/eye-left@2
degree 3
cp 8.5 13.5 9.2
cp 10 14.5 9.4
cp 12 14.5 9.6
cp 13.5 13.5 10
end
curve eye/eye-right@2
degree 3
cp 16.5 13.5 10
cp 18 14.5 9.6
cp 20 14.5 9.4
cp 21.5 13.5 9.2
end
curve mouth/cheek@3
degree 3
cp 6 10 8.4
cp 9 5 8.6
cp 21 5 8.6
cp 24 10 8.4
end
curve mouth/lips@2.5
degree 3
cp 11 6 9.3
cp 13 5.5 10
cp 15 5.4 10.2
cp 17 5.5 10
cp 19 6 9.3
end
