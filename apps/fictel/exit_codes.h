// The exit codes of every `fictel` subcommand, in one place: scripts branch on these numbers, so
// they are part of the interface (README "Exit codes" lists the same table).
#pragma once

namespace fictel::cli {

inline constexpr int kExitOk = 0;  ///< done: the run completed, the sweep is all stable, --help
/// Bad input, nothing ran: a command-line parse error (unknown option, missing argument), a bad
/// config file or key, a refused --out, missing data files, a bad `fictel bench` regex.
inline constexpr int kExitUsage = 2;
/// The run did not complete: interrupted (SIGINT/SIGTERM; the outputs hold what ran) or failed
/// while running (an I/O or simulation error).
inline constexpr int kExitRunFailed = 3;
/// A sweep finished, and at least one of its runs is not stable (the result, not a failure).
inline constexpr int kExitUnstable = 4;

}  // namespace fictel::cli
