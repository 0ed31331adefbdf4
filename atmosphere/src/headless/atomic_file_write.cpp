// write_file_atomically(): the one writer behind every image, JSON and text output
// of the library and its tools. What it does with the destination:
// - a symbolic link (or a chain of them) is written through: the file it points
//   to is replaced, the link stays a link; a dangling link creates its target;
// - the temporary file goes beside that target (same directory, so the rename
//   that replaces it is atomic), never beside the link;
// - an existing read-only file is refused (no write permission for this user,
//   or no write bit at all, which root is held to as well): its mode says it is
//   not to be changed, as `cp` or a shell's `>` would find;
// - an existing file's permission bits (rwx; and, where allowed, owner and
//   group) pass to its replacement instead of the umask's defaults;
// - a directory, a FIFO, a device or a socket is refused: replacing one with a
//   regular file would destroy it, and writing into one is not atomic;
// - "-" is refused: the tools' outputs are files, not stdout.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "atmosphere/image_io.h"

namespace atmosphere {
namespace {

// Links followed before giving up (Linux's own limit, MAXSYMLINKS, is 40).
constexpr int kMaxLinkHops = 40;

std::string errno_text(int error) { return std::strerror(error); }

std::string directory_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string base_name_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The file that writing `path` changes: `path` itself, or the end of its chain of
// symbolic links (which need not exist yet). A relative link resolves against the
// directory of the link that holds it.
Result<std::string> resolve_links(const std::string& path) {
  std::string target = path;
  for (int hop = 0; hop <= kMaxLinkHops; ++hop) {
    struct stat info {};
    if (::lstat(target.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return target;
    std::vector<char> buffer(PATH_MAX + 1);
    const ssize_t n = ::readlink(target.c_str(), buffer.data(), buffer.size() - 1);
    if (n < 0) {
      return Error{"cannot write '" + path + "': cannot read the link '" + target +
                   "': " + errno_text(errno)};
    }
    const std::string link(buffer.data(), static_cast<size_t>(n));
    target = link.front() == '/' ? link : directory_of(target) + "/" + link;
  }
  return Error{"cannot write '" + path + "': more than " + std::to_string(kMaxLinkHops) +
               " symbolic links in a row (a loop?)"};
}

// "'path'" or "'path' (a link to 'target')", for messages.
std::string describe(const std::string& path, const std::string& target) {
  return "'" + path + "'" + (target == path ? "" : " (a link to '" + target + "')");
}

}  // namespace

Status write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  if (path.empty()) return Error{"cannot write a file with an empty name"};
  if (path == "-") {
    return Error{
        "cannot write '-': outputs are files, not stdout; give a file name (./- for a "
        "file named '-')"};
  }
  // Followed first, so that a link the kernel resolves itself (/dev/stdout, i.e.
  // /proc/self/fd/1, onto a pipe or a terminal) is seen for what it points to.
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
    return Error{"cannot write '" + path + "': it is " + kind_of(existing.st_mode) +
                 "; outputs are regular files, replaced whole; give a file name"};
  }
  const Result<std::string> resolved = resolve_links(path);
  if (!resolved) return Error{resolved.message()};
  const std::string& target = *resolved;
  const std::string shown = describe(path, target);

  // What is there now decides what may be replaced and the replacement's mode.
  const bool exists = ::lstat(target.c_str(), &existing) == 0;
  if (exists) {
    if (!S_ISREG(existing.st_mode)) {
      return Error{"cannot write " + shown + ": it is " + kind_of(existing.st_mode) +
                   "; outputs are regular files, replaced whole; give a file name"};
    }
    // Read-only: no write bit at all (refused for root too, as rm and vi warn
    // root of a write-protected file), or none that applies to this user.
    if ((existing.st_mode & 0222) == 0 ||
        (::access(target.c_str(), W_OK) != 0 && errno == EACCES)) {
      return Error{"cannot write " + shown +
                   ": it is read-only (no write permission), so it is left as it is; to "
                   "replace it, make it writable (chmod u+w '" +
                   target + "') or remove it"};
    }
  }

  const std::string directory = directory_of(target);
  const std::string stem = directory + "/." + base_name_of(target) + ".tmp-" +
                           std::to_string(static_cast<long>(::getpid())) + "-";
  static std::atomic<unsigned> counter{0};
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = stem + std::to_string(counter.fetch_add(1));
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int error = errno;
    struct stat info {};
    std::string why =
        "cannot create a file in the directory '" + directory + "': " + errno_text(error);
    if (::stat(directory.c_str(), &info) != 0) {
      why = "the directory '" + directory + "' does not exist";
    } else if (!S_ISDIR(info.st_mode)) {
      why = "'" + directory + "' is not a directory";
    }
    return Error{"cannot write " + shown + ": " + why};
  }

  auto fail = [&](const std::string& what, int error) -> Status {
    ::close(fd);
    ::unlink(temp.c_str());
    return Error{"cannot write " + shown + ": " + what + ": " + errno_text(error)};
  };
  if (exists) {
    // Owner and group first, best effort: only root may give a file away, and a
    // group only to one of its own. The permission bits (rwx for user, group and
    // others) are kept; set-id and sticky bits are not: they were given to other
    // contents.
    if (::fchown(fd, existing.st_uid, existing.st_gid) != 0) {
      (void)::fchown(fd, static_cast<uid_t>(-1), existing.st_gid);
    }
    if (::fchmod(fd, existing.st_mode & 0777) != 0) {
      return fail("cannot keep the file's permissions", errno);
    }
  }
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("write failed", errno);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) return fail("fsync failed", errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    return Error{"cannot write " + shown + ": close failed: " + errno_text(error)};
  }
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    return Error{"cannot write " + shown + ": " + errno_text(error)};
  }
  return Status::ok_status();
}

}  // namespace atmosphere
