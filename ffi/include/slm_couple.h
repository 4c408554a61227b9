/*
 * slm_couple.h -- the one definition of what crosses between the slm-couple programs.
 *
 * The driver (Rust: bindgen makes its structs from this file, ffi/build.rs its Kind and
 * Message enums from the table SLM_MESSAGES), slmFoam (C++) and slm-dem (Rust main over a
 * C++ shim) all include this header. Nothing else defines the wire layout.
 *
 * Transport: MPI over the intercommunicators made by MPI_Comm_spawn. The driver talks only
 * to rank 0 of each solver; a solver's rank 0 gathers/scatters inside its own world.
 *
 * Every message is a header (slm_msg_header, tag SLM_TAG_HEADER, sizeof bytes as MPI_BYTE)
 * followed, when header.count > 0, by one payload message (tag SLM_TAG_PAYLOAD, MPI_BYTE,
 * count * sizeof(record) bytes) whose record type is fixed by header.kind in the table
 * SLM_MESSAGES below. Programs do not send or read these by hand: the Rust Channel
 * (ffi/src/channel.rs) and the C++ slm::Channel (slm_couple_mpi.hpp) do.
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

/* Bump on any change of a struct, of the message table or of the message sequence.
 * 2: HELLO carries slm_hello (it reused header fields before) and RANKS the rank list;
 *    slm_step_report has named fields instead of value[4].
 * 3: slm_step_report carries the run-control figures (metal maxima, non-finite cells,
 *    clipped counts, the watched cell, DEM speed and overlap).
 * 4: CHECKPOINT (driver -> solver, answered with DONE).
 * 5: slm_particle_force carries the linearised drag (drag_coefficient, drag_velocity,
 *    spin_drag_coefficient, drag_spin) that the DEM integrates implicitly;
 *    slm_step_report the particles' largest displacement per exchange in cells. */
#define SLM_PROTOCOL_VERSION 5

/* MPI tags */
#define SLM_TAG_HEADER 7101
#define SLM_TAG_PAYLOAD 7102

/* Who a program is (slm_hello.role). */
#define SLM_ROLE_CFD 1
#define SLM_ROLE_DEM 2

/*
 * The message table: every kind once, with its payload record and how many records it
 * carries (NONE: no payload, ONE: exactly one record, MANY: header.count records).
 * The SLM_MSG_* kinds, slm_msg_name(), slm_msg_record_size(), slm_msg_arity(), the C++
 * slm::MessageRecord<kind> (slm_couple_mpi.hpp) and the Rust Message enum (ffi/build.rs)
 * are all made from it. Adding a message is one line here plus its handlers.
 *
 *   X(kind, NAME,     record,             records)   direction, meaning
 */
#define SLM_MESSAGES(X)                                                                   \
    X(1, HELLO,     slm_hello,          ONE)  /* solver -> driver: first message      */ \
    X(2, ADVANCE,   slm_none,           NONE) /* driver -> solver: step t0 -> t1      */ \
    X(3, PARTICLES, slm_particle,       MANY) /* dem -> driver -> cfd                 */ \
    X(4, FORCES,    slm_particle_force, MANY) /* cfd -> driver -> dem                 */ \
    X(5, MELT,      slm_melt_event,     MANY) /* cfd -> driver -> dem                 */ \
    X(6, DONE,      slm_step_report,    ONE)  /* solver -> driver: end of its part    */ \
    X(7, STOP,      slm_none,           NONE) /* driver -> solver: finish and exit    */ \
    X(8, ERROR,     char,               MANY) /* solver -> driver: fatal error text   */ \
    X(9, RANKS,     slm_rank_info,      MANY) /* solver -> driver: right after HELLO  */ \
    X(10, CHECKPOINT, char,             MANY) /* driver -> solver: write state, go on */

