// An include cycle (a file that includes itself through another) printed
// 200 notes, one a level; now the chain once (issue 18).
#include "include_cycle_b.inc"
