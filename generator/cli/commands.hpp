#pragma once
// The propload subcommands. Each returns the process exit code: 0 ok, 1 the result holds
// unconverged sections (flagged, still printed), 2 bad input (InputError, caught by
// run_guarded), 3 an internal or installation error.
namespace propload {

inline constexpr int exit_ok = 0;
inline constexpr int exit_unconverged = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_internal_error = 3;

int run_eval(int argc, char** argv);
int run_sweep(int argc, char** argv);
int run_best_pitch(int argc, char** argv);
int run_polar(int argc, char** argv);
int run_unsteady(int argc, char** argv);
int run_generate(int argc, char** argv);
int run_inspect(int argc, char** argv);
int run_export(int argc, char** argv);
int run_lookup(int argc, char** argv);

} // namespace propload
