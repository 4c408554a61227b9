// slm-echo: the C++ end of the protocol round-trip test (ffi/tests/roundtrip.rs).
//
// Spawned by the test, it receives messages through slm::Channel, writes each one's fields,
// named as the C++ compiler lays them out, to the dump file (argv[1]), and sends the message
// back through the typed slm::Channel::send<kind>. It stops after echoing STOP. A message
// the channel refuses is answered with an ERROR that says why.

#include "slm_couple_mpi.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstring>

namespace
{

FILE* out = nullptr;

// Doubles as their bits, so the comparison with Rust is exact.
void put(const char* name, double v)
{
    uint64_t b;
    std::memcpy(&b, &v, sizeof(b));
    std::fprintf(out, " %s=%016" PRIx64, name, b);
}

void put(const char* name, int64_t v)
{
    std::fprintf(out, " %s=%" PRId64, name, v);
}

void put(const char* name, int32_t v)
{
    std::fprintf(out, " %s=%" PRId32, name, v);
}

void put(const char* name, const double (&v)[3])
{
    put(name, v[0]);
    put(name, v[1]);
    put(name, v[2]);
}

void fields(const slm_hello& r)
{
    put("version", r.version); put("role", r.role); put("nranks", r.nranks);
    put("time_step", r.time_step); put("start_time", r.start_time);
}

void fields(const slm_rank_info& r)
{
    put("rank", r.rank); put("pid", r.pid);
    std::fprintf(out, " host=%.*s", int(sizeof(r.host)), r.host);
}

void fields(const slm_particle& r)
{
    put("id", r.id); put("type", r.type); put("flags", r.flags); put("x", r.x);
    put("v", r.v); put("omega", r.omega); put("radius", r.radius);
    put("density", r.density);
}

void fields(const slm_particle_force& r)
{
    put("id", r.id); put("n_cells", r.n_cells); put("force", r.force);
    put("torque", r.torque); put("solid_volume", r.solid_volume);
    put("mean_temperature", r.mean_temperature);
    put("drag_coefficient", r.drag_coefficient); put("drag_velocity", r.drag_velocity);
    put("spin_drag_coefficient", r.spin_drag_coefficient); put("drag_spin", r.drag_spin);
}

void fields(const slm_melt_event& r)
{
    put("id", r.id); put("volume", r.volume); put("temperature", r.temperature);
    put("x", r.x);
}

void fields(const slm_step_report& r)
{
    put("wall_seconds", r.wall_seconds); put("cpu_seconds", r.cpu_seconds);
    put("coupling_seconds", r.coupling_seconds); put("sub_steps", r.sub_steps);
    put("n_particles", r.n_particles); put("n_cells_painted", r.n_cells_painted);
    put("laser_absorbed_w", r.laser_absorbed_w);
    put("laser_transmitted_w", r.laser_transmitted_w);
    put("ledger_error", r.ledger_error); put("losses_w", r.losses_w);
    put("max_metal_speed", r.max_metal_speed);
    put("peak_metal_temperature", r.peak_metal_temperature);
    put("nan_cells", r.nan_cells); put("cell_steps", r.cell_steps);
    put("sigma_floored", r.sigma_floored); put("marangoni_clipped", r.marangoni_clipped);
    put("temperature_clipped", r.temperature_clipped);
    put("delta_t_floor_steps", r.delta_t_floor_steps);
    put("watch_kind", r.watch_kind); put("watch_rank", r.watch_rank);
    put("watch_cell", r.watch_cell); put("watch_x", r.watch_x);
    put("watch_value", r.watch_value);
    put("max_particle_speed", r.max_particle_speed);
    put("max_contact_overlap", r.max_contact_overlap);
    put("max_displacement_cells", r.max_displacement_cells);
}

void line(const slm::Message& m)
{
    const slm::Stamp s = m.stamp();
    std::fprintf(out, "%s", m.name());
    put("step", int64_t(s.step)); put("nsteps", int64_t(s.nsteps));
    put("t0", s.t0); put("t1", s.t1); put("flags", int32_t(s.flags));
    put("count", int64_t(m.count()));
}

// Dump and echo one message of kind K, by its number of records.
template<int K, int Arity = slm::MessageRecord<K>::arity> struct Echo;

template<int K> struct Echo<K, SLM_RECORDS_NONE>
{
    static void run(const slm::Channel& ch, const slm::Message& m)
    {
        line(m);
        std::fprintf(out, "\n");
        ch.send<K>(m.stamp());
    }
};

template<int K> struct Echo<K, SLM_RECORDS_ONE>
{
    static void run(const slm::Channel& ch, const slm::Message& m)
    {
        const typename slm::MessageRecord<K>::type r = m.record<K>();
        line(m);
        std::fprintf(out, " |");
        fields(r);
        std::fprintf(out, "\n");
        ch.send<K>(m.stamp(), r);
    }
};

template<class R> void fieldsOf(const std::vector<R>& rs)
{
    for (const R& r : rs)
    {
        std::fprintf(out, " |");
        fields(r);
    }
}

void fieldsOf(const std::vector<char>& text)
{
    std::fprintf(out, " | text=%.*s", int(text.size()), text.data());
}

template<int K> struct Echo<K, SLM_RECORDS_MANY>
{
    static void run(const slm::Channel& ch, const slm::Message& m)
    {
        const std::vector<typename slm::MessageRecord<K>::type> rs = m.records<K>();
        line(m);
        fieldsOf(rs);
        std::fprintf(out, "\n");
        ch.send<K>(m.stamp(), rs);
    }
};

} // namespace


int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm parent;
    MPI_Comm_get_parent(&parent);
    if (parent == MPI_COMM_NULL || argc < 2 || !(out = std::fopen(argv[1], "w")))
    {
        std::fprintf(stderr, "slm-echo: spawn me with the dump file as argument\n");
        MPI_Finalize();
        return 2;
    }
    const slm::Channel ch(parent, 0);
    bool stop = false;
    while (!stop)
    {
        try
        {
            const slm::Message m = ch.recv();
            switch (m.kind())
            {
#define SLM_X_ECHO_(kind, name, record, records)                                 \
                case kind: Echo<kind>::run(ch, m); break;
                SLM_MESSAGES(SLM_X_ECHO_)
#undef SLM_X_ECHO_
                default: throw std::runtime_error("no echo for this kind");
            }
            std::fflush(out);
            stop = (m.kind() == SLM_MSG_STOP);
        }
        catch (const std::exception& e)
        {
            ch.sendError(std::string("slm-echo: ") + e.what());
        }
    }
    std::fclose(out);
    MPI_Comm_disconnect(&parent);
    MPI_Finalize();
    return 0;
}
