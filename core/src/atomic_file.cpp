#include "quatviz/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <functional>
#include <fstream>
#include <mutex>

#include "quatviz/constants.hpp"

namespace quatviz {

namespace {
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw InvalidInput(path.string() + ": cannot write (" + why + ")");
}

/// A failed system call: the path's fault (no permission, read-only, not a folder) is bad input;
/// anything else (disk full, I/O error) is a failure of the machine.
[[noreturn]] void failSystem(const std::filesystem::path& path, int error) {
  switch (error) {
    case EACCES: case EPERM: case EROFS: case ENOENT: case ENOTDIR: case EISDIR: case ENAMETOOLONG: case ELOOP:
      fail(path, std::strerror(error));
    default: throw IoError(path.string() + ": cannot write (" + std::strerror(error) + ")");
  }
}

std::string kindOf(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::character: return "it is a character device";
    case std::filesystem::file_type::block: return "it is a block device";
    case std::filesystem::file_type::fifo: return "it is a FIFO";
    case std::filesystem::file_type::socket: return "it is a socket";
    case std::filesystem::file_type::directory: return "it is a directory";
    default: return "it is not a regular file";
  }
}

/// Where a write to `path` lands: symlinks followed to the file they name (which may not exist yet).
std::filesystem::path followLinks(const std::filesystem::path& path) {
  std::filesystem::path p = path;
  std::error_code ec;
  for (int hops = 0; std::filesystem::is_symlink(p, ec); ++hops) {
    if (hops == 40) fail(path, std::strerror(ELOOP));
    const std::filesystem::path target = std::filesystem::read_symlink(p, ec);
    if (ec) failSystem(path, ec.value());
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  return p;
}

// Temporary files being written, removed if the process is stopped by a signal whose default is
// to end it (SIGTERM, SIGINT, SIGHUP, SIGQUIT, a file-size limit, an alarm, ...) before it renames
// them. Fixed storage: the signal handler may only unlink.
constexpr std::size_t kSlots = 8;
std::array<std::array<char, 4096>, kSlots> pendingTemps{};
std::array<std::atomic<bool>, kSlots> pendingUsed{};
std::once_flag handlersInstalled;

extern "C" void removeTempsAndStop(int signal) {
  for (std::size_t i = 0; i < kSlots; ++i) {
    if (pendingUsed[i].load()) ::unlink(pendingTemps[i].data());
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void installHandlers() {
  for (int s : {SIGTERM, SIGINT, SIGHUP, SIGQUIT, SIGXFSZ, SIGXCPU, SIGALRM, SIGUSR1, SIGUSR2, SIGPIPE}) {
    struct sigaction old {};
    // A handler someone else installed stays theirs.
    if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) std::signal(s, removeTempsAndStop);
  }
}

/// Holds `temp` in a slot while it is written; the slot is freed when done.
class PendingTemp {
 public:
  explicit PendingTemp(const std::string& temp) {
    std::call_once(handlersInstalled, installHandlers);
    if (temp.size() >= pendingTemps[0].size()) return;
    for (std::size_t i = 0; i < kSlots; ++i) {
      bool expected = false;
      if (pendingUsed[i].load() || !pendingUsed[i].compare_exchange_strong(expected, true)) continue;
      std::memcpy(pendingTemps[i].data(), temp.c_str(), temp.size() + 1);
      slot_ = static_cast<int>(i);
      return;
    }
  }
  ~PendingTemp() {
    if (slot_ >= 0) pendingUsed[static_cast<std::size_t>(slot_)].store(false);
  }
  PendingTemp(const PendingTemp&) = delete;
  PendingTemp& operator=(const PendingTemp&) = delete;

 private:
  int slot_ = -1;
};

/// Temporary files of this target an earlier run left behind (killed with SIGKILL, a power cut):
/// any older than an hour is stale.
void removeStaleTemps(const std::filesystem::path& directory, const std::string& prefix) {
  std::error_code ec;
  const auto now = std::filesystem::file_time_type::clock::now();
  for (std::filesystem::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() != prefix.size() + 6 || name.compare(0, prefix.size(), prefix) != 0) continue;
    std::error_code timeError;
    const auto written = std::filesystem::last_write_time(it->path(), timeError);
    if (!timeError && now - written > std::chrono::hours(1)) std::filesystem::remove(it->path(), timeError);
  }
}

/// The start of the names of `path`'s temporary files: ".NAME.tmp." and six random characters.
/// A name too long for that (a file name may have 255 bytes) is cut and told apart by its hash.
std::string tempPrefix(const std::filesystem::path& path) {
  constexpr std::size_t kNameMax = 255, kAdded = 1 + 5 + 6;  // ".", ".tmp.", XXXXXX
  std::string name = path.filename().string();
  if (name.size() + kAdded > kNameMax) {
    char hash[24];
    std::snprintf(hash, sizeof hash, "~%016zx", std::hash<std::string>{}(name));
    name = name.substr(0, kNameMax - kAdded - std::strlen(hash)) + hash;
  }
  return "." + name + ".tmp.";
}

/// Where a write to `requested` goes, refusing what may not be written (see writeFileAtomically).
std::filesystem::path writeTarget(const std::filesystem::path& requested) {
  if (requested.empty()) throw InvalidInput("cannot write: the output path is empty");
  std::error_code ec;
  // Only a regular file (or nothing yet) is written; a device, FIFO or socket is refused, not
  // replaced by a file. Through a symlink, the file it names is replaced.
  const auto named = std::filesystem::status(requested, ec);
  if (std::filesystem::exists(named) && !std::filesystem::is_regular_file(named)) fail(requested, kindOf(named.type()));
  const std::filesystem::path path = followLinks(requested);
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(directory, ec)) fail(requested, "no directory " + directory.string());
  return path;
}
}  // namespace

