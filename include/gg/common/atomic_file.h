#ifndef GG_COMMON_ATOMIC_FILE_H_
#define GG_COMMON_ATOMIC_FILE_H_

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

#include "gg/common/error.h"

namespace gg {

/// The temporary name a file is written under before it is renamed into place: next to the
/// file, so that the rename stays on one file system and is atomic.
inline std::string temporaryPath(const std::string& path) { return path + ".tmp"; }

/// The one way graphgain writes an output file: `write` writes the whole file at the temporary
/// path it is given and returns whether it succeeded (it may also throw); the temporary file is
/// then renamed to `path`. A failed, interrupted or crashed write therefore never leaves a
/// file under `path` that looks complete: at most a stray `.tmp`, which a failure removes.
/// Use it for files that a library or a child process writes by name (an octree, a database).
/// @throws InputError naming `path` (and the system's reason when there is one).
inline void commitFileAtomic(const std::string& path,
                             const std::function<bool(const std::string& tmp)>& write) {
  namespace fs = std::filesystem;
  const std::string tmp = temporaryPath(path);
  std::error_code ec;
  const auto fail = [&](const std::string& what, int err) {
    fs::remove(tmp, ec);
    std::string msg = path + ": " + what;
    if (err != 0) msg += " (" + std::string(std::strerror(err)) + ")";
    throw InputError(msg);
  };
  errno = 0;
  bool ok = false;
  try {
    ok = write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  if (!ok) fail("cannot write the file (check the folder and free space)", errno);
  fs::rename(tmp, path, ec);
  if (ec) fail("cannot rename '" + tmp + "' into place: " + ec.message(), 0);
}

/// Writes the file `path` from a stream that `fill` writes to, through commitFileAtomic().
/// @throws InputError naming `path`.
inline void writeStreamAtomic(const std::string& path,
                              const std::function<void(std::ostream& out)>& fill) {
  commitFileAtomic(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    fill(out);
    out.close();
    return !out.fail();
  });
}

/// Writes `content` to `path` through commitFileAtomic(). @throws InputError naming `path`.
inline void writeFileAtomic(const std::string& path, std::string_view content) {
  writeStreamAtomic(path, [&](std::ostream& out) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

}  // namespace gg

#endif  // GG_COMMON_ATOMIC_FILE_H_
