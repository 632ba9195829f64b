# Happiness (dmwarp(1)): the mouth's corners dragged up and out with
# dmsolve in rest mode, the middle pinned; the cheek raised, its inner
# control points weighted 2; the brows lifted a little:
#	dmsolve -r on data/face/rig.dm with, after mouth/lips,
#	drag 11 6 9.3 10.5 7.2 9.3; drag 19 6 9.3 19.5 7.2 9.3; pin 0.5
dm 1
curve eye/brow-left@2.5
degree 3
knots 0 0 0 0 1 1 1 1
cp 7 16.9 9
cp 9 17.4 9.6
cp 11 17.4 10
cp 13.5 16.9 10.3
end
curve eye/brow-right@2.5
degree 3
knots 0 0 0 0 1 1 1 1
cp 16.5 16.9 10.3
cp 19 17.4 10
cp 21 17.4 9.6
cp 23 16.9 9
end
curve eye/eye-left@2
degree 3
knots 0 0 0 0 1 1 1 1
cp 8.5 13.5 9.2
cp 10 14.5 9.4
cp 12 14.5 9.6
cp 13.5 13.5 10
end
curve eye/eye-right@2
degree 3
knots 0 0 0 0 1 1 1 1
cp 16.5 13.5 10
cp 18 14.5 9.6
cp 20 14.5 9.4
cp 21.5 13.5 9.2
end
curve mouth/cheek@3
degree 3
knots 0 0 0 0 1 1 1 1
cp 6 10 8.4 1
cp 9 6 8.6 2
cp 21 6 8.6 2
cp 24 10 8.4 1
end
curve mouth/lips@2.5
degree 3
knots 0 0 0 0 0.5 1 1 1 1
cp 10.50000000003916 7.1999999987594565 9.3
cp 12.666666666198285 6.102479339311858 10
cp 15.000000000177007 4.79752066297203 10.2
cp 17.3333333334477 6.102479338465712 10
cp 19.49999999996084 7.199999998759457 9.3
end
point 0 10.5 7.2 9.3
point 1 19.5 7.2 9.3
point 0.5 15 5.45 10.1