/*
 * What the kinds mean:
 *
 *  HELLO      solver -> driver  slm_hello             protocol version, role, time step;
 *                                                     header.step = -1
 *  RANKS      solver -> driver  slm_rank_info[nranks] right after HELLO: where each rank runs
 *  ADVANCE    driver -> solver  none                  advance from header.t0 to header.t1;
 *                                                     for DEM header.nsteps = DEM steps to run
 *  PARTICLES  dem -> driver,    slm_particle[count]   particle states after an advance
 *             driver -> cfd                           (from DEM: header.t0/t1 = DEM time
 *                                                     before/after, header.nsteps as asked)
 *  FORCES     cfd -> driver,    slm_particle_force[count]  hydrodynamic load per particle;
 *             driver -> dem                           DEM applies it at every step until
 *                                                     replaced, its drag part implicitly
 *                                                     (see slm_particle_force)
 *  MELT       cfd -> driver,    slm_melt_event[count] particles that met the melt criterion;
 *             driver -> dem                           DEM deletes them by id
 *  DONE       solver -> driver  slm_step_report       end of the solver's part of one step
 *  STOP       driver -> solver  none                  write final state, disconnect, exit 0
 *  ERROR      solver -> driver  char[count]           a fatal error text (any rank may send
 *                                                     it); the solver then exits
 *  CHECKPOINT driver -> solver  char[count]           between steps: write the state at the
 *                                                     end of step header.step (CFD: its time
 *                                                     directory, all ranks; DEM: a LIGGGHTS
 *                                                     restart into the directory named by
 *                                                     the text), answer DONE when written,
 *                                                     then wait for the next message
 *
 * Start: each solver sends HELLO, RANKS.
 * One coupling step k (t0 -> t1), the paper's solution procedure:
 *   driver -> dem  ADVANCE(k, nsteps)      dem -> driver  PARTICLES, DONE
 *   driver -> cfd  ADVANCE(k, t0, t1), PARTICLES
 *                                          cfd -> driver  FORCES, MELT, DONE
 *   driver -> dem  FORCES, MELT            (applied before the next ADVANCE)
 * A scene without particles has no DEM program; the CFD still gets ADVANCE and an empty
 * PARTICLES message each step.
 */

/* The payload "record" of the kinds without one; never sent. */
typedef struct slm_none {
    char unused;
} slm_none;

#define SLM_X_KIND_(kind, name, record, records) SLM_MSG_##name = kind,
enum slm_msg_kind { SLM_MESSAGES(SLM_X_KIND_) };
#undef SLM_X_KIND_

/* How many records a kind carries (the last column of the table). */
#define SLM_RECORDS_NONE 0
#define SLM_RECORDS_ONE 1
#define SLM_RECORDS_MANY 2

typedef struct slm_msg_header {
    int32_t kind;   /* SLM_MSG_* */
    int32_t flags;  /* reserved, 0 */
    int64_t step;   /* coupling step index, 0-based (-1 outside the steps) */
    int64_t count;  /* number of payload records (1 for a ONE kind, 0 for NONE) */
    int64_t nsteps; /* ADVANCE to the DEM and its PARTICLES: DEM steps; 0 otherwise */
    double t0;      /* start time of the step, s */
    double t1;      /* end time of the step, s */
} slm_msg_header;

typedef struct slm_hello {
    int32_t version;   /* SLM_PROTOCOL_VERSION the solver was built with */
    int32_t role;      /* SLM_ROLE_CFD or SLM_ROLE_DEM */
    int64_t nranks;    /* ranks of the solver's own world (the records of RANKS) */
    double time_step;  /* the solver's own time step, s (CFD: deltaT at start, DEM: its
                          LIGGGHTS timestep, which the driver checks against the case) */
    double start_time; /* the solver's time at start, s */
} slm_hello;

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

/*
 * The load on one particle over a coupling step. force and torque are the whole load at the
 * velocity v_p and spin w_p the particle had in the step's PARTICLES. Its viscous part is
 * linearised in the particle's motion (docs/coupling.md, "Implicit drag"):
 *     F_visc = c (u_f - v_p),   T_visc = c_w (w_f - w_p),
 * so the DEM applies F - c (u_f - v_p) as a constant force and the drag c (u_f - v) with the
 * particle's current v implicitly at every DEM step (likewise the torque). c = c_w = 0 (and
 * u_f = v_p, w_f = w_p): the whole load is explicit, as before version 5.
 */
