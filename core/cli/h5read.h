/* h5read.h — reading results.h5 for `hempdem plot` and `hempdem render`.
 *
 * A thin, read-only layer over the HDF5 C API: open a file, list a group's
 * children, read a numeric dataset as doubles or int64 whatever its stored
 * type, read string and double attributes. Every failure is a GError whose
 * message names the file and the object ("out/results.h5: no /histories/ek").
 *
 * Also the command-line rule shared by both commands: an argument that is
 * an existing path names results (a results.h5 file, a run directory holding
 * one, or a sweep directory whose members 000/, 001/, ... hold one each).
 */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

#define HDEM_H5_ERROR (hdem_h5_error_quark())
GQuark hdem_h5_error_quark(void);
typedef enum {
  HDEM_H5_ERROR_OPEN,    /* not a readable HDF5 file */
  HDEM_H5_ERROR_MISSING, /* the object does not exist */
  HDEM_H5_ERROR_SHAPE,   /* wrong rank or type */
  HDEM_H5_ERROR_READ     /* an HDF5 read failed */
} HdemH5ErrorCode;

typedef struct HdemH5 HdemH5;

HdemH5 *hdem_h5_open(const char *path, GError **error);
void hdem_h5_close(HdemH5 *f); /* NULL-safe */
const char *hdem_h5_path(const HdemH5 *f);

/* TRUE if the object at `path` (absolute, e.g. "/snapshots/000003/fragment") exists. */
gboolean hdem_h5_exists(HdemH5 *f, const char *path);

/* The names of the children of group `path`, sorted (strcmp); an empty array
 * when the group does not exist. Free with g_ptr_array_unref. */
GPtrArray *hdem_h5_list(HdemH5 *f, const char *path);

/* A numeric dataset of rank 1 or 2 as doubles, row-major; *rows and *cols
 * (1 for rank 1) give the shape. NULL with an error if missing or not numeric.
 * An empty dataset gives a non-NULL buffer with *rows = 0. g_free the result. */
double *hdem_h5_read_doubles(HdemH5 *f, const char *path, gsize *rows, gsize *cols, GError **error);
/* The same as int64 (rank 1). */
gint64 *hdem_h5_read_ints(HdemH5 *f, const char *path, gsize *n, GError **error);

/* The string attribute `name` of the object at `path`, or NULL. g_free it. */
char *hdem_h5_string_attr(HdemH5 *f, const char *path, const char *name);
/* The numeric attribute `name` of `path` in *value; FALSE if absent. */
gboolean hdem_h5_double_attr(HdemH5 *f, const char *path, const char *name, double *value);

/* One results file named on the command line. */
typedef struct {
  char *path;  /* the results.h5 */
  char *label; /* how a plot names it: the member directory ("000") or run directory */
} HdemResultsRef;
void hdem_results_ref_free(HdemResultsRef *ref);

/* Appends the results files `arg` names to `out` (HdemResultsRef *, owns them):
 * a file itself; DIR/results.h5; or, for a sweep directory without one, every
 * DIR/NNN/results.h5 in order. FALSE with an error naming `arg` otherwise. */
gboolean hdem_results_resolve(const char *arg, GPtrArray *out, GError **error);

/* The material names of the run, in index order, from /config's `materials:`
 * (NULL if they cannot be read). g_strfreev the result. */
char **hdem_h5_material_names(HdemH5 *f);

G_END_DECLS
