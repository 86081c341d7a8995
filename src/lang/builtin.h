/*
 * builtin: the names of the builtin functions (builtin.c), which the
 * scanner needs too: a builtin's arguments are full expressions, a
 * macro's only arithmetic (see grammar/scene.y), so "name (" is a
 * different token for each.
 */
#ifndef CSCENE_BUILTIN_H
#define CSCENE_BUILTIN_H

#include "cscene.h"

bool builtin_is_function(const char *name);

#endif
