// liggghts_shim.cpp -- C ABI over libliggghts (LIGGGHTS 3.8) for slm-dem. See liggghts_shim.h.
//
// How LIGGGHTS errors are caught
// ------------------------------
// LIGGGHTS reports a fatal error with Error::all (collective: prints "ERROR: ...", closes the
// log, MPI_Finalize(), exit(1)) or Error::one (one rank: prints, MPI_Abort()). Neither is a
// hook, and neither is virtual. This file defines MPI_Finalize and MPI_Abort (the MPI
// profiling interface: the real work is PMPI_*); the executable exports them, so libliggghts
// binds to them. While a shim call is inside LIGGGHTS they throw a C++ exception instead,
// which unwinds through LIGGGHTS back to the shim call, and the call returns an error code
// with LIGGGHTS's message. Outside LIGGGHTS they are the plain MPI calls.
//
// The message itself: LIGGGHTS's `screen` is replaced by a FILE* (fopencookie) that keeps
// the last 64 KiB in memory (and, stand-alone, echoes rank 0's output to stdout); the input
// script is read through a counting FILE*, so the error names the script line.

#include <mpi.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "lammps.h"
#include "input.h"
#include "atom.h"
#include "update.h"
#include "modify.h"
#include "fix.h"
#include "output.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "pair.h"
#include "neigh_list.h"
#include "fix_wall_gran.h"
#include "primitive_wall.h"
#include "group.h"
#include "memory.h"

#include "liggghts_shim.h"

using namespace LAMMPS_NS;

namespace
{

// ------------------------------------------------------------------ error interception

struct LigAllError {};   // Error::all (reached MPI_Finalize)
struct LigOneError {};   // Error::one (reached MPI_Abort)

thread_local int g_inside = 0;  // > 0 while a shim call runs LIGGGHTS code
std::string g_error;             // last error text of this rank

struct Inside
{
    Inside() { ++g_inside; }
    ~Inside() { --g_inside; }
};

// ------------------------------------------------------------------ screen capture

struct Capture
{
    std::string tail;
    bool toStdout = false;
    static const size_t keep = 65536;
};

ssize_t captureWrite(void *c, const char *buf, size_t n)
{
    Capture *cap = static_cast<Capture *>(c);
    cap->tail.append(buf, n);
    if (cap->tail.size() > 2 * Capture::keep)
    {
        cap->tail.erase(0, cap->tail.size() - Capture::keep);
    }
    if (cap->toStdout)
    {
        fwrite(buf, 1, n, stdout);
        fflush(stdout);
    }
    return static_cast<ssize_t>(n);
}

int captureClose(void *) { return 0; }  // the Capture belongs to the handle

// ------------------------------------------------------------------ counting script reader

struct ScriptReader
{
    FILE *fp = nullptr;
    long newlines = 0;  // newlines handed to LIGGGHTS so far
};

ssize_t scriptRead(void *c, char *buf, size_t n)
{
    ScriptReader *r = static_cast<ScriptReader *>(c);
    size_t got = fread(buf, 1, n, r->fp);
    for (size_t i = 0; i < got; ++i)
    {
        if (buf[i] == '\n') ++r->newlines;
    }
    return static_cast<ssize_t>(got);
}

// `jump SELF label` rewinds the input file (LIGGGHTS's loops: label / next / jump SELF).
// Seek the underlying file and recount the newlines before the new position, so error
// messages keep naming the right line.
int scriptSeek(void *c, off64_t *off, int whence)
{
    ScriptReader *r = static_cast<ScriptReader *>(c);
    if (!r->fp || fseeko(r->fp, *off, whence) != 0) return -1;
    off64_t pos = ftello(r->fp);
    if (pos < 0) return -1;
    rewind(r->fp);
    r->newlines = 0;
    for (off64_t i = 0; i < pos; ++i)
    {
        int ch = fgetc(r->fp);
        if (ch == EOF) break;
        if (ch == '\n') ++r->newlines;
    }
    *off = pos;
    return 0;
}

int scriptClose(void *c)
{
    ScriptReader *r = static_cast<ScriptReader *>(c);
    if (r->fp) fclose(r->fp);
    r->fp = nullptr;
    return 0;
}

// Read access to Input's protected members (current line, open-file stack).
struct InputPeek : public Input
{
    static char *&lineOf(Input *in) { return static_cast<InputPeek *>(in)->line; }
    static int &nfileOf(Input *in) { return static_cast<InputPeek *>(in)->nfile; }
    static FILE **&infilesOf(Input *in) { return static_cast<InputPeek *>(in)->infiles; }
};

} // namespace

// ------------------------------------------------------------------ MPI interposers

extern "C" int MPI_Finalize(void)
{
    if (g_inside > 0) throw LigAllError();
    return PMPI_Finalize();
}

extern "C" int MPI_Abort(MPI_Comm comm, int code)
{
    if (g_inside > 0) throw LigOneError();
    return PMPI_Abort(comm, code);
}

// ------------------------------------------------------------------ the handle

