// includes cycle_a.inc, which includes this file again
#include "cycle_a.inc"
