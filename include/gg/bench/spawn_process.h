#ifndef GG_BENCH_SPAWN_PROCESS_H_
#define GG_BENCH_SPAWN_PROCESS_H_

#include <string>
#include <vector>

#include <sys/types.h>

namespace gg::bench {

/// Starts `args[0]` (a path) with `args`, stdin from /dev/null and stdout + stderr into
/// `log_path` (truncated). @return the child's pid, or -1 when it could not be started.
pid_t spawnProcess(std::vector<std::string> args, const std::string& log_path);

}  // namespace gg::bench

#endif  // GG_BENCH_SPAWN_PROCESS_H_
