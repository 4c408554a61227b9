/*
 * slm_couple.h -- the one definition of what crosses between the slm-couple programs.
 *
 * The driver (Rust, bindgen makes its types from this file), slmFoam (C++) and slm-dem
 * (Rust main over a C++ shim) all include this header. Nothing else defines the wire layout.
 *
 * Transport: MPI over the intercommunicators made by MPI_Comm_spawn. The driver talks only
 * to rank 0 of each solver; a solver's rank 0 gathers/scatters inside its own world.
 *
 * Every message is a header (slm_msg_header, tag SLM_TAG_HEADER, sizeof bytes as MPI_BYTE)
 * followed, when header.count > 0, by one payload message (tag SLM_TAG_PAYLOAD, MPI_BYTE,
 * count * sizeof(record) bytes) whose record type is fixed by header.kind.
 *
 * All structs are plain data with 8-byte aligned members, so their layout is the same in
 * C, C++ and #[repr(C)] Rust on every platform we target (checked by static asserts below
 * and by layout tests in the ffi crate).
 */
#ifndef SLM_COUPLE_H
#define SLM_COUPLE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bump on any change of a struct or of the message sequence. */
#define SLM_PROTOCOL_VERSION 1

/* MPI tags */
#define SLM_TAG_HEADER 7101
#define SLM_TAG_PAYLOAD 7102

/* Who a program is (slm_hello.role). */
#define SLM_ROLE_CFD 1
#define SLM_ROLE_DEM 2

/*
 * Message kinds (slm_msg_header.kind) and their payload record:
 *
 *  HELLO      solver -> driver  slm_rank_info[nranks]   first message after spawn;
 *                                                       header.nsteps = protocol version,
 *                                                       header.t0 = the solver's own time step
 *                                                       (DEM: its timestep), header.flags = role
 *  ADVANCE    driver -> solver  none                    advance from t0 to t1; for DEM
 *                                                       header.nsteps = DEM steps to run
 *  PARTICLES  dem -> driver,    slm_particle[count]     particle states after an advance
 *             driver -> cfd
 *  FORCES     cfd -> driver,    slm_particle_force[count]  hydrodynamic load per particle;
 *             driver -> dem                             DEM applies it at every step until
 *                                                       replaced
 *  MELT       cfd -> driver,    slm_melt_event[count]   particles that met the melt criterion;
 *             driver -> dem                             DEM deletes them by id
 *  DONE       solver -> driver  slm_step_report[1]      end of the solver's part of one step
 *  STOP       driver -> solver  none                    write final state, disconnect, exit 0
 *  ERROR      solver -> driver  char[count]             a fatal error text; the solver then exits
 *
 * One coupling step k (t0 -> t1), the paper's solution procedure:
 *   driver -> dem  ADVANCE(k, nsteps)      dem -> driver  PARTICLES, DONE
 *   driver -> cfd  ADVANCE(k, t0, t1), PARTICLES
 *                                          cfd -> driver  FORCES, MELT, DONE
 *   driver -> dem  FORCES, MELT            (applied before the next ADVANCE)
 * A scene without particles has no DEM program; the CFD still gets ADVANCE and an empty
 * PARTICLES message each step.
 */
#define SLM_MSG_HELLO 1
#define SLM_MSG_ADVANCE 2
#define SLM_MSG_PARTICLES 3
#define SLM_MSG_FORCES 4
#define SLM_MSG_MELT 5
#define SLM_MSG_DONE 6
#define SLM_MSG_STOP 7
#define SLM_MSG_ERROR 8

typedef struct slm_msg_header {
    int32_t kind;   /* SLM_MSG_* */
    int32_t flags;  /* kind-specific; 0 unless stated */
    int64_t step;   /* coupling step index, 0-based */
    int64_t count;  /* number of payload records */
    int64_t nsteps; /* kind-specific (see above) */
    double t0;      /* start time of the step, s */
    double t1;      /* end time of the step, s */
} slm_msg_header;

typedef struct slm_rank_info {
    int32_t rank; /* rank in the solver's own MPI_COMM_WORLD */
    int32_t pid;  /* process id on its host */
    char host[56];
} slm_rank_info;

typedef struct slm_particle {
    int64_t id;       /* LIGGGHTS atom tag: stable through deletions, gaps are normal */
    int32_t type;     /* LIGGGHTS atom type */
    int32_t flags;    /* reserved, 0 */
    double x[3];      /* position, m */
    double v[3];      /* velocity, m/s */
    double omega[3];  /* angular velocity, rad/s */
    double radius;    /* m */
    double density;   /* kg/m^3 */
} slm_particle;

typedef struct slm_particle_force {
    int64_t id;
    int64_t n_cells;         /* cells whose centre lies inside the particle */
    double force[3];         /* hydrodynamic force, N */
    double torque[3];        /* hydrodynamic torque about the centre, N m */
    double solid_volume;     /* painted solid volume sum((1 - eps) V_cell), m^3 */
    double mean_temperature; /* solid-volume-weighted temperature, K (0 if no energy eq.) */
} slm_particle_force;

typedef struct slm_melt_event {
    int64_t id;
    double volume;      /* volume handed to the melt, m^3 */
    double temperature; /* mean temperature at deletion, K */
    double x[3];        /* centre at deletion, m */
} slm_melt_event;

typedef struct slm_step_report {
    double wall_seconds;     /* wall time of this solver's part of the step */
    double cpu_seconds;      /* user CPU of rank 0 in this step */
    double coupling_seconds; /* of which exchange + painting + force integration */
    int64_t sub_steps;       /* CFD time steps (or DEM steps) taken */
    int64_t n_particles;     /* particles this solver holds now */
    int64_t n_cells_painted; /* CFD: cells with eps < 1 */
    double value[4];         /* solver-specific figures (CFD: absorbed power, ...), 0 if unused */
} slm_step_report;

#ifdef __cplusplus
}
#endif

#if defined(__cplusplus) && __cplusplus >= 201103L
static_assert(sizeof(slm_msg_header) == 48, "slm_msg_header layout");
static_assert(sizeof(slm_rank_info) == 64, "slm_rank_info layout");
static_assert(sizeof(slm_particle) == 104, "slm_particle layout");
static_assert(sizeof(slm_particle_force) == 80, "slm_particle_force layout");
static_assert(sizeof(slm_melt_event) == 48, "slm_melt_event layout");
static_assert(sizeof(slm_step_report) == 80, "slm_step_report layout");
#endif

#endif /* SLM_COUPLE_H */
