/* draw.h — cairo pieces shared by `hempdem plot` and `hempdem render`:
 * the output surface chosen by the file's extension, round tick values,
 * a categorical palette, a colour map with its colour bar, text and legends.
 */
#pragma once

#include <cairo.h>
#include <glib.h>

G_BEGIN_DECLS

#define HDEM_DRAW_ERROR (hdem_draw_error_quark())
GQuark hdem_draw_error_quark(void);
typedef enum { HDEM_DRAW_ERROR_ARG, HDEM_DRAW_ERROR_WRITE } HdemDrawErrorCode;

/* A drawing of width x height (pixels for PNG, points for SVG and PDF) that
 * ends up in `path`: .png, .svg or .pdf, anything else an error. */
typedef struct {
  char *path;
  int width, height;
  gboolean png;
  cairo_surface_t *surface;
  cairo_t *cr;
} HdemCanvas;

HdemCanvas *hdem_canvas_new(const char *path, int width, int height, GError **error);
/* Writes the file and frees the canvas (also on failure). */
gboolean hdem_canvas_finish(HdemCanvas *c, GError **error);

/* "800x600" -> 800, 600 (each 16..20000); FALSE with an error otherwise. */
gboolean hdem_parse_size(const char *text, int *width, int *height, GError **error);

/* Round ticks covering [lo, hi]: step is 1, 2 or 5 x 10^k with about
 * `target` intervals; *lo and *hi are widened to multiples of the step.
 * A degenerate range (lo == hi) is widened first. Returns the step. */
double hdem_nice_range(double *lo, double *hi, int target);
/* Tick label of `value` on an axis with this step, divided by 10^exp10:
 * no more digits than the step needs, "0" for values within step/1e6 of it. */
void hdem_format_tick(char *buf, gsize size, double value, double step, int exp10);
/* The power of ten (a multiple of 3) an axis with this range is labelled in:
 * 0 for magnitudes in [0.01, 10000). */
int hdem_axis_exponent(double lo, double hi);

/* Categorical colours (Tableau 10, cycling) and a perceptual colour map
 * (viridis, t in [0, 1], clamped). */
void hdem_palette(guint k, double rgb[3]);
void hdem_colormap(double t, double rgb[3]);

typedef enum { HDEM_ALIGN_START, HDEM_ALIGN_CENTER, HDEM_ALIGN_END } HdemAlign;
/* Text at (x, y) aligned horizontally and vertically, in the current font. */
void hdem_draw_text(cairo_t *cr, double x, double y, const char *text, HdemAlign h, HdemAlign v);
/* The same rotated by -90 degrees (reading upwards), centred on (x, y). */
void hdem_draw_text_up(cairo_t *cr, double x, double y, const char *text);

typedef enum { HDEM_LEGEND_LINE, HDEM_LEGEND_DASHED, HDEM_LEGEND_DISC } HdemLegendStyle;
typedef struct {
  const char *label;
  double rgb[3];
  HdemLegendStyle style;
} HdemLegendItem;
/* The size of the legend hdem_draw_legend draws, in the current font. */
void hdem_legend_size(cairo_t *cr, const HdemLegendItem *items, gsize n, double *width,
                      double *height);
/* A framed legend whose top-right corner is at (right, top). */
void hdem_draw_legend(cairo_t *cr, double right, double top, const HdemLegendItem *items, gsize n);

/* "force (N)", "force (×1e-3 N)", "ratio" (unit "1": dimensionless). g_free it. */
char *hdem_axis_label(const char *name, const char *unit, int exp10);

/* A vertical colour bar of the colour map in the box (x, y, w, h), lo at the
 * bottom, with round tick labels on its right and its axis label above it. */
void hdem_draw_colorbar(cairo_t *cr, double x, double y, double w, double h, double lo, double hi,
                        const char *name, const char *unit);

/* The dash pattern of the k-th dashed line style (k = 0 solid). */
void hdem_set_dash(cairo_t *cr, guint k, double line_width);

G_END_DECLS
