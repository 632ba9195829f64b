curvedegree 2
