#declare NestedRadius = 2;