void checkWritable(const std::filesystem::path& requested) {
  const std::filesystem::path path = writeTarget(requested);
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // The one way to know a file can be made there is to make one.
  std::string probe = (directory / (tempPrefix(path) + "XXXXXX")).string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) failSystem(requested, errno);
  ::close(fd);
  ::unlink(probe.c_str());
}

void writeFileAtomically(const std::filesystem::path& requested, const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path path = writeTarget(requested);
  std::error_code ec;
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // The file replaced keeps its mode and, where the user may give it, its owner; a new file
  // gets the permissions of the umask.
  struct stat existing {};
  const bool replacing = ::stat(path.c_str(), &existing) == 0;
  const std::string prefix = tempPrefix(path);
  removeStaleTemps(directory, prefix);
  std::string temp = (directory / (prefix + "XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) failSystem(requested, errno);
  const PendingTemp pending(temp);
  auto removeTemp = [&] { std::filesystem::remove(temp, ec); };
  try {
    if (replacing) {
      ::fchmod(fd, existing.st_mode & 07777);
      if (::fchown(fd, existing.st_uid, existing.st_gid) != 0) {
        // Not allowed to give the file away: it keeps the group if it can, and the user owns it.
        (void)::fchown(fd, static_cast<uid_t>(-1), existing.st_gid);
        ::fchmod(fd, existing.st_mode & 07777);
      }
    } else {
      const mode_t mask = ::umask(0);
      ::umask(mask);
      ::fchmod(fd, 0666 & ~mask);
    }
    ::close(fd);
    {
      std::ofstream out(temp, std::ios::binary | std::ios::trunc);
      if (!out) fail(requested, "cannot open a temporary file in " + directory.string());
      write(out);
      out.flush();
      if (!out) throw IoError(requested.string() + ": cannot write (the write failed part-way; is the disk full?)");
    }
    // Flush to the disk before the rename makes the new content visible under the real name.
    const int sync = ::open(temp.c_str(), O_RDONLY);
    if (sync >= 0) {
      ::fsync(sync);
      ::close(sync);
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) failSystem(requested, errno);
  } catch (...) {
    removeTemp();
    throw;
  }
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
  writeFileAtomically(path, [&](std::ostream& out) { out << content; });
}

}  // namespace quatviz
