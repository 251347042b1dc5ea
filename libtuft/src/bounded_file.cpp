//! \file bounded_file.cpp
//! Reading a file with a size limit (bounded_file.h).

#include "bounded_file.h"

#include "tuft/error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace tuft::detail {

std::string readBoundedFile(const std::string& path, std::uintmax_t limit, const char* what) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) throw InvalidInput(path + ": no such file");
  if (error) throw InvalidInput(path + ": cannot read: " + error.message());
  if (fs::is_directory(status)) throw InvalidInput(path + ": is a directory");
  // A FIFO or a device would block or never end.
  if (!fs::is_regular_file(status)) throw InvalidInput(path + ": not a regular file");

  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InvalidInput(path + ": cannot read: " + std::strerror(errno));
  const auto tooLarge = [&] {
    ::close(fd);
    throw InvalidInput(path + ": larger than " + std::to_string(limit >> 20) +
                       " MiB, too large for " + what);
  };
  struct stat info {};
  if (::fstat(fd, &info) == 0 && static_cast<std::uintmax_t>(info.st_size) > limit) tooLarge();
  std::string text;
  text.reserve(static_cast<std::size_t>(std::max<off_t>(info.st_size, 0)));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      const int readError = errno;
      ::close(fd);
      throw InvalidInput(path + ": cannot read: " + std::strerror(readError));
    }
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    if (text.size() > limit) tooLarge();
  }
  ::close(fd);
  return text;
}

} // namespace tuft::detail
