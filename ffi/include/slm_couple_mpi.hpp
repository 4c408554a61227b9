// slm_couple_mpi.hpp -- slm::Channel: typed slm_couple.h messages from C++, sent and
// received without spinning a core while waiting. Only this file and the Rust Channel
// (ffi/src/channel.rs) read or write the wire layout.
//
// Open MPI's blocking receive busy-polls. On a 2-core machine the program that waits
// (the DEM while the CFD works, and vice versa) would take the core the other needs, so
// every wait here polls with MPI_Iprobe / MPI_Test and sleeps between polls, backing off
// from 20 us to 0.5 ms (a wake-up every 0.5 ms costs well under 1 % of a core). The latency this adds is far below one CFD or DEM step.
#ifndef SLM_COUPLE_MPI_HPP
#define SLM_COUPLE_MPI_HPP

#include <mpi.h>
#include <time.h>
#include <cstring>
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

// ---------------------------------------------------------------- typed messages

// The payload record type and SLM_RECORDS_* of each kind, from the table SLM_MESSAGES.
template<int Kind> struct MessageRecord;

#define SLM_X_TRAIT_(kind, name, record, records)                                  \
    template<> struct MessageRecord<kind>                                        \
    {                                                                             \
        typedef record type;                                                      \
        static const int arity = SLM_RECORDS_##records;                            \
    };
SLM_MESSAGES(SLM_X_TRAIT_)
#undef SLM_X_TRAIT_

// The header fields a sender chooses (kind and count are the channel's business).
struct Stamp
{
    long step;   // coupling step index, -1 outside the steps
    long nsteps; // ADVANCE / PARTICLES of the DEM: DEM steps; 0 otherwise
    double t0;   // start time of the step, s
    double t1;   // end time of the step, s
    int flags;   // reserved, 0

    explicit Stamp(long step_ = -1, double t0_ = 0, double t1_ = 0)
    :
        step(step_), nsteps(0), t0(t0_), t1(t1_), flags(0)
    {}
};

class Message;
inline void bcast(Message& msg, int root, MPI_Comm world);

// A received message: its kind, its stamp and its payload, read as the kind's records.
class Message
{
    slm_msg_header header_;
    std::vector<char> bytes_;

    friend class Channel;
    friend void bcast(Message&, int, MPI_Comm);

    template<int K>
    void insistOn(int arity) const
    {
        if (header_.kind != K)
        {
            throw std::runtime_error
            (
                std::string("slm_couple protocol: expected ") + slm_msg_name(K)
              + ", got " + name() + " (kind " + std::to_string(header_.kind) + ")"
            );
        }
        if (MessageRecord<K>::arity != arity)
        {
            throw std::logic_error("slm_couple: wrong accessor for this kind");
        }
    }

public:

    Message()
    {
        std::memset(&header_, 0, sizeof(header_));
    }

    // An ERROR made here (not received), so that a rank that failed to receive can hand
    // its failure to the other ranks with bcast, and all of them stop alike.
    static Message failure(const std::string& text)
    {
        Message m;
        m.header_.kind = SLM_MSG_ERROR;
        m.header_.step = -1;
        m.header_.count = long(text.size());
        m.bytes_.assign(text.begin(), text.end());
        return m;
    }

    int kind() const { return header_.kind; }
    const char* name() const { return slm_msg_name(header_.kind); }
    long count() const { return long(header_.count); }

    Stamp stamp() const
    {
        Stamp s(long(header_.step), header_.t0, header_.t1);
        s.nsteps = long(header_.nsteps);
        s.flags = header_.flags;
        return s;
    }

    // The records of a MANY kind; throws unless this message is of kind K.
    template<int K>
    std::vector<typename MessageRecord<K>::type> records() const
    {
        typedef typename MessageRecord<K>::type R;
        static_assert(MessageRecord<K>::arity == SLM_RECORDS_MANY, "not a MANY kind");
        insistOn<K>(SLM_RECORDS_MANY);
        std::vector<R> out(bytes_.size()/sizeof(R));
        if (!out.empty())
        {
            std::memcpy(out.data(), bytes_.data(), out.size()*sizeof(R));
        }
        return out;
    }

    // The record of a ONE kind; throws unless this message is of kind K.
    template<int K>
    typename MessageRecord<K>::type record() const
    {
        typedef typename MessageRecord<K>::type R;
        static_assert(MessageRecord<K>::arity == SLM_RECORDS_ONE, "not a ONE kind");
        insistOn<K>(SLM_RECORDS_ONE);
        R r;
        std::memcpy(&r, bytes_.data(), sizeof(R));
        return r;
    }

    // The text of an ERROR.
    std::string text() const
    {
        return std::string(bytes_.begin(), bytes_.end());
    }
};

// Typed messages to and from one rank (peer) of an intercommunicator. Every wait sleeps
// (see above); a received payload must have the size the table gives its kind.
class Channel
{
    MPI_Comm comm_;
    int peer_;

