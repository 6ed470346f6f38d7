/* factory.h — what the engine, the checkpoint and the summary see of the
 * particle factories (`factories:`, build/factory.c): the state of each
 * factory that a resume must restore, and the smallest balls they will make
 * (for the automatic time step). The factories themselves, their parsing
 * and the insertion live in build/factory.c, which the step loop calls
 * through HdemSim.build.factories_step. */
#pragma once

#include <glib.h>
#include "engine/rng.h"

G_BEGIN_DECLS

/* The running state of one factory; pointer-free, saved as bytes. */
typedef struct {
  gint64 count;       /* balls inserted so far */
  double mass;        /* kg inserted so far */
  double owed;        /* due by now and not inserted, in the rate's unit: kg (mass_rate) or
                         balls (count_rate) */
  double max_owed;    /* the largest `owed` after an insertion so far (same unit) */
  gint64 failures;    /* times a ball found no free place (max_attempts used up) */
  double next_radius; /* radius of the next ball, drawn ahead (m) */
  HdemRng rng;        /* the factory's own stream (seed, factory name) */
  gint32 warned;      /* the falling-behind warning was given */
  gint32 reserved;
} HdemFactoryState;

/* A ball the time step must allow for before it exists (a factory's
 * smallest ball). */
typedef struct {
  double radius;    /* m */
  double mass;      /* kg */
  int32_t material; /* material index */
} HdemDtProbe;

G_END_DECLS
