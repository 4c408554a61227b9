/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam
\*---------------------------------------------------------------------------*/

#include "couplingInterface.H"
#include "slm_couple_mpi.hpp"

#include "Pstream.H"
#include "OSspecific.H"
#include "stageTimers.H"

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sys/resource.h>
#include <unistd.h>

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

namespace
{

// Started by an MPI launcher (mpirun, or MPI_Comm_spawn by the driver)?
bool underMpiLauncher()
{
    const char* vars[] =
    {
        "OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", nullptr
    };
    for (const char** v = vars; *v; ++v)
    {
        if (std::getenv(*v))
        {
            return true;
        }
    }
    return false;
}

} // End anonymous namespace


double Foam::couplingInterface::wallNow()
{
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return double(ts.tv_sec) + 1e-9*double(ts.tv_nsec);
}


double Foam::couplingInterface::cpuNow()
{
    rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return double(ru.ru_utime.tv_sec) + 1e-6*double(ru.ru_utime.tv_usec);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

slm::Message Foam::couplingInterface::receive() const
{
    slm::Message m;
    if (rank_ == 0)
    {
        try
        {
            m = driver_.recv();
        }
        catch (const std::exception& e)
        {
            m = slm::Message::failure(e.what());
        }
    }
    slm::bcast(m, 0, world_);
    if (m.kind() == SLM_MSG_ERROR)
    {
        // The driver sends no ERROR: this is rank 0's failure to read
        FatalErrorInFunction
            << m.text().c_str() << exit(FatalError);
    }
    return m;
}


void Foam::couplingInterface::hello()
{
    slm_rank_info mine;
    std::memset(&mine, 0, sizeof(mine));
    mine.rank = rank_;
    mine.pid = int32_t(::getpid());
    ::gethostname(mine.host, sizeof(mine.host) - 1);

    std::vector<slm_rank_info> all(nRanks_);
    MPI_Gather
    (
        &mine, sizeof(mine), MPI_BYTE,
        all.data(), sizeof(mine), MPI_BYTE,
        0, world_
    );

    if (rank_ == 0)
    {
        slm_hello h;
        std::memset(&h, 0, sizeof(h));
        h.version = SLM_PROTOCOL_VERSION;
        h.role = SLM_ROLE_CFD;
        h.nranks = nRanks_;
        h.time_step = runTime_.deltaTValue();
        h.start_time = runTime_.value();
        driver_.send<SLM_MSG_HELLO>(slm::Stamp(), h);
        driver_.send<SLM_MSG_RANKS>(slm::Stamp(), all);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingInterface::couplingInterface(Time& runTime)
:
    runTime_(runTime),
    ownMpi_(false),
    active_(false),
    parent_(MPI_COMM_NULL),
    driver_(),
    world_(MPI_COMM_NULL),
    rank_(0),
    nRanks_(1),
    advance_(),
    particles_(),
    stepWallStart_(0),
    stepCpuStart_(0),
    couplingSeconds_(0),
    report_(),
    subSteps_(0)
{
    std::memset(&report_, 0, sizeof(report_));

    int initialised = 0;
    MPI_Initialized(&initialised);

    if (!initialised)
    {
        if (Pstream::parRun() || !underMpiLauncher())
        {
            // Plain serial run: no MPI, no driver
            Info<< "Coupling: stand-alone (not started by an MPI launcher)"
                << nl << endl;
            return;
        }

        // Serial OpenFOAM run under an MPI launcher, e.g. spawned by the
        // driver on one rank without -parallel: OpenFOAM does not start MPI
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SINGLE, &provided);
        ownMpi_ = true;
    }

    // Our own communicator inside the solver's world. In a serial OpenFOAM
    // run every process is a world of its own.
    MPI_Comm_dup(Pstream::parRun() ? MPI_COMM_WORLD : MPI_COMM_SELF, &world_);
    MPI_Comm_rank(world_, &rank_);
    MPI_Comm_size(world_, &nRanks_);

    MPI_Comm_get_parent(&parent_);
    active_ = (parent_ != MPI_COMM_NULL);

    if (!active_)
    {
        Info<< "Coupling: stand-alone (no MPI parent)" << nl << endl;
        return;
    }

    driver_ = slm::Channel(parent_, 0);

    // A scheduler's SIGTERM (or a terminal's SIGINT) reaches every process of the job: the
    // driver finishes the coupling step and sends STOP, so slmFoam must not die first
    std::signal(SIGTERM, SIG_IGN);
    std::signal(SIGINT, SIG_IGN);

    hello();

    Info<< "Coupling: spawned by the slm-couple driver, protocol version "
        << SLM_PROTOCOL_VERSION << ", " << nRanks_ << " rank(s)" << nl << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::couplingInterface::~couplingInterface()
{
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (finalised)
    {
        return;
    }

    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        return;
    }

    disconnect();

    if (world_ != MPI_COMM_NULL)
    {
        MPI_Comm_free(&world_);
    }

    // With -parallel OpenFOAM (UPstream::exit) finalises MPI
    if (ownMpi_)
    {
        MPI_Finalize();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::couplingInterface::receiveStep()
{
    if (!active_)
    {
        return false;
    }

    // the wait for the driver is the DEM's time (and the driver's), not slmFoam's
    slm::Message h = stageTimers::timed(stageTimers::driverWait, [&]{ return receive(); });

    // Between steps the driver may ask for a checkpoint: this time directory on every
    // rank, then DONE so that the driver copies it only once it is complete
    while (h.kind() == SLM_MSG_CHECKPOINT)
    {
        const double w0 = wallNow();
        Info<< "Coupling: CHECKPOINT at time " << runTime_.timeName() << nl << endl;
        {
            // every digit (17), so that a run continued from it starts from
            // the state it left, not from one rounded to writePrecision
            const unsigned int prec = IOstream::defaultPrecision(17);
            runTime_.writeNow();
            IOstream::defaultPrecision(prec);
        }
        if (onCheckpoint_)
        {
            onCheckpoint_();
        }
        MPI_Barrier(world_);
        if (rank_ == 0)
        {
            slm_step_report rep;
            std::memset(&rep, 0, sizeof(rep));
            rep.wall_seconds = wallNow() - w0;
            driver_.send<SLM_MSG_DONE>
            (
                slm::Stamp(h.stamp().step, runTime_.value(), runTime_.value()),
                rep
            );
        }
        h = stageTimers::timed(stageTimers::driverWait, [&]{ return receive(); });
    }

    const double t0 = wallNow();

    if (h.kind() == SLM_MSG_STOP)
    {
        Info<< "Coupling: STOP at time " << runTime_.timeName() << nl << endl;
        return false;
    }
    if (h.kind() != SLM_MSG_ADVANCE)
    {
        FatalErrorInFunction
            << "slm_couple protocol: expected ADVANCE, CHECKPOINT or STOP, got "
            << h.name() << " (kind " << h.kind() << ")" << exit(FatalError);
    }

    advance_ = h.stamp();
    stepWallStart_ = t0;
    stepCpuStart_ = cpuNow();
    couplingSeconds_ = 0;
    subSteps_ = 0;

    // PARTICLES follows every ADVANCE (possibly with count 0)
    const slm::Message ph =
        stageTimers::timed(stageTimers::exchange, [&]{ return receive(); });
    if (ph.kind() != SLM_MSG_PARTICLES)
    {
        FatalErrorInFunction
            << "slm_couple protocol: expected PARTICLES after ADVANCE, got "
            << ph.name() << " (kind " << ph.kind() << ")" << exit(FatalError);
    }
    particles_ = ph.records<SLM_MSG_PARTICLES>();

    const scalar t = runTime_.value();
    const scalar tol = 1e-6*runTime_.deltaTValue();

    if (mag(advance_.t0 - t) > tol)
    {
        WarningInFunction
            << "Coupling step " << advance_.step << " starts at t0 = "
            << advance_.t0 << " but the flow is at t = " << t << nl << endl;
    }
    if (advance_.t1 > runTime_.endTime().value())
    {
        // The driver owns the end of the run
        runTime_.setEndTime(advance_.t1);
    }

    Info<< "Coupling: step " << advance_.step << " t0 = " << advance_.t0
        << " t1 = " << advance_.t1 << " particles = " << particles_.size()
        << nl << endl;

    couplingSeconds_ += wallNow() - t0;

    return true;
}


bool Foam::couplingInterface::stepRunning() const
{
    return
        runTime_.value()
      < advance_.t1 - 1e-6*min(runTime_.deltaTValue(), advance_.t1 - advance_.t0);
}


void Foam::couplingInterface::adjustDeltaT() const
{
    const scalar remaining = advance_.t1 - runTime_.value();
    const scalar dt = runTime_.deltaTValue();

    if (remaining <= 0)
    {
        return;
    }

    scalar newDt = remaining;
    if (dt < remaining*(1 - 1e-9))
    {
        const scalar n = std::ceil(remaining/dt*(1 - 1e-9));
        newDt = (n > 1 ? remaining/n : remaining);
    }

    if (newDt != dt)
    {
        runTime_.setDeltaT(newDt, false);
        Info<< "deltaT = " << runTime_.deltaTValue()
            << " (coupling step ends at " << advance_.t1 << ")" << endl;
    }
}


void Foam::couplingInterface::sendResults
(
    const std::vector<slm_particle_force>& forces,
    label nCellsPainted,
    const std::vector<slm_melt_event>& melts
)
{
    if (!active_ || rank_ != 0)
    {
        return;
    }

    const double t0 = wallNow();
    const label step = advance_.step;

    slm::Stamp st(step, advance_.t0, runTime_.value());
    driver_.send<SLM_MSG_FORCES>(st, forces);
    driver_.send<SLM_MSG_MELT>(st, melts);

    slm_step_report rep = report_;
    const double now = wallNow();
    rep.wall_seconds = now - stepWallStart_;
    rep.cpu_seconds = cpuNow() - stepCpuStart_;
    rep.coupling_seconds = couplingSeconds_ + (now - t0);
    rep.sub_steps = subSteps_;
    rep.n_particles = long(particles_.size() - melts.size());
    rep.n_cells_painted = nCellsPainted;
    driver_.send<SLM_MSG_DONE>(st, rep);
}


void Foam::couplingInterface::sendError(const std::string& text) const
{
    if (active_ && parent_ != MPI_COMM_NULL)
    {
        driver_.sendError(text);
    }
}


void Foam::couplingInterface::disconnect()
{
    if (parent_ != MPI_COMM_NULL)
    {
        MPI_Comm_disconnect(&parent_);
        parent_ = MPI_COMM_NULL;
    }
}


// ************************************************************************* //
