// The lookups of every C entry point at fixed pseudo-random queries (inside, outside and on the
// axes' ends, with hints along a trajectory, in batches, NaN and zero n D among them), reduced
// to one FNV-1a digest of the result bits per entry point. Built twice, against the runtime as
// shipped (whose lookups run the AVX2 clone on a CPU that has AVX2) and against the runtime
// compiled for baseline x86-64 only (PROPLOAD_RT_NO_ISA_CLONES): equal digests mean equal bits.
// Usage: lookup_digest TABLE.h5 ...
#include "propload/runtime.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace {

struct Digest {
    std::uint64_t state = 1469598103934665603ull; // FNV-1a, 64 bits
    void add_bytes(const void* data, std::size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i)
            state = (state ^ bytes[i]) * 1099511628211ull;
    }
    // Every NaN as one: which operand's NaN an operation passes on may differ between
    // instruction sets (and between optimisation levels), and a NaN is all a lookup promises.
    void add(const double* values, std::size_t count) {
        for (std::size_t i = 0; i < count; ++i) {
            const double value =
                std::isnan(values[i]) ? std::numeric_limits<double>::quiet_NaN() : values[i];
            add_bytes(&value, sizeof value);
        }
    }
    void add(unsigned flags) { add_bytes(&flags, sizeof flags); }
};

struct Range {
    double low = 0.0, high = 1.0;
};

Range axis_range(const propload_rt_table* t, int table, int axis) {
    const std::size_t n = propload_rt_axis(t, table, axis, nullptr, 0);
    if (n == 0) return {};
    std::vector<double> values(n);
    propload_rt_axis(t, table, axis, values.data(), n);
    return {values.front(), values.back()};
}

// A query coordinate: mostly inside the axis, some beyond either end, some exactly on an end.
double coordinate(std::mt19937_64& rng, Range r) {
    const double span = r.high - r.low, pick = std::uniform_real_distribution<double>(0, 1)(rng);
    if (pick < 0.03) return r.low;
    if (pick < 0.06) return r.high;
    return r.low + span * std::uniform_real_distribution<double>(-0.1, 1.1)(rng);
}

struct Queries {
    std::vector<double> J, pitch, alpha, beta, freq, u, v, w, n;
};

Queries make_queries(const propload_rt_table* t, std::size_t count) {
    const bool cross_flow = propload_rt_format_version(t) >= 2;
    std::mt19937_64 rng(20261222);
    const Range first = axis_range(t, 0, 0), pitch = axis_range(t, 0, 1),
                third = axis_range(t, 0, 2), freq = axis_range(t, 1, 3);
    Queries q;
    for (std::size_t k = 0; k < count; ++k) {
        // Along a trajectory for half of the queries (hints that hold), at random for the rest.
        const bool smooth = k < count / 2;
        const double s = static_cast<double>(k) / static_cast<double>(count / 2);
        double J, alpha, beta;
        if (cross_flow) { // J and the direction over the sphere
            const double ja =
                smooth ? first.low + (first.high - first.low) * s : coordinate(rng, first);
            const double jc =
                smooth ? third.high * 0.5 * (1 + std::sin(7 * s)) : coordinate(rng, third);
            J = std::hypot(ja, jc);
            alpha = smooth ? 3 * std::sin(5 * s)
                           : std::uniform_real_distribution<double>(-3.2, 3.2)(rng);
            beta = smooth ? 0.7 * std::sin(3 * s)
                          : std::uniform_real_distribution<double>(-1.6, 1.6)(rng);
        } else {
            J = smooth ? first.low + (first.high - first.low) * s : coordinate(rng, first);
            alpha = smooth ? third.low + (third.high - third.low) * s : coordinate(rng, third);
            beta = smooth ? 0.0 : coordinate(rng, axis_range(t, 0, 3));
        }
        q.J.push_back(J);
        q.pitch.push_back(smooth ? pitch.low + (pitch.high - pitch.low) * s
                                 : coordinate(rng, pitch));
        q.alpha.push_back(alpha);
        q.beta.push_back(beta);
        q.freq.push_back(smooth ? freq.low + (freq.high - freq.low) * s : coordinate(rng, freq));
        const double n = k % 97 == 0 ? 0.0 : 20.0 + static_cast<double>(k % 13), nd = n * 1.5;
        q.n.push_back(n);
        q.u.push_back(nd * J * std::cos(beta) * std::cos(alpha));
        q.v.push_back(nd * J * std::sin(beta));
        q.w.push_back(nd * J * std::cos(beta) * std::sin(alpha));
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::vector<double>* axis : {&q.J, &q.pitch, &q.alpha, &q.beta, &q.freq, &q.u, &q.v, &q.w})
        (*axis)[count / 3] = nan;
    return q;
}

