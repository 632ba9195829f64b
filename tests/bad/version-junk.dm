dm 1 2
