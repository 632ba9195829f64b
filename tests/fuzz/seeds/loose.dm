# constraints before any curve: legal in a dmsolve -c file
point 0.5 1 2 3
pin 0
curve
degree 3
cp 0 0 0
cp 1 2 0
cp 2 -1 0
cp 3 0 0
cp 4 1 1
end
point 0.5 2 2 0
