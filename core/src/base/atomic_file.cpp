// SPDX-License-Identifier: MIT
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "odomice/atomic_file.hpp"

namespace odomice {

Status write_file_atomically(const std::string& path, const std::string& contents) {
  // Same directory as the target, so rename() stays on one filesystem and is atomic.
  std::string tmp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0)
    return Error{Errc::io_error, path + ": cannot create a temporary file beside it: " +
                                     std::strerror(errno)};
  auto fail = [&](const char* what) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    return Error{Errc::io_error, path + ": " + what + ": " + std::strerror(err) +
                                     " (the previous file is unchanged)"};
  };
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail("write failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) return fail("chmod failed");
  if (::fsync(fd) != 0) return fail("fsync failed");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return Error{Errc::io_error, path + ": close failed: " + std::strerror(err)};
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return Error{Errc::io_error, path + ": rename failed: " + std::strerror(err) +
                                     " (the previous file is unchanged)"};
  }
  return {};
}

}  // namespace odomice
