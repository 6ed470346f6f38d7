/* energy.h — the energy ledger of a run: what the contacts and bonds hold
 * now, and what was dissipated, put in or carried out since the start; and
 * the kinetic and potential energies of the balls now (energy.c).
 *
 * The phases that book a term write it here (sim.c: damping and the walls'
 * work; forces.c: contacts and bonds; outflow.c: the pieces that left);
 * quantities.c and the host table read it, checkpoint.c saves and restores
 * it. Over MPI ranks every term but `outflow` is booked from sums over all
 * ranks (each rank holds the same value); `outflow` is this rank's share,
 * summed over the ranks where it is read. */
#pragma once

#include <glib.h>
#include "hempdem-plugin.h"

G_BEGIN_DECLS

typedef struct {
  double strain;              /* J stored in contacts at the last energy evaluation */
  double bond;                /* J stored in bonds at the last energy evaluation */
  double damping;             /* J dissipated by local damping so far */
  double contact_dissipation; /* J dissipated in contacts so far */
  double bond_broken;         /* J of elastic energy the bonds held when they broke, so far */
  double boundary;            /* J of work done by walls on balls so far */
  double outflow;             /* J of kinetic + potential energy carried out by the pieces
                                 that left this rank through an outlet so far */
  double inflow;              /* J of kinetic + potential energy brought in by the balls
                                 particle factories inserted so far */
} HdemEnergyLedger;

/* Kinetic energy (J), translation and rotation, of the balls that are not
 * members of a clump and of the clumps not released (a member ball counts
 * through its clump). Summed in blocks of HDEM_BALL_BLOCK balls, so the
 * value does not depend on the threads; over MPI ranks the sum over all
 * ranks. */
double hdem_sim_kinetic_energy(const HdemSim *sim);
/* Potential energy (J) in gravity, -m g . x over the balls and clumps (zero
 * at the origin), summed as the kinetic energy. */
double hdem_sim_potential_energy(const HdemSim *sim);

G_END_DECLS
