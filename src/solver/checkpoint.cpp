/** @file
 *  @brief Checkpoint images: a magic line, then every array as (count, raw bytes), in one fixed order. */
#include "solver/checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

namespace fragsph {

namespace {
constexpr std::string_view kMagicName = "fragsph checkpoint ";
constexpr std::string_view kFormat = "3";  // 2: the second settle rule's state; 3: no T

/// Calls f on every per-particle array a checkpoint holds, in file order (fields that are empty when
/// unused, such as h, stay empty).
template <class P, class F>
void for_each_array(P& p, F&& f) {
    for (auto* v : {&p.r, &p.v, &p.hourglass_acc, &p.acc}) f(v->x), f(v->y), f(v->z);
    for (auto* s : {&p.mass, &p.rho, &p.e, &p.eps_p, &p.h, &p.p, &p.cs, &p.eps_rate, &p.drho, &p.de, &p.dh})
        f(*s);
    for (auto* s : {&p.S, &p.dS})
        for (auto& c : s->c) f(c);
    for (auto* m : {&p.corr, &p.L})
        for (auto& c : m->c) f(c);
    f(p.failed), f(p.released);
}

class Writer {
public:
    template <class T>
    void pod(const T& x) {
        out_.append(reinterpret_cast<const char*>(&x), sizeof(T));
    }
    template <class T, class A>
    void vec(const std::vector<T, A>& v, std::size_t n) {
        const std::uint64_t k = std::min<std::size_t>(v.size(), n);
        pod(k);
        out_.append(reinterpret_cast<const char*>(v.data()), k * sizeof(T));
    }
    void census(const Census& c) {
        pod(static_cast<std::uint64_t>(c.n_fragments)), pod(c.largest_fraction), pod(c.m2_over_m1);
        pod(static_cast<std::uint64_t>(c.largest_particles));
    }
    std::string take() { return std::move(out_); }

private:
    std::string out_;
};

class Reader {
public:
    Reader(std::string data, std::string path) : data_(std::move(data)), path_(std::move(path)) {}
    template <class T>
    T pod() {
        T x;
        need(sizeof(T));
        std::memcpy(&x, data_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return x;
    }
    template <class T, class A>
    void vec(std::vector<T, A>& v) {
        const auto k = pod<std::uint64_t>();
        need(k * sizeof(T));
        v.resize(k);
        std::memcpy(v.data(), data_.data() + at_, k * sizeof(T));
        at_ += k * sizeof(T);
    }
    Census census() {
        Census c;
        c.n_fragments = pod<std::uint64_t>(), c.largest_fraction = pod<double>(),
        c.m2_over_m1 = pod<double>();
        c.largest_particles = pod<std::uint64_t>();
        return c;
    }
    void skip_magic() {
        const std::size_t eol = data_.find('\n');
        if (data_.compare(0, kMagicName.size(), kMagicName) != 0 || eol == std::string::npos)
            throw CheckpointError(path_ + ": not a fragsph checkpoint");
        const std::string format = data_.substr(kMagicName.size(), eol - kMagicName.size());
        if (format != kFormat)  // another format: say which, and what to do
            throw CheckpointError(path_ + ": checkpoint format " + format + ", this build reads format " +
                                  std::string(kFormat) +
                                  ": run it again without resuming, or with the build that wrote it");
        at_ = eol + 1;
    }
    bool done() const { return at_ == data_.size(); }

private:
    void need(std::size_t k) const {
        if (at_ + k > data_.size()) throw CheckpointError(path_ + ": the checkpoint is cut short");
    }
    std::string data_, path_;
    std::size_t at_ = 0;
};
}  // namespace

std::string checkpoint_bytes(const Particles& P, const PropagatorClock& c, const LoopState& loop) {
    Writer w;
    std::string head = std::string(kMagicName) + std::string(kFormat) + "\n";
    const std::size_t n = P.n_real;
    w.pod(static_cast<std::uint64_t>(n));
    for_each_array(P, [&](const auto& v) { w.vec(v, n); });
    w.pod(c.t), w.pod(c.dt), w.pod(c.steps), w.pod(c.rebuilds), w.pod(c.reflections);
    w.vec(c.sides, c.sides.size());
    w.pod(static_cast<std::uint64_t>(loop.history.size()));
    for (const CensusRow& r : loop.history) w.pod(r.t), w.census(r.census);
    w.pod(loop.next_census), w.pod(loop.next_snap), w.pod(loop.last_snap), w.pod(loop.settled_since);
    w.pod(loop.next_checkpoint);
    w.census(loop.settled_ref);
    w.pod(loop.settled_since_long), w.census(loop.settled_ref_long);
    w.vec(loop.snapshot_times, loop.snapshot_times.size());
    w.pod(loop.energy_initial), w.pod(loop.total_mass);
    return head + w.take();
}

Checkpoint read_checkpoint(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CheckpointError(path + ": cannot read the checkpoint");
    std::stringstream ss;
    ss << in.rdbuf();
    Reader r(ss.str(), path);
    r.skip_magic();
    Checkpoint cp;
    const auto n = r.pod<std::uint64_t>();
    for_each_array(cp.reals, [&](auto& v) {
        r.vec(v);
        if (!v.empty() && v.size() != n) throw CheckpointError(path + ": an array has the wrong length");
    });
    cp.reals.n_real = n;
    PropagatorClock& c = cp.clock;
    c.t = r.pod<double>(), c.dt = r.pod<double>();
    c.steps = r.pod<long>(), c.rebuilds = r.pod<long>(), c.reflections = r.pod<long>();
    r.vec(c.sides);
    const auto rows = r.pod<std::uint64_t>();
    for (std::uint64_t k = 0; k < rows; ++k) {
        CensusRow row;
        row.t = r.pod<double>();
        row.census = r.census();
        cp.loop.history.push_back(row);
    }
    LoopState& l = cp.loop;
    l.next_census = r.pod<double>(), l.next_snap = r.pod<double>(), l.last_snap = r.pod<double>();
    l.settled_since = r.pod<double>(), l.next_checkpoint = r.pod<double>();
    l.settled_ref = r.census();
    l.settled_since_long = r.pod<double>(), l.settled_ref_long = r.census();
    r.vec(l.snapshot_times);
    l.energy_initial = r.pod<double>(), l.total_mass = r.pod<double>();
    if (!r.done()) throw CheckpointError(path + ": trailing bytes after the checkpoint");
    return cp;
}

}  // namespace fragsph
