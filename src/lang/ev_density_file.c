/*
 * ev_density_file.c: density_file df3 "FILE" (POV-Ray's Read_Density_File):
 * the file's three big-endian 16-bit sizes, then its voxels of 8, 16 or
 * 32 bits (big-endian; the size tells which), read into 0..1 once per
 * block.  The file is found beside the scene or on the include path and
 * read under the same rules as images.  interpolate 0 (none) and 1
 * (trilinear) are the pattern's; POV-Ray's tricubic 2 is reported as
 * unsupported.
 */
#include "cscene.h"

#include <stdio.h>
#include <stdlib.h>

#include "lang/ev.h"
#include "lang/ev_image.h"

/* The file's bytes, or NULL; *len its length.  On the heap. */
static unsigned char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	unsigned char *buf = NULL;
	size_t n = 0, cap = 0, got;
	do {
		if (n == cap) {
			cap = cap ? 2 * cap : 65536;
			buf = cs_realloc(buf, cap);
		}
		got = fread(buf + n, 1, cap - n, f);
		n += got;
	} while (got > 0);
	bool bad = ferror(f);
	fclose(f);
	if (bad) {
		cs_free(buf);
		return NULL;
	}
	*len = n;
	return buf;
}

static uint32_t big_endian(const unsigned char *p, int bytes)
{
	uint32_t v = 0;
	for (int i = 0; i < bytes; i++)
		v = v << 8 | p[i];
	return v;
}

/* The voxels of buf (len bytes) into d; an error message or NULL. */
static const char *decode(struct ev *E, const unsigned char *buf, size_t len,
			  struct sc_df3 *d)
{
	if (len < 6)
		return "shorter than its header";
	d->sx = (int)big_endian(buf, 2);
	d->sy = (int)big_endian(buf + 2, 2);
	d->sz = (int)big_endian(buf + 4, 2);
	size_t n = (size_t)d->sx * (size_t)d->sy * (size_t)d->sz;
	if (n == 0)
		return "it holds no voxels";
	size_t data = len - 6;
	int bytes = data == 4 * n ? 4 : data == 2 * n ? 2 : data == n ? 1 : 0;
	if (!bytes)
		return "its size is not that of its voxels (POV-Ray's \"Invalid "
		       "density file size\")";
	double max = bytes == 4 ? 4294967295.0 : bytes == 2 ? 65535.0 : 255.0;
	float *v = ARENA_ARRAY(E->perm, float, n);
	for (size_t i = 0; i < n; i++)
		v[i] = (float)(big_endian(buf + 6 + i * bytes, bytes) / max);
	d->values = v;
	return NULL;
}

const struct sc_df3 *ev_density_file(struct cursor *c)
{
	struct ev *E = c->E;
	const struct item *it = cur_next(c);
	if (!it || it->kind != IT_KEYWORD || it->kw != KW_DF3)
		ev_error_item(E, it ? it : c->blk, "density_file: df3 expected");
	const char *name = cur_string(c, "density_file: the file's name "
				      "expected");
	const struct item *at = &c->l->v[c->i - 1];
	struct sc_df3 *d = ARENA_NEW(E->perm, struct sc_df3);
	*d = (struct sc_df3){ .name = arena_strdup(E->perm, name) };
	char *path = ev_find_beside(E, name, at->span);
	if (!path)
		ev_error_item(E, at, "density_file: cannot find '%s'", name);
	if (!ev_may_read(E, path)) {
		cs_free(path);
		ev_error_item(E, at, "density_file: cannot read '%s': it is "
			      "outside the scene's directory, the current one "
			      "and the include path (see --allow-read)", name);
	}
	size_t len = 0;
	unsigned char *buf = slurp(path, &len);
	cs_free(path);
	if (!buf)
		ev_error_item(E, at, "density_file: cannot read '%s'", name);
	const char *why = decode(E, buf, len, d);
	cs_free(buf);
	if (why)
		ev_error_item(E, at, "density_file: '%s': %s", name, why);
	return d;
}

void ev_need_density_file(struct cursor *c, const struct item *it, void *obj)
{
	if (((struct sc_pattern *)obj)->kind != PAT_DENSITY_FILE)
		ev_error_item(c->E, it, "%s: 'interpolate' needs the "
			      "density_file pattern", c->what);
	const struct item *v = cur_peek(c);
	if (v && v->kind == IT_VALUE && v->val.type == VT_FLOAT &&
	    (v->val.u.f < 0 || v->val.u.f >= 2))
		ev_unsupported(c->E, v->span, v->frame, "density_file "
			       "interpolation other than 0 and 1 (tricubic)");
}
