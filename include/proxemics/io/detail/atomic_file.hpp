#pragma once
/// @file
/// @brief Files that hold learned data (POSIX): a durable atomic replace under an advisory lock,
/// and a read that tells "does not exist" apart from every other failure (docs/formats.md,
/// "Durability").

#include <proxemics/io/error.hpp>

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace proxemics::io::detail {

inline std::string errno_text(int e) { return std::strerror(e); }

/// A file descriptor closed on destruction (close errors of a read-only or already synced file
/// cannot lose data).
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  /// Closes now and reports the error (a write's last chance to fail).
  int close() {
    const int fd = fd_;
    fd_ = -1;
    return fd < 0 ? 0 : ::close(fd);
  }

 private:
  int fd_;
};

/// @brief The file a path names once symlinks are followed (the path itself if it is not a
/// symlink; a dangling link gives the file it points to, which a save creates). At most 40 links.
inline std::string resolve_links(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX) + 1);
    const ssize_t n = ::readlink(p.c_str(), buf.data(), buf.size());
    if (n < 0) throw Error(path, "", "cannot read the symlink " + p + ": " + errno_text(errno));
    std::string target(buf.data(), static_cast<std::size_t>(n));
    if (!target.empty() && target[0] != '/') {
      const auto slash = p.rfind('/');
      if (slash != std::string::npos) target = p.substr(0, slash + 1) + target;
    }
    p = target;
  }
  throw Error(path, "", "too many levels of symlinks");
}

/// The directory part of a path ("." for a bare name) and the name part.
inline std::pair<std::string, std::string> split_path(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return {".", path};
  return {slash == 0 ? "/" : path.substr(0, slash), path.substr(slash + 1)};
}

/// @brief The whole file as text, or nothing if `path` does not exist (ENOENT, also for a
/// dangling symlink). Every other failure (permissions, a directory, EIO, a file above `cap`
/// bytes) is an io::Error naming the file. Never writes.
inline std::optional<std::string> read_if_exists(const std::string& path, std::size_t cap) {
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) {
    const int e = errno;
    if (e == ENOENT) return std::nullopt;
    throw Error(path, "", "cannot open: " + errno_text(e));
  }
  struct stat st;
  if (::fstat(fd.get(), &st) != 0) throw Error(path, "", "cannot stat: " + errno_text(errno));
  if (S_ISDIR(st.st_mode)) throw Error(path, "", "is a directory, not a file");
  if (static_cast<unsigned long long>(st.st_size) > cap)
    throw Error(path, "", "larger than the limit of " + std::to_string(cap) + " bytes");
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path, "", "cannot read: " + errno_text(errno));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > cap)
      throw Error(path, "", "larger than the limit of " + std::to_string(cap) + " bytes");
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

/// @brief Writes `content` to `path` so that a crash or power cut leaves the old file or the new
/// one, whole:
/// - symlinks are followed: the file they point to is replaced, the links stay;
/// - an advisory lock (flock on `<file>.lock` beside it, which stays) is held for the whole
///   replace, so two writers in any processes take turns (the second waits) and never corrupt
///   or lose the file; readers need no lock;
/// - a temporary file made uniquely in the same directory (mkstemp, `.<name>.tmp.XXXXXX`) is
///   written (every write checked), given the old file's mode (a new file: 0600, owner only: it
///   holds data about people) and owner where allowed, fsync'd, closed, renamed over the file,
///   and the directory fsync'd so that the new name survives a power cut;
/// - temporary files a killed writer left are removed (under the lock only writers make them).
/// On failure the temporary file is removed, the old file is untouched and io::Error names the
/// file and the step (a failure of the last step, the directory's fsync, comes after the rename).
inline void write_atomically(const std::string& path, const std::string& content) {
  const std::string file = resolve_links(path);
  const auto [dir, name] = split_path(file);
  if (name.empty()) throw Error(path, "", "names a directory, not a file");
  const auto fail = [&](const std::string& what, int e) {
    throw Error(path, "", what + ": " + errno_text(e));
  };

  const std::string lock_path = file + ".lock";
  Fd lock(::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600));
  if (lock.get() < 0) fail("cannot create the lock file " + lock_path, errno);
  while (::flock(lock.get(), LOCK_EX) != 0)
    if (errno != EINTR) fail("cannot lock " + lock_path, errno);

  // Leftovers of a writer killed mid-save (only a lock holder makes them).
  const std::string prefix = "." + name + ".tmp.";
  if (DIR* d = ::opendir(dir.c_str())) {
    std::vector<std::string> stale;
    while (const dirent* entry = ::readdir(d))
      if (std::strncmp(entry->d_name, prefix.c_str(), prefix.size()) == 0)
        stale.push_back(dir + "/" + entry->d_name);
    ::closedir(d);
    for (const std::string& s : stale) ::unlink(s.c_str());
  }

  std::string tmp = dir + "/" + prefix + "XXXXXX";
  Fd out(::mkstemp(&tmp[0]));
  if (out.get() < 0) fail("cannot create a temporary file in " + dir, errno);
  const auto fail_tmp = [&](const std::string& what, int e) {
    out.close();
    ::unlink(tmp.c_str());
    fail(what + " " + tmp, e);
  };
  struct stat old;
  if (::stat(file.c_str(), &old) == 0) {
    if (::fchmod(out.get(), old.st_mode & 07777) != 0) fail_tmp("cannot set the mode of", errno);
    if ((old.st_uid != ::geteuid() || old.st_gid != ::getegid()) &&
        ::fchown(out.get(), old.st_uid, old.st_gid) != 0 && errno != EPERM)
      fail_tmp("cannot set the owner of", errno);
  }
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(out.get(), content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_tmp("cannot write", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(out.get()) != 0) fail_tmp("cannot sync", errno);
  if (out.close() != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    fail("cannot close " + tmp, e);
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    fail("cannot rename " + tmp + " over it", e);
  }
  Fd d(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (d.get() < 0 || ::fsync(d.get()) != 0)
    fail("replaced, but cannot sync the directory " + dir, errno);
}

}  // namespace proxemics::io::detail