    void sendRaw(int kind, const Stamp& s, const void* data, long count) const
    {
        slm_msg_header h;
        std::memset(&h, 0, sizeof(h));
        h.kind = kind;
        h.flags = s.flags;
        h.step = s.step;
        h.count = count;
        h.nsteps = s.nsteps;
        h.t0 = s.t0;
        h.t1 = s.t1;
        MPI_Send(&h, sizeof(h), MPI_BYTE, peer_, SLM_TAG_HEADER, comm_);
        const long bytes = count*long(slm_msg_record_size(kind));
        if (bytes > 2147483647L)
        {
            throw std::runtime_error("slm_couple message larger than 2 GiB");
        }
        if (bytes > 0)
        {
            MPI_Send
            (
                const_cast<void*>(data), int(bytes), MPI_BYTE, peer_,
                SLM_TAG_PAYLOAD, comm_
            );
        }
    }

public:

    explicit Channel(MPI_Comm comm = MPI_COMM_NULL, int peer = 0)
    :
        comm_(comm), peer_(peer)
    {}

    MPI_Comm comm() const { return comm_; }
    int peer() const { return peer_; }

    // A kind without payload (ADVANCE, STOP).
    template<int K>
    void send(const Stamp& s) const
    {
        static_assert(MessageRecord<K>::arity == SLM_RECORDS_NONE, "kind has a payload");
        sendRaw(K, s, nullptr, 0);
    }

    // A kind with exactly one record (HELLO, DONE).
    template<int K>
    void send(const Stamp& s, const typename MessageRecord<K>::type& one) const
    {
        static_assert(MessageRecord<K>::arity == SLM_RECORDS_ONE, "kind is not ONE");
        sendRaw(K, s, &one, 1);
    }

    // A kind with any number of records (PARTICLES, FORCES, MELT, RANKS, ERROR).
    template<int K>
    void send
    (
        const Stamp& s, const std::vector<typename MessageRecord<K>::type>& many
    ) const
    {
        static_assert(MessageRecord<K>::arity == SLM_RECORDS_MANY, "kind is not MANY");
        sendRaw(K, s, many.empty() ? nullptr : many.data(), long(many.size()));
    }

    // An ERROR with text, so the driver can print it before the solver exits.
    void sendError(const std::string& text) const
    {
        sendRaw(SLM_MSG_ERROR, Stamp(), text.data(), long(text.size()));
    }

    // The next message from the peer (no spinning). A kind not in the table, or a payload
    // whose size is not count records of the kind's type, throws: the two programs were
    // built from different versions of slm_couple.h.
    Message recv() const
    {
        Message m;
        MPI_Status st;
        probeNoSpin(peer_, SLM_TAG_HEADER, comm_, &st);
        MPI_Recv
        (
            &m.header_, sizeof(m.header_), MPI_BYTE, peer_, SLM_TAG_HEADER, comm_,
            MPI_STATUS_IGNORE
        );
        const slm_msg_header& h = m.header_;
        const int arity = slm_msg_arity(h.kind);
        const long expected = long(h.count)*long(slm_msg_record_size(h.kind));
        std::string wrong;
        if (arity < 0)
        {
            wrong = "unknown message kind " + std::to_string(h.kind);
        }
        else if
        (
            h.count < 0
         || (arity == SLM_RECORDS_NONE && h.count != 0)
         || (arity == SLM_RECORDS_ONE && h.count != 1)
        )
        {
            wrong = std::string(m.name()) + " with " + std::to_string(h.count) + " records";
        }
        if (arity > 0 && h.count > 0)
        {
            probeNoSpin(peer_, SLM_TAG_PAYLOAD, comm_, &st);
            int n = 0;
            MPI_Get_count(&st, MPI_BYTE, &n);
            m.bytes_.resize(size_t(n));
            MPI_Recv
            (
                m.bytes_.data(), n, MPI_BYTE, peer_, SLM_TAG_PAYLOAD, comm_,
                MPI_STATUS_IGNORE
            );
            if (wrong.empty() && long(n) != expected)
            {
                wrong =
                    std::string(m.name()) + " payload of " + std::to_string(n)
                  + " bytes for " + std::to_string(h.count) + " records of "
                  + std::to_string(slm_msg_record_size(h.kind)) + " bytes";
            }
        }
        if (!wrong.empty())
        {
            throw std::runtime_error
            (
                "slm_couple protocol: " + wrong
              + " (were both programs built from the same slm_couple.h?)"
            );
        }
        return m;
    }
};

// Broadcast a message that root holds (received there) to every rank of world, without
// spinning: the other ranks get the same header and payload.
inline void bcast(Message& m, int root, MPI_Comm world)
{
    int n = 0;
    MPI_Comm_size(world, &n);
    if (n < 2)
    {
        return;
    }
    bcastNoSpin(&m.header_, sizeof(m.header_), root, world);
    long bytes = long(m.bytes_.size());
    bcastNoSpin(&bytes, sizeof(bytes), root, world);
    m.bytes_.resize(size_t(bytes));
    if (bytes > 0)
    {
        bcastNoSpin(m.bytes_.data(), bytes, root, world);
    }
}

} // namespace slm

#endif // SLM_COUPLE_MPI_HPP