typedef struct slm_particle_force {
    int64_t id;
    int64_t n_cells;         /* cells whose centre lies inside the particle */
    double force[3];         /* hydrodynamic force at v_p, w_p, N */
    double torque[3];        /* hydrodynamic torque about the centre at v_p, w_p, N m */
    double solid_volume;     /* painted solid volume sum((1 - eps) V_cell), m^3 */
    double mean_temperature; /* solid-volume-weighted temperature, K (0 if no energy eq.) */
    double drag_coefficient;      /* c, N s/m (>= 0) */
    double drag_velocity[3];      /* u_f, m/s: the velocity the drag relaxes v toward */
    double spin_drag_coefficient; /* c_w, N m s (>= 0) */
    double drag_spin[3];          /* w_f, rad/s: the spin the drag relaxes w toward */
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
    /* CFD with the energy equation (0 otherwise, and from DEM): */
    double laser_absorbed_w;    /* laser power absorbed in the step's last sub-step, W */
    double laser_transmitted_w; /* laser power leaving through the substrate bottom, W */
    double ledger_error;        /* cumulative energy-ledger error (absorbed - losses - dH,
                                   relative to the energy absorbed) */
    double losses_w;            /* surface losses (convection, radiation, evaporation), W */
    /* CFD run-control figures (docs/run-control.md); "metal" is alpha' = alpha1 + (1 - eps)
       > 0.5, the maxima are over the step's sub-steps and all ranks: */
    double max_metal_speed;        /* max |U| in metal, m/s */
    double peak_metal_temperature; /* max T in metal, K (0 without a T field) */
    int64_t nan_cells;             /* cells with a non-finite T, U or p_rgh (last sub-step) */
    int64_t cell_steps;            /* cumulative cells x sub-steps since the run started */
    int64_t sigma_floored;         /* cumulative cell-steps with sigma held at its floor */
    int64_t marangoni_clipped;     /* cumulative cell-steps with the Marangoni stress clipped */
    int64_t temperature_clipped;   /* cumulative cell-steps with T clipped by the ledger */
    int64_t delta_t_floor_steps;   /* cumulative sub-steps with deltaT held at minDeltaT */
    int32_t watch_kind;  /* SLM_WATCH_*: why slmFoam ended the step early; NONE: it did not,
                            and the watched cell is that of peak_metal_temperature */
    int32_t watch_rank;  /* the watched cell: rank, local cell index, centre, value there */
    int64_t watch_cell;
    double watch_x[3];
    double watch_value;
    /* DEM (0 from the CFD), at the end of the step, over all ranks: */
    double max_particle_speed;  /* max |v| of a particle, m/s */
    double max_contact_overlap; /* largest particle-particle or particle-wall overlap
                                   over the smaller radius */
    /* CFD (0 from the DEM): the largest particle displacement since the last exchange
       (PARTICLES of this step against those of the last), in cells (the cube root of the
       smallest cell the particle is painted in); 0 at the first step */
    double max_displacement_cells;
} slm_step_report;

/* slm_step_report.watch_kind: the watchdog's verdict on a CFD step. */
#define SLM_WATCH_NONE 0
#define SLM_WATCH_NAN_T 1       /* a non-finite temperature */
#define SLM_WATCH_NAN_U 2       /* a non-finite velocity */
#define SLM_WATCH_NAN_P 3       /* a non-finite pressure (p_rgh) */
#define SLM_WATCH_TEMPERATURE 4 /* metal temperature above watchdog maxTemperature */
#define SLM_WATCH_SPEED 5       /* metal speed above watchdog maxSpeed */

/* The kind's name ("HELLO"), or "unknown". */
static inline const char* slm_msg_name(int32_t kind)
{
    switch (kind) {
#define SLM_X_NAME_(kind, name, record, records) case kind: return #name;
        SLM_MESSAGES(SLM_X_NAME_)
#undef SLM_X_NAME_
    }
    return "unknown";
}

/* SLM_RECORDS_* of a kind, or -1 for a kind not in the table. */
static inline int slm_msg_arity(int32_t kind)
{
    switch (kind) {
#define SLM_X_ARITY_(kind, name, record, records) case kind: return SLM_RECORDS_##records;
        SLM_MESSAGES(SLM_X_ARITY_)
#undef SLM_X_ARITY_
    }
    return -1;
}

/* Bytes of one payload record of a kind (0: no payload, or a kind not in the table). */
static inline int64_t slm_msg_record_size(int32_t kind)
{
    switch (kind) {
#define SLM_X_SIZE_(kind, name, record, records) \
        case kind: return SLM_RECORDS_##records == SLM_RECORDS_NONE ? 0 : (int64_t)sizeof(record);
        SLM_MESSAGES(SLM_X_SIZE_)
#undef SLM_X_SIZE_
    }
    return 0;
}

#ifdef __cplusplus
}
#endif

#if defined(__cplusplus) && __cplusplus >= 201103L
static_assert(sizeof(slm_msg_header) == 48, "slm_msg_header layout");
static_assert(sizeof(slm_hello) == 32, "slm_hello layout");
static_assert(sizeof(slm_rank_info) == 64, "slm_rank_info layout");
static_assert(sizeof(slm_particle) == 104, "slm_particle layout");
static_assert(sizeof(slm_particle_force) == 144, "slm_particle_force layout");
static_assert(sizeof(slm_melt_event) == 48, "slm_melt_event layout");
static_assert(sizeof(slm_step_report) == 216, "slm_step_report layout");
#endif

#endif /* SLM_COUPLE_H */