void print(const char* path, const char* entry, const Digest& d) {
    std::printf("%s %-28s %016llx\n", path, entry, static_cast<unsigned long long>(d.state));
}

void digest_table(const char* path, const propload_rt_table* t) {
    constexpr std::size_t count = 20000;
    constexpr double diameter = 1.5;
    const Queries q = make_queries(t, count);
    Digest steady, steady_hinted, velocity, velocity_hinted, unsteady_alpha, unsteady_beta, both;
    propload_rt_hint hint{}, velocity_hint{};
    for (std::size_t k = 0; k < count; ++k) {
        double c[6], re[6], im[6], d[4][6];
        steady.add(propload_rt_steady(t, q.J[k], q.pitch[k], q.alpha[k], q.beta[k], c));
        steady.add(c, 6);
        steady_hinted.add(
            propload_rt_steady_hinted(t, &hint, q.J[k], q.pitch[k], q.alpha[k], q.beta[k], c));
        steady_hinted.add(c, 6);
        velocity.add(propload_rt_steady_velocity(t, q.pitch[k], q.u[k], q.v[k], q.w[k], q.n[k],
                                                 diameter, c));
        velocity.add(c, 6);
        velocity_hinted.add(propload_rt_steady_velocity_hinted(
            t, &velocity_hint, q.pitch[k], q.u[k], q.v[k], q.w[k], q.n[k], diameter, c));
        velocity_hinted.add(c, 6);
        unsteady_alpha.add(propload_rt_unsteady(t, PROPLOAD_RT_WRT_ALPHA, q.J[k], q.pitch[k],
                                                q.alpha[k], q.freq[k], re, im));
        unsteady_alpha.add(re, 6);
        unsteady_alpha.add(im, 6);
        unsteady_beta.add(propload_rt_unsteady(t, PROPLOAD_RT_WRT_BETA, q.J[k], q.pitch[k],
                                               q.alpha[k], q.freq[k], re, im));
        unsteady_beta.add(re, 6);
        unsteady_beta.add(im, 6);
        both.add(propload_rt_unsteady_derivatives(t, q.J[k], q.pitch[k], q.alpha[k], q.beta[k],
                                                  q.freq[k], d[0], d[1], d[2], d[3]));
        both.add(&d[0][0], 24);
    }
    std::vector<double> out(6 * count);
    std::vector<unsigned> flags(count);
    Digest batch, velocity_batch;
    batch.add(propload_rt_steady_batch(t, count, q.J.data(), q.pitch.data(), q.alpha.data(),
                                       q.beta.data(), out.data(), flags.data()));
    batch.add(out.data(), out.size());
    batch.add_bytes(flags.data(), flags.size() * sizeof(unsigned));
    velocity_batch.add(propload_rt_steady_velocity_batch(t, count, q.pitch.data(), q.u.data(),
                                                         q.v.data(), q.w.data(), q.n.data(),
                                                         diameter, out.data(), flags.data()));
    velocity_batch.add(out.data(), out.size());
    velocity_batch.add_bytes(flags.data(), flags.size() * sizeof(unsigned));
    print(path, "steady", steady);
    print(path, "steady_hinted", steady_hinted);
    print(path, "steady_velocity", velocity);
    print(path, "steady_velocity_hinted", velocity_hinted);
    print(path, "steady_batch", batch);
    print(path, "steady_velocity_batch", velocity_batch);
    print(path, "unsteady alpha", unsteady_alpha);
    print(path, "unsteady beta", unsteady_beta);
    print(path, "unsteady_derivatives", both);
}

} // namespace

int main(int argc, char** argv) {
    std::fprintf(stderr, "lookups run with %s\n", propload_rt_instruction_set());
    for (int i = 1; i < argc; ++i) {
        propload_rt_table* t = nullptr;
        char err[512];
        if (propload_rt_open(argv[i], &t, err, sizeof err) != 0) {
            std::fprintf(stderr, "lookup_digest: %s\n", err);
            return 2;
        }
        digest_table(argv[i], t);
        propload_rt_close(t);
    }
    return argc > 1 ? 0 : 2;
}
