point 5 1 2 0
