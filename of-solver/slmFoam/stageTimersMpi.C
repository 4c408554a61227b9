/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Description
    The time slmFoam spends inside blocking MPI calls, as the stage "mpi" of
    stageTimers (out of the stage that made the call): communication and the
    wait for slower ranks. Open MPI waits by polling, so a waiting rank burns
    CPU; without this the CPU time of a stage on a loaded machine is mostly
    another rank's absence (docs/scaling.md).

    Defined in the executable, these MPI_ functions come first in the
    dynamic symbol lookup, so that OpenFOAM's Pstream calls them; each one
    calls the MPI profiling interface (PMPI_, part of every MPI) and adds
    two clock reads while the timers run. Non-blocking calls (Isend, Irecv)
    are not wrapped: their wait is in MPI_Wait/MPI_Waitall.

\*---------------------------------------------------------------------------*/

#include <mpi.h>
#include "stageTimers.H"

namespace
{

// Charges a blocking call to "mpi", except inside driverWait (the wait for
// the driver stays the DEM's time) or before the timers start; leaving the
// scope books the call to the stage that made it too (stageTimers::pop)
struct mpiScope
{
    bool on;
    mpiScope()
    :
        on
        (
            Foam::stageTimers::running()
         && Foam::stageTimers::current() != Foam::stageTimers::driverWait
         && Foam::stageTimers::current() != Foam::stageTimers::mpi
        )
    {
        if (on)
        {
            Foam::stageTimers::push(Foam::stageTimers::mpi);
        }
    }
    ~mpiScope()
    {
        if (on)
        {
            Foam::stageTimers::pop();
        }
    }
};

} // End anonymous namespace


extern "C"
{

int MPI_Allreduce
(
    const void* s, void* r, int n, MPI_Datatype t, MPI_Op op, MPI_Comm c
)
{
    const mpiScope m;
    return PMPI_Allreduce(s, r, n, t, op, c);
}

int MPI_Recv
(
    void* b, int n, MPI_Datatype t, int src, int tag, MPI_Comm c, MPI_Status* st
)
{
    const mpiScope m;
    return PMPI_Recv(b, n, t, src, tag, c, st);
}

int MPI_Probe(int src, int tag, MPI_Comm c, MPI_Status* st)
{
    const mpiScope m;
    return PMPI_Probe(src, tag, c, st);
}

int MPI_Send(const void* b, int n, MPI_Datatype t, int dst, int tag, MPI_Comm c)
{
    const mpiScope m;
    return PMPI_Send(b, n, t, dst, tag, c);
}

int MPI_Bsend(const void* b, int n, MPI_Datatype t, int dst, int tag, MPI_Comm c)
{
    const mpiScope m;
    return PMPI_Bsend(b, n, t, dst, tag, c);
}

int MPI_Wait(MPI_Request* r, MPI_Status* st)
{
    const mpiScope m;
    return PMPI_Wait(r, st);
}

int MPI_Waitall(int n, MPI_Request r[], MPI_Status st[])
{
    const mpiScope m;
    return PMPI_Waitall(n, r, st);
}

int MPI_Bcast(void* b, int n, MPI_Datatype t, int root, MPI_Comm c)
{
    const mpiScope m;
    return PMPI_Bcast(b, n, t, root, c);
}

int MPI_Barrier(MPI_Comm c)
{
    const mpiScope m;
    return PMPI_Barrier(c);
}

int MPI_Alltoall
(
    const void* s, int sn, MPI_Datatype st, void* r, int rn, MPI_Datatype rt,
    MPI_Comm c
)
{
    const mpiScope m;
    return PMPI_Alltoall(s, sn, st, r, rn, rt, c);
}

int MPI_Gatherv
(
    const void* s, int sn, MPI_Datatype st, void* r, const int rn[],
    const int d[], MPI_Datatype rt, int root, MPI_Comm c
)
{
    const mpiScope m;
    return PMPI_Gatherv(s, sn, st, r, rn, d, rt, root, c);
}

int MPI_Scatterv
(
    const void* s, const int sn[], const int d[], MPI_Datatype st, void* r,
    int rn, MPI_Datatype rt, int root, MPI_Comm c
)
{
    const mpiScope m;
    return PMPI_Scatterv(s, sn, d, st, r, rn, rt, root, c);
}

} // extern "C"


// ************************************************************************* //
