// Included from main.pss; finds its own neighbour first, then the +L folder.
#include "nested.inc"
#include "libcolors.inc"
#local Hidden = 5;
#declare Part = sphere { <Hidden, 0, 0>, 1 }
#declare Radius = NestedRadius;
