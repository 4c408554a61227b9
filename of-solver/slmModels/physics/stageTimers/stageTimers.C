/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam
\*---------------------------------------------------------------------------*/

#include "stageTimers.H"
#include "Time.H"
#include "fvMesh.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

#include <time.h>
#include <fstream>
#include <iomanip>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using Foam::stageTimers::stage;
using Foam::stageTimers::nStages;

const char* const stageNames[nStages] =
{
    "rest",
    "energy",
    "laserColumns",
    "alpha",
    "momentum",
    "pressure",
    "ibProjection",
    "painting",
    "exchange",
    "particleReductions",
    "mpi",
    "driverWait"
};

// Deep enough for every nesting of the time loop (at most three today)
constexpr int maxDepth = 32;

struct timers
{
    bool running = false;
    double wall[nStages] = {};
    double cpu[nStages] = {};
    Foam::label calls[nStages] = {};
    // stage mpi split by the stage that made the calls
    double mpiWall[nStages] = {};
    double mpiCpu[nStages] = {};
    Foam::label mpiCalls[nStages] = {};
    stage stack[maxDepth] = {};
    int depth = 0;                 // stack[depth] is the stage being charged
    int overflow = 0;              // scopes deeper than maxDepth (charged to the top)
    double lastWall = 0, lastCpu = 0;
    double startWall = 0, startCpu = 0;
};

timers& the()
{
    static timers t;
    return t;
}

double wallNow()
{
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return double(ts.tv_sec) + 1e-9*double(ts.tv_nsec);
}

// user + system CPU of the process (MPI's progress threads included)
double cpuNow()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9*double(ts.tv_nsec);
}

// Charge the clock since the last boundary to the stage on top; the wall
// and CPU seconds charged are left in dWall, dCpu
void charge(timers& t, double& dWall, double& dCpu)
{
    const double w = wallNow(), c = cpuNow();
    const stage s = t.stack[t.depth];
    dWall = w - t.lastWall;
    dCpu = c - t.lastCpu;
    t.wall[s] += dWall;
    t.cpu[s] += dCpu;
    t.lastWall = w;
    t.lastCpu = c;
}

void charge(timers& t)
{
    double dWall, dCpu;
    charge(t, dWall, dCpu);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

const char* Foam::stageTimers::name(stage s)
{
    return (s >= 0 && s < nStages) ? stageNames[s] : "unknown";
}


void Foam::stageTimers::start()
{
    timers& t = the();
    t = timers();
    t.running = true;
    t.startWall = t.lastWall = wallNow();
    t.startCpu = t.lastCpu = cpuNow();
}


bool Foam::stageTimers::running()
{
    return the().running;
}


void Foam::stageTimers::push(stage s)
{
    timers& t = the();
    if (!t.running) return;
    charge(t);
    ++t.calls[s];
    if (t.depth + 1 < maxDepth)
    {
        t.stack[++t.depth] = s;
    }
    else
    {
        ++t.overflow;
    }
}


void Foam::stageTimers::pop()
{
    timers& t = the();
    if (!t.running) return;
    if (t.overflow > 0)
    {
        --t.overflow;
        return;
    }
    double dWall, dCpu;
    charge(t, dWall, dCpu);
    if (t.depth > 0)
    {
        // A blocking MPI call is one mpi scope with nothing nested in it:
        // what was just charged to mpi is that call's, and the stage under
        // it on the stack made the call
        const stage caller = t.stack[t.depth - 1];
        if (t.stack[t.depth] == Foam::stageTimers::mpi)
        {
            t.mpiWall[caller] += dWall;
            t.mpiCpu[caller] += dCpu;
            ++t.mpiCalls[caller];
        }
        --t.depth;
    }
}


Foam::stageTimers::stage Foam::stageTimers::current()
{
    const timers& t = the();
    return t.stack[t.depth];
}


double Foam::stageTimers::wall(stage s)
{
    return the().wall[s];
}


double Foam::stageTimers::cpu(stage s)
{
    return the().cpu[s];
}


Foam::label Foam::stageTimers::calls(stage s)
{
    return the().calls[s];
}



void Foam::stageTimers::write(const Time& runTime, const fvMesh& mesh)
{
    timers& t = the();
    if (!t.running) return;
    charge(t);

    const double totalWall = wallNow() - t.startWall;
    const double totalCpu = cpuNow() - t.startCpu;
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // This rank's table (plain C++ streams: every rank writes its own file)
    const fileName dir(runTime.globalPath()/"postProcessing"/"stageTimes");
    mkDir(dir);
    const fileName file(dir/("rank" + Foam::name(me) + ".dat"));
    {
        std::ofstream os(file.c_str());
        os  << "# slmFoam stage times (stageTimers): rank " << me << " of "
            << nProcs << ", " << mesh.nCells() << " cells, end time "
            << runTime.value() << " s\n"
            << "# stage wall_s cpu_s calls (exclusive: nested stages are"
               " not in their parent; total = the sum)\n"
            << std::setprecision(9);
        for (int s = 0; s < nStages; ++s)
        {
            os  << stageNames[s] << ' ' << t.wall[s] << ' ' << t.cpu[s]
                << ' ' << t.calls[s] << '\n';
        }
        os  << "total " << totalWall << ' ' << totalCpu << " 1\n";
        os  << "# mpiOf:<stage> wall_s cpu_s calls: stage mpi by the stage"
               " that made the blocking calls (their sum is mpi)\n";
        for (int s = 0; s < nStages; ++s)
        {
            if (t.mpiCalls[s] > 0)
            {
                os  << "mpiOf:" << stageNames[s] << ' ' << t.mpiWall[s] << ' '
                    << t.mpiCpu[s] << ' ' << t.mpiCalls[s] << '\n';
            }
        }
        if (!os)
        {
            WarningInFunction
                << "could not write " << file << endl;
        }
    }

    // The summary over ranks: max (the critical path of a stage) and mean
    List<scalarList> all(nProcs);
    scalarList& mine = all[me];
    mine.setSize(2*(nStages + 1));
    for (int s = 0; s < nStages; ++s)
    {
        mine[2*s] = t.wall[s];
        mine[2*s + 1] = t.cpu[s];
    }
    mine[2*nStages] = totalWall;
    mine[2*nStages + 1] = totalCpu;
    Pstream::gatherList(all);
    const label nCellsAll = returnReduce(mesh.nCells(), sumOp<label>());

    if (Pstream::master())
    {
        const auto stat = [&](const label k, const bool takeMax) -> scalar
        {
            scalar v = takeMax ? -GREAT : 0;
            for (const scalarList& L : all)
            {
                v = takeMax ? max(v, L[k]) : v + L[k]/nProcs;
            }
            return v;
        };
        const scalar cpuTotal = stat(2*nStages + 1, true);
        Info<< nl << "Stage times on " << nProcs << " rank(s), "
            << nCellsAll << " cells"
            << " (s; CPU max over ranks / mean, wall max; share of the"
            << " largest rank CPU total); per rank: " << dir << nl;
        for (int s = 0; s <= nStages; ++s)
        {
            const label k = 2*s;
            const scalar cMax = stat(k + 1, true);
            Info<< "    " << (s < nStages ? stageNames[s] : "total") << " cpu "
                << cMax << " / " << stat(k + 1, false) << " wall "
                << stat(k, true) << " share "
                << (cpuTotal > 0 ? 100*cMax/cpuTotal : 0) << " %" << nl;
        }
        Info<< endl;
    }
    t.running = false;
}


// ************************************************************************* //
