surface
degree 1 1
size 50000000 50000000