namespace
{

// ------------------------------------------------------------------ implicit drag
//
// The CFD sends each particle's viscous load linearised, c (u_f - v) and c_w (w_f - w)
// (slm_couple.h, slm_particle_force). The constant rest goes into couple/cfd/force's
// dragforce/hdtorque as before; the drag part is applied here after every DEM step's
// velocity update (end_of_step) as the exact solution of m dv/dt = c (u_f - v) over the
// step, v <- u_f + (v - u_f) exp(-c dt/m) (spin: I = 0.4 m r^2, that of fix nve/sphere).
// Split from the Verlet step this way it is stable and free of oscillation for any
// c dt/m, and for c dt/m << 1 it is the explicit v += dt/m c (u_f - v).
// c, u_f, c_w, w_f live in property/atom fixes (they move with the atoms between ranks
// and go into restart files).

const char *const kDragCoeff = "slmDragCoeff";
const char *const kDragVel = "slmDragVel";
const char *const kSpinCoeff = "slmSpinCoeff";
const char *const kDragSpin = "slmDragSpin";

class FixSlmImplicitDrag : public Fix
{
public:
    FixSlmImplicitDrag(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {}

    int setmask() override { return FixConst::END_OF_STEP; }

    // Only particles that a time integrator moves (a held particle stays held)
    void init() override
    {
        integrated_ = 0;
        for (int f = 0; f < modify->nfix; ++f)
        {
            if (modify->fix[f] != this && modify->fix[f]->time_integrate)
                integrated_ |= modify->fix[f]->groupbit;
        }
    }

    void end_of_step() override
    {
        Fix *fc = property(kDragCoeff), *fu = property(kDragVel);
        Fix *fw = property(kSpinCoeff), *fo = property(kDragSpin);
        if (!fc || !fu || !fw || !fo) return;
        const double *c = fc->vector_atom, *cw = fw->vector_atom;
        double **uf = fu->array_atom, **wf = fo->array_atom;
        double **v = atom->v, **omega = atom->omega;
        const double *rmass = atom->rmass, *radius = atom->radius;
        const int *mask = atom->mask;
        const double dt = update->dt;
        for (int i = 0; i < atom->nlocal; ++i)
        {
            if (!(mask[i] & groupbit) || !(mask[i] & integrated_) || rmass[i] <= 0.0) continue;
            if (c[i] > 0.0)
            {
                const double decay = std::exp(-c[i] * dt / rmass[i]);
                for (int k = 0; k < 3; ++k) v[i][k] = uf[i][k] + (v[i][k] - uf[i][k]) * decay;
            }
            if (cw[i] > 0.0 && omega)
            {
                const double inertia = 0.4 * rmass[i] * radius[i] * radius[i];
                const double decay = std::exp(-cw[i] * dt / inertia);
                for (int k = 0; k < 3; ++k)
                    omega[i][k] = wf[i][k] + (omega[i][k] - wf[i][k]) * decay;
            }
        }
    }

private:
    int integrated_ = 0;

    Fix *property(const char *id)
    {
        const int i = modify->find_fix(id);
        return i >= 0 ? modify->fix[i] : nullptr;
    }
};

// ------------------------------------------------------------------ contact overlap
//
// The largest overlap of this rank's contacts at the current positions, over the smaller
// radius (the particle's at a wall): pairs from the pair style's neighbour list (every pair
// within cutoff + skin, ghosts included, so every touching pair), primitive walls (fix
// wall/gran ... primitive) by the particle's gap; mesh walls are not measured
// (docs/run-control.md). 0 without contact.
double localMaxOverlap(LAMMPS *lmp)
{
    Atom *atom = lmp->atom;
    double worst = 0.0;
    if (!atom->radius_flag || atom->natoms <= 0) return worst;
    double **x = atom->x;
    double *r = atom->radius;
    Pair *pair = lmp->force ? lmp->force->pair : nullptr;
    NeighList *list = pair ? pair->list : nullptr;
    if (list && list->ilist && list->numneigh && list->firstneigh)
    {
        for (int ii = 0; ii < list->inum; ++ii)
        {
            const int i = list->ilist[ii];
            const int *jl = list->firstneigh[i];
            for (int jj = 0; jj < list->numneigh[i]; ++jj)
            {
                const int j = jl[jj] & NEIGHMASK;
                const double dx = x[i][0] - x[j][0];
                const double dy = x[i][1] - x[j][1];
                const double dz = x[i][2] - x[j][2];
                const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
                const double overlap = r[i] + r[j] - d;
                if (overlap > 0.0) worst = std::max(worst, overlap / std::min(r[i], r[j]));
            }
        }
    }
    Modify *modify = lmp->modify;
    for (int f = 0; f < modify->nfix; ++f)
    {
        Fix *fix = modify->fix[f];
        if (!fix->style || std::strncmp(fix->style, "wall/gran", 9) != 0) continue;
        FixWallGran *wall = dynamic_cast<FixWallGran *>(fix);
        PrimitiveWall *pw = wall ? wall->primitiveWall() : nullptr;  // null for a mesh wall
        if (!pw) continue;
        for (int i = 0; i < atom->nlocal; ++i)
        {
            double delta[3];
            const double gap = pw->resolveContact(x[i], r[i], delta);
            if (gap < 0.0) worst = std::max(worst, -gap / r[i]);
        }
    }
    return worst;
}

// The largest overlap over every DEM step since the last report: an impact lasts
// 30-100 ns, a few hundred DEM steps at most, so a sample at the exchange (every 100-10,000
// steps) misses most of them (issue 10 item 5). end_of_step sees the positions the step's
// forces were computed at, with their neighbour list. Rank-local; slm_lig_max_overlap
// reduces and resets it.
class FixSlmOverlapWatch : public Fix
{
public:
    FixSlmOverlapWatch(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {}
    int setmask() override { return FixConst::END_OF_STEP; }
    void end_of_step() override { worst = std::max(worst, localMaxOverlap(lmp)); }
    double worst = 0.0;
};

// Put a fix into Modify's list as add_fix would (LIGGGHTS 3.8 has no public way to register
// a fix style); the next full run's Modify::init() builds the per-stage lists with it.
void appendFix(LAMMPS *lmp, Fix *fix)
{
    Modify *modify = lmp->modify;
    if (modify->nfix == modify->maxfix)
    {
        modify->maxfix += 4;
        modify->fix = static_cast<Fix **>(
            lmp->memory->srealloc(modify->fix, modify->maxfix * sizeof(Fix *), "modify:fix"));
        lmp->memory->grow(modify->fmask, modify->maxfix, "modify:fmask");
    }
    modify->fix[modify->nfix] = fix;
    modify->fmask[modify->nfix] = fix->setmask();
    ++modify->nfix;
}

} // namespace

struct slm_lig
{
    LAMMPS *lmp = nullptr;
    MPI_Comm comm = MPI_COMM_NULL;
    int me = 0;
    int nprocs = 1;
    Capture capture;
    FILE *screen = nullptr;
    ScriptReader script;
    std::string scriptPath;
    bool inScript = false;
    bool needSetup = true;  // next run must be a full `run N` (first run, after deletion)
    bool dead = false;      // LIGGGHTS hit Error::all / one
    bool scriptHasRestart = false;  // the script has a `restart` command (Output's flag is private)
    std::string restartFrom;        // read_restart reads this file instead (slm_lig_restart_from)
    std::string scriptText;         // the script with that substitution (read through fmemopen)
    bool dragInstalled = false;     // the implicit-drag fix and its per-atom properties exist
    FixSlmOverlapWatch *overlapWatch = nullptr;  // installed before the first run
};

namespace
{

// The ERROR lines LIGGGHTS printed last (from the captured screen output).
std::string lastErrorLines(const std::string &tail)
{
    size_t pos = tail.rfind("ERROR");
    if (pos == std::string::npos) return std::string();
    size_t start = tail.rfind('\n', pos);
    start = (start == std::string::npos) ? 0 : start + 1;
    std::string s = tail.substr(start);
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

void describeLigError(slm_lig *h, const char *what, bool one)
{
    std::string msg = lastErrorLines(h->capture.tail);
    if (msg.empty())
    {
        msg = one ? "LIGGGHTS aborted on this rank (no ERROR text was printed)"
                  : "LIGGGHTS stopped with an error (no ERROR text was printed)";
    }
    if (h->inScript && h->me == 0 && h->lmp && h->lmp->input)
    {
        char *line = InputPeek::lineOf(h->lmp->input);
        int nfile = InputPeek::nfileOf(h->lmp->input);
        msg += "\n  in " + h->scriptPath;
        if (nfile <= 1)
        {
            msg += ", line " + std::to_string(h->script.newlines);
        }
        else
        {
            msg += " (in a file it includes)";
        }
        if (line && line[0]) msg += ": " + std::string(line);
    }
    else if (what && what[0])
    {
        msg += "\n  while running: " + std::string(what);
    }
    g_error = msg;
}

// Run f() inside LIGGGHTS, turning Error::all / Error::one into return codes.
template<class F>
int guarded(slm_lig *h, const char *what, F f)
{
    if (h == nullptr)
    {
        g_error = "LIGGGHTS is not open";
        return SLM_LIG_ERR_BRIDGE;
    }
    if (h->dead)
    {
        g_error = "LIGGGHTS already stopped with an error";
        return SLM_LIG_ERR_ALL;
    }
    try
    {
        Inside in;
        f();
    }
    catch (LigAllError &)
    {
        h->dead = true;
        describeLigError(h, what, false);
        return SLM_LIG_ERR_ALL;
    }
    catch (LigOneError &)
    {
        h->dead = true;
        describeLigError(h, what, true);
        return SLM_LIG_ERR_ONE;
    }
    catch (std::exception &e)
    {
        h->dead = true;
        g_error = std::string("LIGGGHTS threw: ") + e.what();
        if (what && what[0]) g_error += "\n  while running: " + std::string(what);
        return SLM_LIG_ERR_ONE;
    }
    return SLM_LIG_OK;
}

// The same decision on every rank: refuse if any rank found a problem.
int agree(slm_lig *h, const std::string &localError)
{
    int bad = localError.empty() ? 0 : 1;
    int anyBad = 0;
    MPI_Allreduce(&bad, &anyBad, 1, MPI_INT, MPI_MAX, h->comm);
    if (!anyBad) return SLM_LIG_OK;
    // Rank 0 collects the first message (lowest rank that has one).
    int len = static_cast<int>(localError.size());
    std::vector<int> lens(h->nprocs);
    MPI_Allgather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, h->comm);
    int owner = 0;
    while (owner < h->nprocs && lens[owner] == 0) ++owner;
    std::string text(lens[owner], '\0');
    if (h->me == owner) text = localError;
    MPI_Bcast(&text[0], lens[owner], MPI_CHAR, owner, h->comm);
    g_error = text;
    return SLM_LIG_ERR_BRIDGE;
}

Fix *findFixStyle(LAMMPS *lmp, const char *style)
{
    return lmp->modify->find_fix_style_strict(style, 0);
}

// The per-atom drag properties (restart yes: a LIGGGHTS restart keeps the last FORCES'
// drag) and the fix that applies them, in the group of couple/cfd/force. LIGGGHTS 3.8 has
// no public way to register a fix style, so the fix goes into Modify's list as add_fix
// would put it; the next run is a full one, whose Modify::init() builds the per-stage
// lists with it.
int installImplicitDrag(slm_lig *h)
{
    LAMMPS *lmp = h->lmp;
    Fix *forceFix = findFixStyle(lmp, "couple/cfd/force");
    const std::string group = lmp->group->names[forceFix->igroup];
    int rc = guarded(h, "implicit drag: per-atom properties", [&]() {
        const std::string cmds[] = {
            std::string("fix ") + kDragCoeff + " " + group + " property/atom " + kDragCoeff
                + " scalar yes no no 0.",
            std::string("fix ") + kDragVel + " " + group + " property/atom " + kDragVel
                + " vector yes no no 0. 0. 0.",
            std::string("fix ") + kSpinCoeff + " " + group + " property/atom " + kSpinCoeff
                + " scalar yes no no 0.",
            std::string("fix ") + kDragSpin + " " + group + " property/atom " + kDragSpin
                + " vector yes no no 0. 0. 0.",
        };
        for (const std::string &c : cmds)
        {
            if (lmp->modify->find_fix(c.substr(4, c.find(' ', 4) - 4).c_str()) < 0)
                lmp->input->one(c.c_str());
        }
        std::vector<char> id(std::begin("slmImplicitDrag"), std::end("slmImplicitDrag"));
        std::vector<char> grp(group.begin(), group.end());
        grp.push_back('\0');
        std::vector<char> style(std::begin("slm/implicit/drag"), std::end("slm/implicit/drag"));
        char *arg[3] = {id.data(), grp.data(), style.data()};
        appendFix(lmp, new FixSlmImplicitDrag(lmp, 3, arg));
    });
    if (rc != SLM_LIG_OK) return rc;
    h->dragInstalled = true;
    h->needSetup = true;
    return SLM_LIG_OK;
}

} // namespace

// ------------------------------------------------------------------ C API

extern "C" {

int slm_lig_open(int32_t comm_f, const char *log_file, int screen_to_stdout, slm_lig **out)
{
    *out = nullptr;
    slm_lig *h = new slm_lig;
    h->comm = MPI_Comm_f2c(comm_f);
    MPI_Comm_rank(h->comm, &h->me);
    MPI_Comm_size(h->comm, &h->nprocs);
    h->capture.toStdout = (screen_to_stdout != 0 && h->me == 0);

    std::vector<std::string> args = {"slm-dem", "-log", log_file ? log_file : "none",
                                      "-screen", "none"};
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(&a[0]);
    argv.push_back(nullptr);

    int rc = guarded(h, "opening LIGGGHTS", [&]() {
        h->lmp = new LAMMPS(static_cast<int>(args.size()), argv.data(), h->comm);
    });
    if (rc != SLM_LIG_OK)
    {
        return rc;  // h leaks on purpose: LIGGGHTS state is undefined, the process exits
    }

    cookie_io_functions_t io = {nullptr, captureWrite, nullptr, captureClose};
    h->screen = fopencookie(&h->capture, "w", io);
    if (h->screen == nullptr)
    {
        g_error = "fopencookie failed for the LIGGGHTS screen";
        return SLM_LIG_ERR_BRIDGE;
    }
    setvbuf(h->screen, nullptr, _IOLBF, 0);
    h->lmp->screen = h->screen;
    *out = h;
    return SLM_LIG_OK;
}

int slm_lig_restart_from(slm_lig *h, const char *file)
{
    if (!h) return guarded(h, "", []() {});
    h->restartFrom = file ? file : "";
    return SLM_LIG_OK;
}

namespace
{

// The script with every `read_restart ...` line, and every plain `read_data FILE` line (the
// particles' source of a bed written as data), replaced by `read_restart <file>` (the
// newlines kept); err is set if it has neither.
std::string substituteRestart(FILE *fp, const std::string &file, const char *path, std::string &err)
{
    std::string out;
    char buf[4096];
    std::string line;
    int n = 0;
    while (fgets(buf, sizeof(buf), fp))
    {
        line += buf;
        if (line.empty() || line.back() != '\n')
        {
            if (!feof(fp)) continue;
        }
        char word[16] = {0};
        char arg[4096] = {0};
        char more[16] = {0};
        const std::string code = line.substr(0, line.find('#'));
        const int nw = sscanf(code.c_str(), " %15s %4095s %15s", word, arg, more);
        const bool readsRestart = nw >= 1 && strcmp(word, "read_restart") == 0;
        // read_data with keywords (add, offset, ...) is not a bed source: the driver refuses it
        const bool readsData = nw == 2 && strcmp(word, "read_data") == 0;
        if (readsRestart || readsData)
        {
            const bool nl = !line.empty() && line.back() == '\n';
            line = "read_restart " + file + (nl ? "\n" : "");
            ++n;
        }
        out += line;
        line.clear();
    }
    if (n == 0)
    {
        err = std::string(path) + ": has no read_restart or read_data line, so it cannot be continued from the restart "
            + file + " (a script that creates its particles itself cannot)";
    }
    return out;
}

} // namespace

int slm_lig_file(slm_lig *h, const char *path)
{
    std::string err;
    if (h && h->me == 0)
    {
        h->script.fp = fopen(path, "r");
        h->script.newlines = 0;
        if (!h->script.fp)
        {
            err = std::string("cannot open input script ") + path + ": " + strerror(errno);
        }
        else if (!h->restartFrom.empty())
        {
            // LIGGGHTS then reads the substituted text; seeking (jump SELF) works on it
            h->scriptText = substituteRestart(h->script.fp, h->restartFrom, path, err);
            fclose(h->script.fp);
            h->script.fp = err.empty()
                ? fmemopen(&h->scriptText[0], h->scriptText.size(), "r")
                : nullptr;
            if (err.empty() && !h->script.fp)
            {
                err = std::string("cannot read the script ") + path + " from memory: " + strerror(errno);
            }
        }
    }
    if (!h) return guarded(h, "", []() {});
    int rc = agree(h, err);
    if (rc != SLM_LIG_OK) return rc;

    // Does the script define its own restart output? (first word `restart` on a line)
    int hasRestart = 0;
    if (h->me == 0)
    {
        char buf[4096];
        while (fgets(buf, sizeof(buf), h->script.fp))
        {
            char word[16] = {0};
            if (sscanf(buf, " %15s", word) == 1 && strcmp(word, "restart") == 0) hasRestart = 1;
        }
        rewind(h->script.fp);
    }
    MPI_Bcast(&hasRestart, 1, MPI_INT, 0, h->comm);
    h->scriptHasRestart = hasRestart != 0;

    h->scriptPath = path;
    if (h->me == 0)
    {
        cookie_io_functions_t io = {scriptRead, nullptr, scriptSeek, scriptClose};
        FILE *in = fopencookie(&h->script, "r", io);
        // Unbuffered, so every byte LIGGGHTS has read is one it asked for: the newline
        // count is the line number of the command being executed.
        setvbuf(in, nullptr, _IONBF, 0);
        h->lmp->infile = in;
        InputPeek::nfileOf(h->lmp->input) = 1;
        InputPeek::infilesOf(h->lmp->input)[0] = in;
    }
    h->inScript = true;
    rc = guarded(h, path, [&]() { h->lmp->input->file(); });
    h->inScript = false;
    h->needSetup = true;
    return rc;
}

int slm_lig_command(slm_lig *h, const char *cmd)
{
    int rc = guarded(h, cmd, [&]() { h->lmp->input->one(cmd); });
    if (h) h->needSetup = true;
    return rc;
}

int slm_lig_run(slm_lig *h, int64_t nsteps)
{
    if (!h) return guarded(h, "", []() {});
    if (nsteps < 0)
    {
        g_error = "cannot run a negative number of steps";
        return SLM_LIG_ERR_BRIDGE;
    }
    if (!h->dragInstalled && findFixStyle(h->lmp, "couple/cfd/force"))
    {
        int rc = installImplicitDrag(h);
        if (rc != SLM_LIG_OK) return rc;
    }
    if (!h->overlapWatch)
    {
        int rc = guarded(h, "contact overlap watch", [&]() {
            std::vector<char> id(std::begin("slmOverlapWatch"), std::end("slmOverlapWatch"));
            std::vector<char> grp(std::begin("all"), std::end("all"));
            std::vector<char> style(std::begin("slm/overlap/watch"), std::end("slm/overlap/watch"));
            char *arg[3] = {id.data(), grp.data(), style.data()};
            h->overlapWatch = new FixSlmOverlapWatch(h->lmp, 3, arg);
            appendFix(h->lmp, h->overlapWatch);
        });
        if (rc != SLM_LIG_OK) return rc;
        h->needSetup = true;
    }
    bool full = h->needSetup || h->lmp->update->first_update == 0;
    std::string cmd = "run " + std::to_string(nsteps) + (full ? "" : " pre no post no");
    int rc = guarded(h, cmd.c_str(), [&]() { h->lmp->input->one(cmd.c_str()); });
    if (rc == SLM_LIG_OK) h->needSetup = false;
    return rc;
}

double slm_lig_timestep(slm_lig *h) { return (h && h->lmp) ? h->lmp->update->dt : 0.0; }

double slm_lig_time(slm_lig *h)
{
    return (h && h->lmp) ? h->lmp->update->get_cur_time() : 0.0;
}

int64_t slm_lig_ntimestep(slm_lig *h)
{
    return (h && h->lmp) ? static_cast<int64_t>(h->lmp->update->ntimestep) : 0;
}

void slm_lig_box(slm_lig *h, double lo[3], double hi[3], int periodic[3])
{
    for (int k = 0; k < 3; ++k)
    {
        lo[k] = (h && h->lmp && h->lmp->domain) ? h->lmp->domain->boxlo[k] : 0.0;
        hi[k] = (h && h->lmp && h->lmp->domain) ? h->lmp->domain->boxhi[k] : 0.0;
        periodic[k] = (h && h->lmp && h->lmp->domain) ? h->lmp->domain->periodicity[k] : 0;
    }
}

int64_t slm_lig_natoms(slm_lig *h)
{
    return (h && h->lmp) ? static_cast<int64_t>(h->lmp->atom->natoms) : 0;
}

int slm_lig_gather(slm_lig *h, slm_particle *out, int64_t cap, int64_t *n)
{
    if (!h) return guarded(h, "", []() {});
    Atom *atom = h->lmp->atom;
    std::string err;
    if (!atom->radius_flag || !atom->omega_flag || !atom->rmass_flag)
    {
        err = "atom style has no radius/omega/rmass: slm-dem needs atom_style granular (sphere)";
    }
    int rc = agree(h, err);
    if (rc != SLM_LIG_OK) return rc;

    const int nlocal = atom->nlocal;
    std::vector<slm_particle> mine(nlocal);
    for (int i = 0; i < nlocal; ++i)
    {
        slm_particle &p = mine[i];
        std::memset(&p, 0, sizeof(p));
        p.id = atom->tag[i];
        p.type = atom->type[i];
        for (int k = 0; k < 3; ++k)
        {
            p.x[k] = atom->x[i][k];
            p.v[k] = atom->v[i][k];
            p.omega[k] = atom->omega[i][k];
        }
        p.radius = atom->radius[i];
        if (atom->density_flag && atom->density)
        {
            p.density = atom->density[i];
        }
        else
        {
            const double r = atom->radius[i];
            p.density = atom->rmass[i] / (4.0 / 3.0 * M_PI * r * r * r);
        }
    }

    int bytes = nlocal * static_cast<int>(sizeof(slm_particle));
    std::vector<int> counts(h->nprocs), displs(h->nprocs);
    MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, h->comm);
    long total = 0;
    if (h->me == 0)
    {
        for (int r = 0; r < h->nprocs; ++r)
        {
            displs[r] = static_cast<int>(total);
            total += counts[r];
        }
    }
    const long nrec = total / static_cast<long>(sizeof(slm_particle));
    int fits = (h->me != 0) || (out != nullptr && nrec <= cap);
    MPI_Bcast(&fits, 1, MPI_INT, 0, h->comm);
    if (!fits)
    {
        g_error = "particle buffer too small: " + std::to_string(nrec) + " particles, room for "
                + std::to_string(cap);
        return SLM_LIG_ERR_BRIDGE;
    }
    MPI_Gatherv(mine.data(), bytes, MPI_BYTE, out, counts.data(), displs.data(), MPI_BYTE, 0,
                h->comm);
    if (h->me == 0)
    {
        std::sort(out, out + nrec,
                  [](const slm_particle &a, const slm_particle &b) { return a.id < b.id; });
        *n = nrec;
    }
    else if (n)
    {
        *n = 0;
    }
    return SLM_LIG_OK;
}

int slm_lig_set_forces(slm_lig *h, const slm_particle_force *f, int64_t n)
{
    if (!h) return guarded(h, "", []() {});
    LAMMPS *lmp = h->lmp;
    Atom *atom = lmp->atom;

    bool anyLoad = false, anyTorque = false;
    for (int64_t j = 0; j < n; ++j)
    {
        for (int k = 0; k < 3; ++k)
        {
            if (f[j].force[k] != 0.0) anyLoad = true;
            if (f[j].torque[k] != 0.0) anyLoad = anyTorque = true;
        }
        if (f[j].drag_coefficient != 0.0) anyLoad = true;
        if (f[j].spin_drag_coefficient != 0.0) anyLoad = anyTorque = true;
    }

    Fix *coupling = findFixStyle(lmp, "couple/cfd");
    Fix *forceFix = findFixStyle(lmp, "couple/cfd/force");
    int idrag = lmp->modify->find_fix("dragforce");
    int itorque = lmp->modify->find_fix("hdtorque");
    double **drag = (idrag >= 0) ? lmp->modify->fix[idrag]->array_atom : nullptr;
    double **hdt = (itorque >= 0) ? lmp->modify->fix[itorque]->array_atom : nullptr;

    std::string err;
    if (!coupling || !forceFix || !drag)
    {
        if (anyLoad)
        {
            err = "hydrodynamic forces were sent, but the DEM script does not declare the "
                  "CFD coupling fixes. Add to the script (after the particles' fixes):\n"
                  "  fix cfd all couple/cfd couple_every 0 mpi\n"
                  "  fix cfd2 all couple/cfd/force";
        }
        int rc = agree(h, err);
        if (rc != SLM_LIG_OK) return rc;
        return SLM_LIG_OK;  // all zero and nowhere to put them: nothing to do
    }
    if (anyTorque && !hdt)
    {
        err = "hydrodynamic torques were sent, but fix couple/cfd/force has transfer_torque no";
    }
    if (atom->map_style == 0)
    {
        err = "the DEM script needs 'atom_modify map array' (fix couple/cfd requires it)";
    }
    bool anyDrag = false;
    for (int64_t j = 0; j < n; ++j)
    {
        anyDrag = anyDrag || f[j].drag_coefficient != 0.0 || f[j].spin_drag_coefficient != 0.0;
    }
    // A run continued from a checkpoint sends the last step's load, drag included, before
    // its first DEM run: install the drag's per-atom properties now (on every rank alike)
    {
        int anyDragHere = anyDrag ? 1 : 0, anyDragAll = 0;
        MPI_Allreduce(&anyDragHere, &anyDragAll, 1, MPI_INT, MPI_MAX, h->comm);
        if (anyDragAll && !h->dragInstalled && findFixStyle(lmp, "couple/cfd/force"))
        {
            int rc = installImplicitDrag(h);
            if (rc != SLM_LIG_OK) return rc;
        }
    }
    const int iDc = lmp->modify->find_fix(kDragCoeff), iDv = lmp->modify->find_fix(kDragVel);
    const int iSc = lmp->modify->find_fix(kSpinCoeff), iSv = lmp->modify->find_fix(kDragSpin);
    const bool dragArrays = iDc >= 0 && iDv >= 0 && iSc >= 0 && iSv >= 0;
    if (err.empty() && anyDrag && !dragArrays)
    {
        err = "an implicit drag was sent before the first DEM run (slm-dem installs its "
              "per-atom drag properties then)";
    }
    for (int64_t j = 0; err.empty() && j < n; ++j)
    {
        if (!(f[j].drag_coefficient >= 0.0) || !(f[j].spin_drag_coefficient >= 0.0))
        {
            err = "FORCES for particle " + std::to_string(f[j].id) +
                  ": a negative or non-finite drag coefficient";
        }
    }
    int rc = agree(h, err);
    if (rc != SLM_LIG_OK) return rc;

    // Check every id first (owned by exactly one rank), then apply.
    const int nlocal = atom->nlocal;
    std::vector<int> local(n, -1);
    std::vector<int> owned(n, 0), ownedSum(n, 0);
    for (int64_t j = 0; j < n; ++j)
    {
        const int64_t id = f[j].id;
        int i = -1;
        if (id > 0 && id <= atom->map_tag_max) i = atom->map(static_cast<int>(id));
        if (i >= 0 && i < nlocal)
        {
            local[j] = i;
            owned[j] = 1;
        }
    }
    if (n > 0)
    {
        MPI_Allreduce(owned.data(), ownedSum.data(), static_cast<int>(n), MPI_INT, MPI_SUM,
                      h->comm);
    }
    std::string missing;
    int nmissing = 0;
    for (int64_t j = 0; j < n; ++j)
    {
        if (ownedSum[j] != 1)
        {
            if (nmissing < 10) missing += " " + std::to_string(f[j].id);
            ++nmissing;
        }
    }
    if (nmissing > 0)
    {
        g_error = "FORCES for " + std::to_string(nmissing) + " particle id(s) the DEM does not "
                  "have:" + missing + (nmissing > 10 ? " ..." : "");
        return SLM_LIG_ERR_BRIDGE;  // same on every rank (from the reduced table)
    }

    // New loads: listed particles get theirs, all others zero. `run N pre no` does not
    // recompute forces before its first half-kick (LIGGGHTS 3.8 Run::command), so the
    // total force and torque left from the last step are corrected by the change too:
    // the new load then acts from the first step on. A full `run N` recomputes them anyway.
    // The constant part is the load less its drag at the velocity the CFD used, which is
    // the particle's velocity now: the DEM has not stepped since it sent PARTICLES.
    std::vector<double> newDrag(3 * nlocal, 0.0), newTorque(3 * nlocal, 0.0);
    double *dc = dragArrays ? lmp->modify->fix[iDc]->vector_atom : nullptr;
    double **dv = dragArrays ? lmp->modify->fix[iDv]->array_atom : nullptr;
    double *sc = dragArrays ? lmp->modify->fix[iSc]->vector_atom : nullptr;
    double **sv = dragArrays ? lmp->modify->fix[iSv]->array_atom : nullptr;
    if (dragArrays)
    {
        for (int i = 0; i < nlocal; ++i)
        {
            dc[i] = 0.0;
            sc[i] = 0.0;
        }
    }
    for (int64_t j = 0; j < n; ++j)
    {
        const int i = local[j];
        if (i < 0) continue;
        const double c = f[j].drag_coefficient, cw = f[j].spin_drag_coefficient;
        for (int k = 0; k < 3; ++k)
        {
            newDrag[3 * i + k] = f[j].force[k] - c * (f[j].drag_velocity[k] - atom->v[i][k]);
            newTorque[3 * i + k] = f[j].torque[k];
            if (cw != 0.0 && atom->omega)
                newTorque[3 * i + k] -= cw * (f[j].drag_spin[k] - atom->omega[i][k]);
        }
        if (dragArrays)
        {
            dc[i] = c;
            sc[i] = cw;
            for (int k = 0; k < 3; ++k)
            {
                dv[i][k] = f[j].drag_velocity[k];
                sv[i][k] = f[j].drag_spin[k];
            }
        }
    }
    const int groupbit = forceFix->groupbit;
    for (int i = 0; i < nlocal; ++i)
    {
        const bool inGroup = (atom->mask[i] & groupbit) != 0;
        for (int k = 0; k < 3; ++k)
        {
            if (inGroup && atom->f) atom->f[i][k] += newDrag[3 * i + k] - drag[i][k];
            drag[i][k] = newDrag[3 * i + k];
            if (hdt)
            {
                if (inGroup && atom->torque) atom->torque[i][k] += newTorque[3 * i + k] - hdt[i][k];
                hdt[i][k] = newTorque[3 * i + k];
            }
        }
    }
    return SLM_LIG_OK;
}

int slm_lig_delete(slm_lig *h, const int64_t *ids, int64_t n)
{
    if (!h) return guarded(h, "", []() {});
    if (n <= 0) return SLM_LIG_OK;
    Atom *atom = h->lmp->atom;
    const int nlocal = atom->nlocal;
    std::string err;
    if (atom->map_style == 0)
    {
        err = "deleting particles by id needs 'atom_modify map array' in the DEM script";
    }
    int rc = agree(h, err);
    if (rc != SLM_LIG_OK) return rc;

    std::vector<int> owned(n, 0), ownedSum(n, 0);
    for (int64_t j = 0; j < n; ++j)
    {
        int i = -1;
        if (ids[j] > 0 && ids[j] <= atom->map_tag_max) i = atom->map(static_cast<int>(ids[j]));
        owned[j] = (i >= 0 && i < nlocal) ? 1 : 0;
    }
    MPI_Allreduce(owned.data(), ownedSum.data(), static_cast<int>(n), MPI_INT, MPI_SUM,
                  h->comm);
    std::string missing;
    int nmissing = 0;
    std::vector<int64_t> sorted(ids, ids + n);
    std::sort(sorted.begin(), sorted.end());
    for (int64_t j = 0; j < n; ++j)
    {
        if (ownedSum[j] != 1)
        {
            if (nmissing < 10) missing += " " + std::to_string(ids[j]);
            ++nmissing;
        }
    }
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
        g_error = "MELT lists a particle id twice";
        return SLM_LIG_ERR_BRIDGE;
    }
    if (nmissing > 0)
    {
        g_error = "MELT for " + std::to_string(nmissing) + " particle id(s) the DEM does not "
                  "have:" + missing + (nmissing > 10 ? " ..." : "");
        return SLM_LIG_ERR_BRIDGE;
    }

