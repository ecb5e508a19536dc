// Writing result files all or nothing (a temporary file renamed into place), and file identity.

#include "developability/io/OutputFile.h"

#include "developability/Errors.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace developability
{

namespace
{

std::string reasonOf(int error)
{
  return std::strerror(error);
}

/// Writes all of @p bytes to the open descriptor @p fd; the errno of the first failure, or 0.
int writeAll(int fd, const std::string& bytes)
{
  const char* data = bytes.data();
  size_t left = bytes.size();
  while (left > 0)
  {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      return errno;
    }
    if (written == 0)
    {
      return EIO;
    }
    data += written;
    left -= static_cast<size_t>(written);
  }
  return 0;
}

/// The absolute form of @p path with "." and ".." removed and the links of its existing part
/// resolved (a path that cannot be resolved stays as given, made absolute).
std::filesystem::path resolved(const std::string& path)
{
  std::error_code error;
  std::filesystem::path result = std::filesystem::weakly_canonical(path, error);
  if (error)
  {
    result = std::filesystem::absolute(path, error).lexically_normal();
  }
  return result;
}

} // namespace

void writeFileAtomically(const std::string& path, const std::string& bytes)
{
  if (path.empty())
  {
    throw FileError("cannot write a file without a name");
  }
  // A symbolic link is followed, so that the file it names is replaced and the link stays.
  std::filesystem::path target = path;
  struct stat linkStatus;
  if (::lstat(path.c_str(), &linkStatus) == 0 && S_ISLNK(linkStatus.st_mode))
  {
    target = resolved(path);
  }
  struct stat status;
  const bool exists = ::stat(target.c_str(), &status) == 0;
  if (exists && S_ISDIR(status.st_mode))
  {
    throw FileError("cannot write '" + path + "': it is a directory");
  }
  if (exists && !S_ISREG(status.st_mode))
  {
    // A device or a pipe (/dev/null, /dev/stdout, a FIFO): nothing to rename, each write checked.
    const int fd = ::open(target.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0)
    {
      throw FileError("cannot open '" + path + "' for writing: " + reasonOf(errno));
    }
    const int failure = writeAll(fd, bytes);
    const int closed = ::close(fd) == 0 ? 0 : errno;
    if (failure != 0 || closed != 0)
    {
      throw FileError("cannot write '" + path + "': " + reasonOf(failure ? failure : closed));
    }
    return;
  }
  // A new file in the same directory (so that the rename is atomic), with the mode of the file it
  // replaces or the default one (0666 less the umask).
  static std::atomic<unsigned> counter{ 0 };
  const std::filesystem::path directory = target.parent_path();
  const std::string temporaryName = "." + target.filename().string() + ".tmp-" +
    std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const std::filesystem::path temporary =
    directory.empty() ? std::filesystem::path(temporaryName) : directory / temporaryName;
  const mode_t mode = exists ? (status.st_mode & 07777) : 0666;
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0)
  {
    throw FileError("cannot write '" + path + "': " + reasonOf(errno));
  }
  if (exists)
  {
    // O_CREAT applies the umask; the replaced file's own mode is what its owner chose.
    (void)::fchmod(fd, mode);
  }
  int failure = writeAll(fd, bytes);
  if (failure == 0 && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS)
  {
    failure = errno;
  }
  if (::close(fd) != 0 && failure == 0)
  {
    failure = errno;
  }
  if (failure == 0 && ::rename(temporary.c_str(), target.c_str()) != 0)
  {
    failure = errno;
  }
  if (failure != 0)
  {
    ::unlink(temporary.c_str());
    throw FileError("cannot write '" + path + "': " + reasonOf(failure) +
      (exists ? " (the file is left as it was)" : ""));
  }
}

bool sameFile(const std::string& first, const std::string& second)
{
  struct stat a;
  struct stat b;
  const bool firstExists = ::stat(first.c_str(), &a) == 0;
  const bool secondExists = ::stat(second.c_str(), &b) == 0;
  if (firstExists && secondExists)
  {
    return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
  }
  if (firstExists != secondExists)
  {
    return false;
  }
  return resolved(first) == resolved(second);
}

} // namespace developability
