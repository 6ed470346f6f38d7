/* models.h — the contact-model instances and the tables that say which of
 * them acts between two materials (DESIGN 4, "Contact models").
 *
 * A `contacts:` entry covers the material pairs its `between` names; the
 * first entry that covers a pair acts on it. The tables are resolved
 * lazily: a pair is looked at once both its materials are in use (a ball's
 * material for either side of a ball-ball pair, a ball's and a wall's for a
 * ball-wall pair), and each model is handed its new pairs in prepare()
 * before the next force evaluation. A material whose values change during
 * a run (a growth's friction, host->material_set) makes every model prepare
 * all its pairs again.
 *
 * models.c owns the tables: it builds, prepares and looks them up, and
 * calls nothing else of the engine; sim.c and forces.c use it. */
#pragma once

#include <glib.h>
#include "hempdem-plugin.h"
#include "plugin/registry.h"

G_BEGIN_DECLS

#define HDEM_MAX_HISTORY 64 /* history fields per contact */

/* One contact-model instance: a `contacts:` entry or a `bonds:` type. */
typedef struct {
  const HdemContactModelClass *cls;
  const HdemPlugin *plugin;        /* that registered cls (crash reports), or NULL */
  void *self;                      /* what create() returned */
  void *params;                    /* the filled params struct (owned) */
  char *label;                     /* "contacts[0] (linear)", for messages */
  char *name;                      /* bond types: the name under `bonds:`; NULL for contacts */
  gint32 between[2];               /* materials this entry covers, -1 = any ("*") */
  GArray *pairs;                   /* HdemMaterialPair handed to prepare() */
  gsize n_prepared;                /* pairs already handed to prepare() */
  gboolean flip[HDEM_MAX_HISTORY]; /* history field negated when a pair is reversed */
  guint n_history;                 /* history fields its contacts carry (the class's, or fewer:
                                      HdemContactModelClass.instance_needs) */
  guint32 flags;                   /* HDEM_MODEL_*: the class's, less what the instance needs not */
} HdemModel;

/* Material pair -> model instance. The square tables are indexed
 * [a * n_materials + b] with a the material of the ball (ball i of a
 * ball-ball pair) and b that of the other ball or of the wall; a model
 * index is one of HdemSim.models, below n_contact_models. */
/* A `contacts:` entry with `model: none`: the pairs it covers pass through
 * each other, as asked (not an oversight). */
typedef struct {
  gint32 between[2]; /* materials, -1 = any ("*") */
  guint before;      /* the number of model entries before it in `contacts:` */
} HdemNoneEntry;

#define HDEM_MODEL_UNMODELLED (-1) /* no `contacts:` entry covers the pair */
#define HDEM_MODEL_NONE       (-3) /* a `model: none` entry covers it */

typedef struct {
  gsize n_materials;       /* materials the square tables cover (1); 0 before they exist */
  gint16 *ball_model;      /* n x n: model of a ball-ball pair, HDEM_MODEL_UNMODELLED (-1) or
                              HDEM_MODEL_NONE (-3) for none, -2 = not resolved yet */
  gint32 *ball_pair;       /* n x n: index of that material pair in the model's pairs (1) */
  gint16 *wall_model;      /* n (ball) x n (wall): model of a ball-wall pair, as ball_model */
  gint32 *wall_pair;       /* n (ball) x n (wall): index in that model's pairs (1) */
  gboolean *ball_material; /* per material: some ball has (had) it; NULL before any is used */
  gboolean *wall_material; /* per material: some wall has it; allocated with ball_material */
  gboolean dirty; /* a material came into use or changed: pairs to resolve or prepare again */
  GArray *none;   /* HdemNoneEntry: the `model: none` entries, in file order (or NULL) */
} HdemModelTables;

/* Records a `model: none` entry, after `before` model entries. */
void hdem_models_add_none(HdemModelTables *t, gint32 a, gint32 b, guint before);

/* The pairs of materials in use (ball-ball and ball-wall) that no
 * `contacts:` entry covers, as "'a' and 'b', 'a' and wall material 'w'",
 * or NULL when every pair is covered (a `model: none` entry covers too). */
char *hdem_models_unmodelled(HdemSim *sim);

/* Frees a model instance (destroy() in a crash frame, its params and pairs):
 * the free function of HdemSim.models. */
void hdem_model_free(gpointer model);

/* Frees the tables (not the models). */
void hdem_models_clear(HdemModelTables *t);

/* Marks a material as used by a ball or a wall: its pairs get resolved and
 * prepared before the next force evaluation. An index out of range is
 * ignored. */
void hdem_models_use_material(HdemSim *sim, int32_t material, gboolean wall);

/* Every model prepares all its pairs again before the next force evaluation
 * (a material's values changed). */
void hdem_models_reprepare(HdemSim *sim);

/* Resolves the pairs of the materials in use and hands every contact model
 * its new pairs (prepare(), in a crash frame); nothing when nothing is
 * dirty. FALSE when a model's prepare() failed: *failed is that model, and
 * what it reported through host->error() is in sim->run.error. */
gboolean hdem_models_prepare(HdemSim *sim, const HdemModel **failed);

/* The history fields negated when the ball pair (i, j) is reversed, or
 * NULL when no model acts between their materials (HdemFlipFn of
 * neighbor.h; data is the HdemSim). */
const gboolean *hdem_models_pair_flip(void *sim, gint64 i, gint64 j);

/* The model acting between a ball of material a and a ball of material b
 * (-1: none), and in *pair the index of the material pair in its pairs. */
static inline gint16
hdem_models_ball(const HdemModelTables *t, gint32 a, gint32 b, gint32 *pair)
{
  gsize k = (gsize)a * t->n_materials + (gsize)b;
  *pair = t->ball_pair[k];
  return t->ball_model[k];
}

/* The model acting between a ball of material a and a wall of material w
 * (-1: none, also for a wall without material, w < 0), and in *pair the
 * index of the material pair in its pairs. */
static inline gint16
hdem_models_wall(const HdemModelTables *t, gint32 a, gint32 w, gint32 *pair)
{
  if (w < 0) {
    *pair = -1;
    return -1;
  }
  gsize k = (gsize)a * t->n_materials + (gsize)w;
  *pair = t->wall_pair[k];
  return t->wall_model[k];
}

/* Whether some wall has material w. */
static inline gboolean
hdem_models_wall_material_used(const HdemModelTables *t, gint32 w)
{
  return t->wall_material[w];
}

G_END_DECLS
