# a dmsolve -c file: constraints for every curve
point 0.5 1 2 0
pin 0
