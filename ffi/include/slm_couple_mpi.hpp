// slm_couple_mpi.hpp -- sending and receiving slm_couple.h messages from C++ without
// spinning a core while waiting.
//
// Open MPI's blocking receive busy-polls. On a 2-core machine the program that waits
// (the DEM while the CFD works, and vice versa) would take the core the other needs, so
// every wait here polls with MPI_Iprobe / MPI_Test and sleeps between polls, backing off
// from 20 us to 0.5 ms (a wake-up every 0.5 ms costs well under 1 % of a core). The latency this adds is far below one CFD or DEM step.
#ifndef SLM_COUPLE_MPI_HPP
#define SLM_COUPLE_MPI_HPP

#include <mpi.h>
#include <time.h>
#include <stdexcept>
#include <string>
#include <vector>

#include "slm_couple.h"

namespace slm
{

inline void napFor(long ns)
{
    timespec ts;
    ts.tv_sec = ns / 1000000000L;
    ts.tv_nsec = ns % 1000000000L;
    nanosleep(&ts, nullptr);
}

// Wait for a request to complete, sleeping between tests.
inline void waitNoSpin(MPI_Request* req, MPI_Status* status = MPI_STATUS_IGNORE)
{
    long ns = 20000;
    int done = 0;
    MPI_Test(req, &done, status);
    while (!done)
    {
        napFor(ns);
        if (ns < 500000L) ns = ns * 3 / 2;
        MPI_Test(req, &done, status);
    }
}

// Wait until a message with tag from src is there (MPI_Iprobe + sleep).
inline void probeNoSpin(int src, int tag, MPI_Comm comm, MPI_Status* status)
{
    long ns = 20000;
    int flag = 0;
    MPI_Iprobe(src, tag, comm, &flag, status);
    while (!flag)
    {
        napFor(ns);
        if (ns < 500000L) ns = ns * 3 / 2;
        MPI_Iprobe(src, tag, comm, &flag, status);
    }
}

// Broadcast inside a solver's own world without the non-root ranks spinning.
inline void bcastNoSpin(void* buf, long bytes, int root, MPI_Comm comm)
{
    MPI_Request req;
    MPI_Ibcast(buf, static_cast<int>(bytes), MPI_BYTE, root, comm, &req);
    waitNoSpin(&req);
}

// Barrier inside a solver's own world without spinning.
inline void barrierNoSpin(MPI_Comm comm)
{
    MPI_Request req;
    MPI_Ibarrier(comm, &req);
    waitNoSpin(&req);
}

// Send one message (header + optional payload) to rank dest of comm.
inline void sendMsg
(
    MPI_Comm comm, int dest, slm_msg_header hdr, const void* payload, long recordBytes
)
{
    MPI_Send(&hdr, sizeof(hdr), MPI_BYTE, dest, SLM_TAG_HEADER, comm);
    if (hdr.count > 0)
    {
        const long bytes = hdr.count * recordBytes;
        if (bytes > 2147483647L)
        {
            throw std::runtime_error("slm_couple message larger than 2 GiB");
        }
        MPI_Send
        (
            const_cast<void*>(payload), static_cast<int>(bytes), MPI_BYTE,
            dest, SLM_TAG_PAYLOAD, comm
        );
    }
}

// Receive a header from rank src of comm (no spinning).
inline slm_msg_header recvHeader(MPI_Comm comm, int src)
{
    slm_msg_header hdr;
    MPI_Status st;
    probeNoSpin(src, SLM_TAG_HEADER, comm, &st);
    MPI_Recv(&hdr, sizeof(hdr), MPI_BYTE, src, SLM_TAG_HEADER, comm, MPI_STATUS_IGNORE);
    return hdr;
}

// Receive the payload that belongs to hdr into a vector of records.
template<class Record>
inline std::vector<Record> recvPayload(MPI_Comm comm, int src, const slm_msg_header& hdr)
{
    std::vector<Record> out(static_cast<size_t>(hdr.count > 0 ? hdr.count : 0));
    if (hdr.count > 0)
    {
        MPI_Status st;
        probeNoSpin(src, SLM_TAG_PAYLOAD, comm, &st);
        MPI_Recv
        (
            out.data(), static_cast<int>(hdr.count * sizeof(Record)), MPI_BYTE,
            src, SLM_TAG_PAYLOAD, comm, MPI_STATUS_IGNORE
        );
    }
    return out;
}

// Receive a header and insist on its kind; an ERROR or unexpected kind throws.
inline slm_msg_header expectHeader(MPI_Comm comm, int src, int kind)
{
    slm_msg_header hdr = recvHeader(comm, src);
    if (hdr.kind != kind)
    {
        throw std::runtime_error
        (
            "slm_couple protocol: expected message kind " + std::to_string(kind)
          + ", got " + std::to_string(hdr.kind)
        );
    }
    return hdr;
}

inline slm_msg_header makeHeader(int kind, long step, long count)
{
    slm_msg_header h;
    h.kind = kind;
    h.flags = 0;
    h.step = step;
    h.count = count;
    h.nsteps = 0;
    h.t0 = 0;
    h.t1 = 0;
    return h;
}

// Send an ERROR with text, so the driver can print it before the solver exits.
inline void sendError(MPI_Comm comm, int dest, const std::string& text)
{
    slm_msg_header h = makeHeader(SLM_MSG_ERROR, -1, static_cast<long>(text.size()));
    sendMsg(comm, dest, h, text.data(), 1);
}

} // namespace slm

#endif // SLM_COUPLE_MPI_HPP
