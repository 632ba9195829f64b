curvé
