curve a b
