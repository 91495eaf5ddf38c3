#declare A = 1;
#declare B = A +
