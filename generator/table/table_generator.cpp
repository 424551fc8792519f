#include "table_generator.hpp"

#include "../io/input_error.hpp"
#include "../model/angle.hpp"
#include "../model/unsteady.hpp"
#include "lookup_table.hpp"
#include "output_file.hpp"
#include "parallel_for.hpp"
#include "table_format_v1.hpp"
#include "workers.hpp"
#ifdef PROPLOAD_WITH_MPI
#include "mpi_context.hpp"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

#include <unistd.h>

namespace propload {

namespace {

using Clock = std::chrono::steady_clock;
using Complex = std::complex<double>;

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

struct RowIndex {
    std::size_t J, pitch, alpha;
};
RowIndex row_index(const GridSpec& g, std::size_t row) {
    const std::size_t na = g.alpha_rad.size(), np = g.pitch_rad.size();
    return {row / (na * np), (row / na) % np, row % na};
}

SteadyOptions steady_options_of(const GridSpec& grid) {
    SteadyOptions o;
    o.integration.tolerance = grid.tolerance;
    o.phase_lag = grid.phase_lag;
    return o;
}

// A value that is not finite is never stored: the run stops with the point named.
void require_finite(bool finite, const OperatingPoint& op) {
    if (finite) return;
    char point[160];
    std::snprintf(point, sizeof point, "J %g, pitch %g deg, alpha %g deg, beta %g deg",
                  op.advance_ratio, op.pitch_rad / deg, op.alpha_rad / deg, op.beta_rad / deg);
    throw InputError(std::string("the model gives a value that is not finite at ") + point +
                     ": the grid reaches beyond the range of the model");
}

// Computes one row into contents (disjoint slices per row, so threads need no lock here).
void compute_row(const Propeller& propeller, const GridSpec& grid, std::size_t row,
                 TableContents& c, bool steady, bool unsteady, GenerateReport& counts,
                 std::mutex& counts_lock) {
    const auto i = row_index(grid, row);
    const SteadyOptions options = steady_options_of(grid);
    long flagged = 0;
    double steady_time = 0.0, unsteady_time = 0.0;
    if (steady) {
        const auto start = Clock::now();
        const std::size_t nb = grid.beta_rad.size();
        for (std::size_t b = 0; b < nb; ++b) {
            const OperatingPoint op{grid.advance_ratio[i.J], grid.pitch_rad[i.pitch],
                                    grid.alpha_rad[i.alpha], grid.beta_rad[b]};
            const auto r = propeller.steady(op, options);
            require_finite(all_finite(r.coefficients), op);
            std::copy(r.coefficients.begin(), r.coefficients.end(),
                      c.steady.begin() + static_cast<long>((row * nb + b) * 6));
            c.steady_status[row * nb + b] = r.converged() ? rt::converged : rt::flagged;
            flagged += r.converged() ? 0 : 1;
        }
        steady_time = seconds_since(start);
    }
    if (unsteady) {
        const auto start = Clock::now();
        SteadyOptions unsteady_options = options;
        unsteady_options.integration.tolerance = grid.unsteady_tolerance;
        const std::size_t nf = grid.freq.size();
        const OperatingPoint op{grid.advance_ratio[i.J], grid.pitch_rad[i.pitch],
                                grid.alpha_rad[i.alpha], 0.0};
        const auto a =
            unsteady_derivatives(propeller, op, InflowAngle::alpha, grid.freq, unsteady_options);
        const auto b =
            unsteady_derivatives(propeller, op, InflowAngle::beta, grid.freq, unsteady_options);
        for (std::size_t f = 0; f < nf; ++f)
            require_finite(all_finite(a.derivatives[f]) && all_finite(b.derivatives[f]), op);
        for (std::size_t f = 0; f < nf; ++f) {
            std::copy(a.derivatives[f].begin(), a.derivatives[f].end(),
                      c.d_alpha.begin() + static_cast<long>((row * nf + f) * 6));
            std::copy(b.derivatives[f].begin(), b.derivatives[f].end(),
                      c.d_beta.begin() + static_cast<long>((row * nf + f) * 6));
            const bool ok = a.converged() && b.converged();
            c.unsteady_status[row * nf + f] = ok ? rt::converged : rt::flagged;
            flagged += ok ? 0 : 1;
        }
        unsteady_time = seconds_since(start);
    }
    std::lock_guard lock(counts_lock);
    counts.steady_points += steady ? static_cast<long>(grid.beta_rad.size()) : 0;
    counts.unsteady_points += unsteady ? static_cast<long>(grid.freq.size()) : 0;
    counts.flagged_points += flagged;
    counts.steady_seconds += steady_time;
    counts.unsteady_seconds += unsteady_time;
}

bool row_done(const std::vector<std::uint8_t>& status, std::size_t row, std::size_t per_row) {
    if (per_row == 0) return true;
    for (std::size_t k = 0; k < per_row; ++k) {
        if (status[row * per_row + k] == rt::not_computed) return false;
    }
    return true;
}

class Progress {
  public:
    Progress(bool enabled, long total)
        : enabled_(enabled && isatty(STDERR_FILENO)), total_(total), start_(Clock::now()) {}
    void update(long done) {
        if (!enabled_) return;
        const double t = seconds_since(start_);
        if (t - last_ < 0.5 && done < total_) return;
        last_ = t;
        const double rate = static_cast<double>(done) / std::max(t, 1e-9);
        const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
        std::fprintf(stderr, "\r  %ld / %ld rows  %.2f rows/s  ETA %.0f s   ", done, total_, rate,
                     eta);
        if (done >= total_) std::fprintf(stderr, "\n");
    }

