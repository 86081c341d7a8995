/*
 * pattern_list.c: the rows of scene/pattern_list.h as data every stage
 * reads: a pattern's name, its manual section and its flags.
 */
#include "cscene.h"

#include <assert.h>

#include "scene/scene.h"

static const struct sc_pattern_info infos[PAT__COUNT] = {
#define ROW_K(id, name, pov, flags) [PAT_##id] = { #name, pov, flags },
#define ROW_I(id, name, flags) [PAT_##id] = { #name, NULL, flags },
	SC_PATTERNS(ROW_K, ROW_I)
#undef ROW_K
#undef ROW_I
};

const struct sc_pattern_info *sc_pattern_info(enum sc_pattern_kind k)
{
	assert((unsigned)k < PAT__COUNT);
	return &infos[k];
}

bool sc_pattern_is_list(enum sc_pattern_kind k)
{
	return sc_pattern_cells(k) != 0;
}

int sc_pattern_cells(enum sc_pattern_kind k)
{
	unsigned f = sc_pattern_info(k)->flags;
	return f & SC_PATF_LIST3 ? 3 : f & SC_PATF_LIST2 ? 2 : 0;
}
