/*
 * pattern_kinds.c: the table of the renderer's pattern kinds, one row per
 * row of scene/pattern_list.h, each defined in the file of its pattern.
 */
#include "cscene.h"

#include <assert.h>

#include "render/pattern_kinds.h"

#define DECLARE_K(id, name, pov, flags) \
	extern const struct pattern_kind name##_pattern;
#define DECLARE_I(id, name, flags) \
	extern const struct pattern_kind name##_pattern;
SC_PATTERNS(DECLARE_K, DECLARE_I)
#undef DECLARE_K
#undef DECLARE_I

static const struct pattern_kind *const kinds[PAT__COUNT] = {
#define ROW_K(id, name, pov, flags) [PAT_##id] = &name##_pattern,
#define ROW_I(id, name, flags) [PAT_##id] = &name##_pattern,
	SC_PATTERNS(ROW_K, ROW_I)
#undef ROW_K
#undef ROW_I
};

const struct pattern_kind *pattern_kind_of(enum sc_pattern_kind k)
{
	assert((unsigned)k < PAT__COUNT && kinds[k]);
	return kinds[k];
}