  private:
    bool enabled_;
    long total_;
    Clock::time_point start_;
    double last_ = -1.0;
};

// Lookup table of the generator's contents, for the interpolation-error estimate.
rt::LookupTable lookup_of(const std::vector<std::vector<double>>& axes, std::vector<double> values,
                          std::size_t components, const std::vector<std::uint8_t>& status) {
    rt::LookupTable t;
    for (std::size_t a = 0; a < 4; ++a)
        t.axes[a] = rt::GridAxis(axes[a]);
    t.components = components;
    t.values = std::move(values);
    t.status = status;
    return t;
}

// Sample cell centres (deterministic), direct model against multilinear interpolation.
template <class Direct>
ErrorEstimate estimate_error(const rt::LookupTable& table, int samples, std::size_t value_count,
                             Direct&& direct, int threads) {
    ErrorEstimate e;
    std::vector<std::array<double, 4>> centres;
    std::uint64_t state = 0x9e3779b97f4a7c15ull;
    for (int s = 0; s < samples; ++s) {
        std::array<double, 4> x{};
        for (std::size_t a = 0; a < 4; ++a) {
            const auto& b = table.axes[a].breakpoints();
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            if (b.size() == 1) {
                x[a] = b[0];
                continue;
            }
            const std::size_t cell = static_cast<std::size_t>((state >> 33) % (b.size() - 1));
            x[a] = 0.5 * (b[cell] + b[cell + 1]);
        }
        centres.push_back(x);
    }
    std::vector<std::array<double, 12>> exact(centres.size()), interpolated(centres.size());
    parallel_for(centres.size(), threads, [&](std::size_t s) {
        exact[s] = direct(centres[s]);
        table.evaluate(centres[s].data(), interpolated[s].data(), false, nullptr);
    });
    // Range of each component over the table, for relative errors (complex: magnitude).
    const std::size_t per = value_count / 6;
    double low[6], high[6];
    std::fill(low, low + 6, 1e300);
    std::fill(high, high + 6, -1e300);
    for (std::size_t p = 0; p < table.point_count(); ++p) {
        for (std::size_t j = 0; j < 6; ++j) {
            for (std::size_t q = 0; q < per; ++q) {
                const double v = table.values[p * value_count + j * per + q];
                low[j] = std::min(low[j], v);
                high[j] = std::max(high[j], v);
            }
        }
    }
    // A component whose range is below 1e-6 of the largest range is zero by symmetry (CFy at
    // beta = 0, say): its error is measured against that floor instead.
    const double largest_range = [&] {
        double r = 0.0;
        for (std::size_t j = 0; j < 6; ++j)
            r = std::max(r, high[j] - low[j]);
        return r;
    }();
    e.samples = static_cast<int>(centres.size());
    for (std::size_t s = 0; s < centres.size(); ++s) {
        for (std::size_t j = 0; j < 6; ++j) {
            double err2 = 0.0;
            for (std::size_t q = 0; q < per; ++q) {
                const double d = interpolated[s][j * per + q] - exact[s][j * per + q];
                err2 += d * d;
            }
            e.max[j] = std::max(e.max[j], std::sqrt(err2));
            e.rms[j] += err2;
        }
    }
    for (std::size_t j = 0; j < 6; ++j) {
        e.rms[j] =
            std::sqrt(e.rms[j] / static_cast<double>(std::max<std::size_t>(centres.size(), 1)));
        const double range = std::max(high[j] - low[j], 1e-6 * largest_range);
        e.relative_max[j] = range > 0 ? e.max[j] / range : 0.0;
        e.relative_rms[j] = range > 0 ? e.rms[j] / range : 0.0;
    }
    return e;
}

std::vector<double> interleaved(const std::vector<Complex>& v) {
    std::vector<double> out;
    out.reserve(2 * v.size());
    for (const auto& c : v) {
        out.push_back(c.real());
        out.push_back(c.imag());
    }
    return out;
}

} // namespace

GenerateReport generate_table(const Propeller& propeller, const GridSpec& grid,
                              const std::string& output, const TableProvenance& provenance,
                              const GenerateSettings& settings,
                              const TableWriter::Parallel* parallel) {
    const auto start = Clock::now();
    // With MPI every rank writes the file, and rank 0 alone renames it.
#ifdef PROPLOAD_WITH_MPI
    const bool renames = !parallel || parallel->rank == 0;
#else
    const bool renames = true;
#endif
    OutputFile file(output, settings.resume, renames);
    GenerateReport report;
    const std::size_t rows = row_count(grid);
    const std::size_t nb = grid.steady ? grid.beta_rad.size() : 0,
                      nf = grid.unsteady ? grid.freq.size() : 0;
    report.rows_total = static_cast<long>(rows);
    TableContents c;
    c.steady.assign(rows * nb * 6, 0.0);
    c.steady_status.assign(rows * nb, rt::not_computed);
    c.d_alpha.assign(rows * nf * 6, Complex{});
    c.d_beta.assign(rows * nf * 6, Complex{});
    c.unsteady_status.assign(rows * nf, rt::not_computed);

    TableWriter writer = [&] {
        if (settings.resume) return TableWriter::resume(output, grid, provenance, c, parallel);
        try {
            return TableWriter::create(file.path(), grid, provenance, parallel);
        } catch (const InputError& e) {
            throw file.failure(e.what(), "nothing was computed, and no file is left");
        }
    }();
    const auto write_row = [&](long row) {
        try {
            writer.write_row(row, c);
        } catch (const InputError& e) {
            throw file.failure(
                e.what(), "the rows written before are kept: make room and rerun with --resume");
        }
    };
    std::vector<std::size_t> todo;
    for (std::size_t r = 0; r < rows; ++r) {
        if (!row_done(c.steady_status, r, nb) || !row_done(c.unsteady_status, r, nf))
            todo.push_back(r);
    }
    report.rows_computed = static_cast<long>(todo.size());
    const int threads = settings.threads > 0
                            ? settings.threads
                            : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::mutex write_lock, counts_lock;
    Progress progress(settings.progress, static_cast<long>(todo.size()));

#ifdef PROPLOAD_WITH_MPI
    if (parallel) {
        // Rows go to ranks round-robin; every rank takes part in every (collective) write.
        const std::size_t ranks = static_cast<std::size_t>(parallel->size),
                          rank = static_cast<std::size_t>(parallel->rank);
        const std::size_t rounds = (todo.size() + ranks - 1) / ranks;
        const Workers ranks_agree(1, parallel);
        for (std::size_t round = 0; round < rounds; ++round) {
            const std::size_t k = round * ranks + rank;
            long row = -1;
            std::string failure;
            if (k < todo.size()) {
                row = static_cast<long>(todo[k]);
                try {
                    compute_row(propeller, grid, todo[k], c, nb > 0, nf > 0, report, counts_lock);
                } catch (const InputError& e) {
                    failure = e.what();
                }
            }
            // Every rank learns of a failure before the collective write, which would otherwise
            // wait for the failed rank forever.
            if (!ranks_agree.all(failure.empty()))
                throw InputError(failure.empty() ? "another MPI rank failed (its message is above)"
                                                 : failure);
            write_row(row);
            if (rank == 0)
                progress.update(static_cast<long>(std::min(todo.size(), (round + 1) * ranks)));
        }
        gather_contents(*parallel, grid, todo, c);
    } else
#endif
    {
        long done = 0; // under write_lock
        parallel_for(todo.size(), threads, [&](std::size_t k) {
            compute_row(propeller, grid, todo[k], c, nb > 0, nf > 0, report, counts_lock);
            std::lock_guard lock(write_lock);
            write_row(static_cast<long>(todo[k]));
            progress.update(++done);
        });
    }

    // Every row is written: what fails from here on leaves a file that --resume finishes.
    try {
        // Interpolation-error estimate at cell centres.
        const SteadyOptions options = steady_options_of(grid);
        if (grid.steady) {
            const auto table =
                lookup_of({grid.advance_ratio, grid.pitch_rad, grid.alpha_rad, grid.beta_rad},
                          c.steady, 6, c.steady_status);
            report.steady_error = estimate_error(
                table, settings.error_samples, 6,
                [&](const std::array<double, 4>& x) {
                    const auto r = propeller.steady({x[0], x[1], x[2], x[3]}, options);
                    std::array<double, 12> out{};
                    std::copy(r.coefficients.begin(), r.coefficients.end(), out.begin());
                    return out;
                },
                threads);
            writer.write_error_estimate(table_v1::steady_coefficients, report.steady_error);
        }
        if (grid.unsteady) {
            for (const auto wrt : {InflowAngle::alpha, InflowAngle::beta}) {
                const bool is_alpha = wrt == InflowAngle::alpha;
                const auto table =
                    lookup_of({grid.advance_ratio, grid.pitch_rad, grid.alpha_rad, grid.freq},
                              interleaved(is_alpha ? c.d_alpha : c.d_beta), 12, c.unsteady_status);
                auto& estimate = is_alpha ? report.d_alpha_error : report.d_beta_error;
                estimate = estimate_error(
                    table, settings.error_samples / 2, 12,
                    [&](const std::array<double, 4>& x) {
                        const double f[1] = {x[3]};
                        const auto r = unsteady_derivatives(propeller, {x[0], x[1], x[2], 0.0}, wrt,
                                                            f, options);
                        std::array<double, 12> out{};
                        for (std::size_t j = 0; j < 6; ++j) {
                            out[2 * j] = r.derivatives[0][j].real();
                            out[2 * j + 1] = r.derivatives[0][j].imag();
                        }
                        return out;
                    },
                    threads);
                writer.write_error_estimate(
                    is_alpha ? table_v1::unsteady_d_alpha : table_v1::unsteady_d_beta, estimate);
            }
        }
        writer.mark_complete();
        writer.close();
    } catch (const InputError& e) {
        throw file.failure(e.what(), "every row is written: rerun with --resume");
    }
    file.commit();
    report.seconds = seconds_since(start);
    return report;
}

} // namespace propload
