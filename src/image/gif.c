/*
 * gif.c: GIF through giflib, the only file that includes gif_lib.h: the
 * first image of the file, its indices and its palette (the image's own or
 * the file's), the transparent index of its graphics control block as
 * alpha 0, as POV-Ray reads it.
 */
#include "cscene.h"

#include <fcntl.h>
#include <stdio.h>
#include <string.h>

#include <gif_lib.h>

#include "base/alloc.h"
#include "image/picture.h"

/* giflib's message for err, which it has not for every code. */
static const char *gif_why(int err)
{
	const char *s = GifErrorString(err);
	return s ? s : "not a GIF file, or cut short";
}

/* The transparent index of image 0, or -1. */
static int transparent_index(GifFileType *g)
{
	GraphicsControlBlock gcb;
	if (g->ImageCount > 0 && DGifSavedExtensionToGCB(g, 0, &gcb) == GIF_OK)
		return gcb.TransparentColor;
	return -1;
}

static bool fill(GifFileType *g, struct picture *p, char *why)
{
	const SavedImage *im = &g->SavedImages[0];
	const ColorMapObject *map = im->ImageDesc.ColorMap ? im->ImageDesc.ColorMap
							    : g->SColorMap;
	if (!map || map->ColorCount < 1 || map->ColorCount > 256) {
		snprintf(why, PICTURE_WHY_MAX, "no colour table");
		return false;
	}
	int w = im->ImageDesc.Width, h = im->ImageDesc.Height;
	if (!im->RasterBits || !picture_alloc(p, w, h)) {
		snprintf(why, PICTURE_WHY_MAX, "bad image size");
		return false;
	}
	picture_alloc_palette(p, map->ColorCount);
	p->bits = 8;
	for (int i = 0; i < map->ColorCount; i++) {
		p->palette[i][0] = map->Colors[i].Red / 255.0f;
		p->palette[i][1] = map->Colors[i].Green / 255.0f;
		p->palette[i][2] = map->Colors[i].Blue / 255.0f;
	}
	int tr = transparent_index(g);
	if (tr >= 0 && tr < 256) {
		p->palette[tr][3] = 0;
		p->alpha = true;
	}
	for (size_t i = 0; i < (size_t)w * (size_t)h; i++) {
		uint8_t k = im->RasterBits[i];
		p->index[i] = k;
		memcpy(p->rgba + 4 * i, p->palette[k], sizeof p->palette[k]);
	}
	return true;
}

bool picture_read_gif(const char *path, struct picture *p, char *why)
{
	int err = 0;
	GifFileType *g = DGifOpenFileName(path, &err);
	if (!g) {
		snprintf(why, PICTURE_WHY_MAX, "%s", gif_why(err));
		return false;
	}
	bool ok = false;
	if (DGifSlurp(g) != GIF_OK)
		snprintf(why, PICTURE_WHY_MAX, "%s", gif_why(g->Error));
	else if (g->ImageCount < 1)
		snprintf(why, PICTURE_WHY_MAX, "no image in the file");
	else
		ok = fill(g, p, why);
	DGifCloseFile(g, &err);
	return ok;
}
