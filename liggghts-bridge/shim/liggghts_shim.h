/*
 * liggghts_shim.h -- a small C ABI over libliggghts (LIGGGHTS 3.8) for slm-dem.
 *
 * All functions except slm_lig_error / slm_lig_timestep / slm_lig_time / slm_lig_ntimestep
 * are collective over the communicator LIGGGHTS was opened on: every rank must call them
 * with the same arguments (the same force and id lists on every rank).
 *
 * Return codes:
 *   SLM_LIG_OK          success
 *   SLM_LIG_ERR_ALL     LIGGGHTS stopped with Error::all (collective); every rank got it.
 *                       The LIGGGHTS instance is dead: do not call it again, only exit.
 *   SLM_LIG_ERR_ONE     LIGGGHTS stopped with Error::one on this rank only; the other ranks
 *                       may be blocked inside LIGGGHTS. Report, then slm_lig_abort().
 *   SLM_LIG_ERR_BRIDGE  the bridge refused a request (unknown id, missing fix ...); LIGGGHTS
 *                       is unchanged and usable; every rank got the same code.
 * slm_lig_error() then gives the text (LIGGGHTS's ERROR lines and the script line).
 */
#ifndef SLM_LIGGGHTS_SHIM_H
#define SLM_LIGGGHTS_SHIM_H

#include <stddef.h>
#include <stdint.h>

#include "slm_couple.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SLM_LIG_OK 0
#define SLM_LIG_ERR_ALL 1
#define SLM_LIG_ERR_ONE 2
#define SLM_LIG_ERR_BRIDGE 3

typedef struct slm_lig slm_lig;

/* Open LIGGGHTS on the communicator with Fortran handle comm_f (MPI_Comm_c2f).
 * log_file: LIGGGHTS log (-log); screen_to_stdout: rank 0 also echoes LIGGGHTS's screen
 * output to stdout (stand-alone mode), otherwise the screen output is only kept in memory
 * for error messages. On failure *out is NULL and the return code tells why. */
int slm_lig_open(int32_t comm_f, const char *log_file, int screen_to_stdout, slm_lig **out);

/* Run an input script (read by rank 0, line numbers tracked for error messages). */
int slm_lig_file(slm_lig *h, const char *path);

/* Continue from a restart file: in the next slm_lig_file, every line whose first word is
 * `read_restart`, and every plain `read_data FILE` line, becomes `read_restart file` (the
 * line count stays, so errors name the script's lines). A script with neither is then
 * refused. NULL or "": no substitution. */
int slm_lig_restart_from(slm_lig *h, const char *file);

/* One LIGGGHTS command. */
int slm_lig_command(slm_lig *h, const char *cmd);

/* Advance nsteps DEM steps: `run N` the first time and after particles were deleted,
 * `run N pre no post no` otherwise. */
int slm_lig_run(slm_lig *h, int64_t nsteps);

double slm_lig_timestep(slm_lig *h);  /* DEM time step, s */
double slm_lig_time(slm_lig *h);      /* simulation time, s */
int64_t slm_lig_ntimestep(slm_lig *h);
/* Global number of particles (atom->natoms, the same on every rank; collective-free). */
int64_t slm_lig_natoms(slm_lig *h);
/* The simulation box (domain->boxlo/boxhi) and which directions are periodic (collective-free). */
void slm_lig_box(slm_lig *h, double lo[3], double hi[3], int periodic[3]);

/* Gather all particles on rank 0, sorted by id. On rank 0, out must hold cap records
 * (cap >= slm_lig_natoms); *n receives the number written. Other ranks: out may be NULL. */
int slm_lig_gather(slm_lig *h, slm_particle *out, int64_t cap, int64_t *n);

/* Replace the hydrodynamic force and torque of every particle: those listed get f[n].force
 * and f[n].torque, all others zero. They act at every DEM step until replaced (through the
 * dragforce / hdtorque arrays of the script's fix couple/cfd/force). An id that does not
 * exist, or non-zero loads without the couple/cfd fixes in the script, is refused. */
int slm_lig_set_forces(slm_lig *h, const slm_particle_force *f, int64_t n);

/* Delete particles by id; all other ids and states stay unchanged (compress no).
 * An id that does not exist is refused before anything is deleted. */
int slm_lig_delete(slm_lig *h, const int64_t *ids, int64_t n);

/* 1 if the script defined its own `restart` output, else 0. */
int slm_lig_has_restart_output(slm_lig *h);

/* Write a restart file (write_restart). Creates no directories. */
int slm_lig_write_restart(slm_lig *h, const char *path);

/* The largest contact overlap over every DEM step that slm_lig_run ran since the last call,
 * and at the current positions: particle-particle (pair neighbour list) and
 * particle-primitive-wall, divided by the smaller radius (the particle's, at a wall);
 * 0 without contact. Resets the per-step maximum. Collective; *out is the same on every rank. */
int slm_lig_max_overlap(slm_lig *h, double *out);

/* Text of the last error on this rank ("" if none). */
const char *slm_lig_error(void);

/* Close LIGGGHTS (only after success; never after SLM_LIG_ERR_ALL/ONE). */
void slm_lig_close(slm_lig *h);

/* MPI_Abort on LIGGGHTS's communicator (for SLM_LIG_ERR_ONE). Does not return. */
void slm_lig_abort(slm_lig *h, int code);

#ifdef __cplusplus
}
#endif

#endif /* SLM_LIGGGHTS_SHIM_H */
