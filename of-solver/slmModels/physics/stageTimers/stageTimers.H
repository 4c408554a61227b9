/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Namespace
    Foam::stageTimers

Description
    Where slmFoam's time goes, per rank: wall and CPU seconds of each stage
    of the time loop (pressure, VoF, energy, momentum, painting, the laser's
    column sums, the particle exchange, ...), for the scaling benchmark
    (`slm-couple bench scaling`, docs/scaling.md).

    Exclusive accounting: a scope charges the clock to its stage; a scope
    opened inside another (the laser's column sums inside the energy
    equation) pauses the outer one, so the stages add up to the time since
    start() with nothing counted twice. Time outside every scope is "rest".
    Two clock reads per scope boundary, nothing else.

    One process-wide set of timers, so that the models of slmModels (the
    laser, the painter) can open their own scopes. Before start() a scope
    does nothing (checkCase, set-up).

    write() puts one table per rank into postProcessing/stageTimes/
    (rank<N>.dat, whitespace-separated: stage wall_s cpu_s calls) and a
    summary over ranks in the log. The same file splits stage mpi by the
    stage that made the calls (rows mpiOf:<stage> wall_s cpu_s calls): which
    part of the loop waits at its reductions and halo exchanges.

SourceFiles
    stageTimers.C

\*---------------------------------------------------------------------------*/

#ifndef stageTimers_H
#define stageTimers_H

#include "label.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;
class fvMesh;

namespace stageTimers
{

//- The stages. Keep names() in stageTimers.C in this order.
enum stage : int
{
    rest = 0,           //!< outside every scope (time step, write, diagnostics)
    energy,             //!< TEqn.H and the enthalpy transport
    laserColumns,       //!< the laser's column sums across ranks (in energy)
    alpha,              //!< isoAdvector VoF sub-cycles
    momentum,           //!< UEqn.H
    pressure,           //!< pEqn.H (the PIMPLE correctors)
    ibProjection,       //!< immersed boundary: rigid-body velocity, pIB solve
    painting,           //!< paintParticles.H: void fraction, melt check
    exchange,           //!< particle load integration, receiving and sending
    particleReductions, //!< per-particle sums across ranks (in painting, exchange)
    mpi,                //!< inside a blocking MPI call (slmFoam/stageTimersMpi.C):
                        //!< communication and waiting for other ranks, out of
                        //!< the stage that made the call
    driverWait,         //!< waiting for the driver's next message (DEM time)
    nStages
};

//- Stage names, as written in the tables
const char* name(stage s);

//- Begin the accounting on this rank (the clock runs as "rest" from now)
void start();

//- Whether start() was called
bool running();

//- Enter / leave a stage (prefer scope). Leaving an mpi scope also books
//  its time to the stage under it, the caller (the rows mpiOf:<stage>)
void push(stage s);
void pop();

//- The stage being charged now
stage current();

//- Accumulated wall and CPU seconds and the number of scopes of a stage
double wall(stage s);
double cpu(stage s);
label calls(stage s);

//- Write this rank's table into postProcessing/stageTimes/ and the
//  summary over ranks (collective: every rank calls it) into the log
void write(const Time& runTime, const fvMesh& mesh);

//- Charges the stage from construction to destruction
class scope
{
public:
    explicit scope(stage s)
    {
        push(s);
    }
    ~scope()
    {
        pop();
    }
    scope(const scope&) = delete;
    void operator=(const scope&) = delete;
};

//- f() charged to the stage, its value returned (a scope around an
//  expression, e.g. a loop condition)
template<class F>
auto timed(stage s, F&& f) -> decltype(f())
{
    const scope sc(s);
    return f();
}

} // End namespace stageTimers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
