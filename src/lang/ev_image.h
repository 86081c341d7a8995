/*
 * ev_image: the image blocks of textures (image_map, bump_map,
 * image_pattern) and the image files height_field reads, found and
 * checked as include files are (see ev_image.c).
 */
#ifndef CSCENE_EV_IMAGE_H
#define CSCENE_EV_IMAGE_H

#include "cscene.h"

#include "image/picture.h"
#include "lang/ev.h"

/* The block's image with its modifiers, in perm; what names the block in
 * messages; bump_size: where bump_map's bump_size goes (NULL: the block
 * takes none). */
const struct sc_image *ev_image(struct ev *E, const struct item *blk,
				const char *what, cs_real *bump_size);
/* [FORMAT] "FILE" at c, read into *p (picture_free it); the name and the
 * format keyword as written (in perm or static).  Errors at the name. */
void ev_image_file(struct cursor *c, struct picture *p, const char **name,
		   const char **format);
/* name in the current directory, else beside the scene file whose span
 * at names it, else on the include path; a malloc'd path or NULL. */
char *ev_find_beside(struct ev *E, const char *name, struct cs_span at);
/* The path of image file name, named by item it, readable under the
 * scene's access rules (an error there otherwise), in perm. */
const char *ev_image_path(struct ev *E, const struct item *it,
			  const char *what, const char *name);

#endif
