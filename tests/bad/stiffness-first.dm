stiffness
alpha 1
