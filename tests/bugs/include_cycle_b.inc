#include "include_cycle_c.inc"
