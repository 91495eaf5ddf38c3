// includes cycle_b.inc, which includes this file again
#include "cycle_b.inc"
