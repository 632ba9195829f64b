# The five point constraints of the paper's Example 4 (data/ex4), alone:
# a dmsolve -c file for data/line.dm (the bottom's centre, the foot,
# the belly, the neck, the lip).
point 0 0 0 0
point 0.15 1.8 0.3 0
point 0.45 2.6 2.4 0
point 0.8 1.4 4.8 0
point 1 2 6 0
