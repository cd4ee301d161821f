/** @file
 *  @brief MPI distribution: rank 0 sends run directories, workers run them as children and answer with
 *  the exit code. Without MPI at build time, the functions report a single rank. */
#include <cstdlib>
#include <string>

#include "study/executor.hpp"

#ifdef FRAGSPH_HAVE_MPI
#include <mpi.h>
#endif

namespace fragsph {

namespace {
bool launched_by_mpirun() {
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE");
}
bool g_mpi = false;
}  // namespace

#ifdef FRAGSPH_HAVE_MPI
void mpi_init(int* argc, char*** argv) {
    if (!launched_by_mpirun()) return;
    MPI_Init(argc, argv);
    g_mpi = true;
}
bool mpi_active() {
    if (!g_mpi) return false;
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    return size > 1;
}
int mpi_rank() {
    int r = 0;
    if (g_mpi) MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

namespace {
constexpr int kTagRun = 1, kTagDone = 2;
void send_text(const std::string& s, int to) {
    MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, to, kTagRun, MPI_COMM_WORLD);
}
}  // namespace

std::size_t run_mpi(const ResultStore& store, const std::vector<PendingRun>& runs, const RunDone& done) {
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    std::vector<std::string> busy(static_cast<std::size_t>(size));
    std::size_t next = 0, finished = 0, failed = 0;
    for (int w = 1; w < size && next < runs.size(); ++w, ++next) {
        busy[static_cast<std::size_t>(w)] = runs[next].key;
        send_text(store.run_dir(runs[next].key), w);
    }
    while (finished < runs.size()) {
        int code = 0;
        MPI_Status st;
        MPI_Recv(&code, 1, MPI_INT, MPI_ANY_SOURCE, kTagDone, MPI_COMM_WORLD, &st);
        const std::string key = busy[static_cast<std::size_t>(st.MPI_SOURCE)];
        if (code != 0) {
            ++failed;
            store.record_failure(key, code, "see stderr.txt");
        }
        done(++finished, runs.size(), key, code);
        if (next < runs.size()) {
            busy[static_cast<std::size_t>(st.MPI_SOURCE)] = runs[next].key;
            send_text(store.run_dir(runs[next].key), st.MPI_SOURCE);
            ++next;
        }
    }
    return failed;
}

void mpi_worker() {
    while (true) {
        MPI_Status st;
        MPI_Probe(0, kTagRun, MPI_COMM_WORLD, &st);
        int len = 0;
        MPI_Get_count(&st, MPI_CHAR, &len);
        std::string dir(static_cast<std::size_t>(len), '\0');
        MPI_Recv(dir.data(), len, MPI_CHAR, 0, kTagRun, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (dir.empty()) return;
        std::string tail;
        int code = run_child(dir, tail);
        MPI_Send(&code, 1, MPI_INT, 0, kTagDone, MPI_COMM_WORLD);
    }
}

void mpi_shutdown() {
    if (!g_mpi) return;
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (mpi_rank() == 0)
        for (int w = 1; w < size; ++w) send_text("", w);
    MPI_Finalize();
    g_mpi = false;
}
#else
void mpi_init(int*, char***) {}
bool mpi_active() {
    return false;
}
int mpi_rank() {
    return 0;
}
std::size_t run_mpi(const ResultStore& store, const std::vector<PendingRun>& runs, const RunDone& done) {
    return run_local(store, runs, 1, done);
}
void mpi_worker() {}
void mpi_shutdown() {}
#endif

}  // namespace fragsph
