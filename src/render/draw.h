/* The GL side of drawing: the four shader programs (solid triangles, colour-mapped meshes,
 * text, gridded fields), the colour-map textures and the font atlases, and drawing gv_batch
 * and gv_grid contents with them. Needs a current context (fb.h). Everything else about a
 * frame is plain C. */
#ifndef GV_DRAW_H
#define GV_DRAW_H

#include "colormap.h"
#include "findfile.h"
#include "geom.h"
#include "font.h"

typedef struct gv_draw gv_draw;

/* Compiles the shaders found along `shaders` and uploads every colour map. */
gel_status gv_draw_create(const gv_search *shaders, gv_draw **out, gel_error *err);
void gv_draw_free(gv_draw **d);

/* Uploads a font's atlas as texture `slot` (0 or 1). */
gel_status gv_draw_font(gv_draw *d, int slot, const gv_font *f, gel_error *err);

/* Starts a frame: w x h output pixels, `scale` framebuffer pixels per output pixel along
 * each axis (gv_fb_scale), cleared to white. */
void gv_draw_begin(gv_draw *d, int w, int h, int scale);
/* Restricts drawing to a rectangle of output pixels (x0 < x1, y0 < y1, y down), or lifts
 * the restriction (NULL). */
void gv_draw_clip(gv_draw *d, const float *rect);
void gv_draw_solid(gv_draw *d, const gv_batch *b);
void gv_draw_field(gv_draw *d, const gv_batch *b, gv_cmap_id map);
void gv_draw_grid(gv_draw *d, const gv_grid *g, gv_cmap_id map);
void gv_draw_text(gv_draw *d, const gv_batch *b, int font_slot);
/* GL errors since the last call, as a status (a programming error if ever nonzero). */
gel_status gv_draw_check(gv_draw *d, gel_error *err);

#endif