    // A temporary group with those ids, delete_atoms with compress no (keeps all other
    // tags), then drop the group again.
    const char *grp = "slm_couple_melt";
    std::string cmd = std::string("group ") + grp + " id";
    for (int64_t j = 0; j < n; ++j) cmd += " " + std::to_string(ids[j]);
    std::string del = std::string("delete_atoms group ") + grp + " compress no";
    std::string drop = std::string("group ") + grp + " delete";
    rc = guarded(h, cmd.c_str(), [&]() { h->lmp->input->one(cmd.c_str()); });
    if (rc != SLM_LIG_OK) return rc;
    rc = guarded(h, del.c_str(), [&]() { h->lmp->input->one(del.c_str()); });
    if (rc != SLM_LIG_OK) return rc;
    rc = guarded(h, drop.c_str(), [&]() { h->lmp->input->one(drop.c_str()); });
    h->needSetup = true;
    return rc;
}

int slm_lig_has_restart_output(slm_lig *h)
{
    return (h && h->scriptHasRestart) ? 1 : 0;
}

int slm_lig_write_restart(slm_lig *h, const char *path)
{
    std::string cmd = std::string("write_restart ") + path;
    return guarded(h, cmd.c_str(), [&]() { h->lmp->input->one(cmd.c_str()); });
}

int slm_lig_max_overlap(slm_lig *h, double *out)
{
    if (!h) return guarded(h, "", []() {});
    *out = 0.0;
    double worst = localMaxOverlap(h->lmp);
    if (h->overlapWatch)
    {
        worst = std::max(worst, h->overlapWatch->worst);
        h->overlapWatch->worst = 0.0;
    }
    MPI_Allreduce(&worst, out, 1, MPI_DOUBLE, MPI_MAX, h->comm);
    return SLM_LIG_OK;
}

const char *slm_lig_error(void) { return g_error.c_str(); }

void slm_lig_close(slm_lig *h)
{
    if (!h) return;
    if (h->lmp && !h->dead)
    {
        guarded(h, "closing LIGGGHTS", [&]() {
            h->lmp->screen = nullptr;  // LAMMPS would fclose it; we do
            delete h->lmp;
        });
        if (h->screen) fclose(h->screen);
    }
    h->lmp = nullptr;
    if (!h->dead) delete h;
}

void slm_lig_abort(slm_lig *h, int code)
{
    fflush(nullptr);
    PMPI_Abort(h ? h->comm : MPI_COMM_WORLD, code);
}

} // extern "C"
