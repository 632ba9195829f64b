# Anger (dmwarp(1)): the brows drawn down and together, their inner
# control points weighted 3; the eyes narrowed; the lips pressed flat.
dm 1
curve eye/brow-left@2.5
degree 3
cp 7 16.5 9 1
cp 9 17 9.6 1
cp 11.3 16.2 10 1
cp 14.2 15.4 10.3 3
end
curve eye/brow-right@2.5
degree 3
cp 15.8 15.4 10.3 3
cp 18.7 16.2 10 1
cp 21 17 9.6 1
cp 23 16.5 9 1
end
curve eye/eye-left@2
degree 3
cp 8.5 13.5 9.2
cp 10 14 9.4
cp 12 14 9.6
cp 13.5 13.5 10
end
curve eye/eye-right@2
degree 3
cp 16.5 13.5 10
cp 18 14 9.6
cp 20 14 9.4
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
cp 11 5.7 9.3
cp 13 5.7 10
cp 15 5.7 10.2
cp 17 5.7 10
cp 19 5.7 9.3
end
