// atomic_file.cpp: temporary file, checked writes, fsync, close, rename.
#include "tools/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

namespace gf {

OutputError output_error(const std::filesystem::path& file, const std::string& what, int error_number) {
  std::string message = "cannot write " + file.string() + ": " + what;
  if (error_number != 0) message += std::string(": ") + std::strerror(error_number);
  return OutputError(message);
}

void write_file_atomically(const std::filesystem::path& file, std::string_view bytes) {
  static std::atomic<unsigned long> counter{0};
  std::error_code ec;
  if (file.has_parent_path()) {
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) throw output_error(file, "cannot create its folder", ec.value());
  }
  char host[256] = "host";
  ::gethostname(host, sizeof host - 1);  // truncated names stay terminated (the last byte stays 0)
  const std::filesystem::path temporary =
      file.string() + ".tmp-" + host + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw output_error(file, "cannot create " + temporary.filename().string(), errno);
  const auto fail = [&](const char* what, int error_number) {
    ::close(fd);
    ::unlink(temporary.c_str());
    return output_error(file, what, error_number);
  };
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw fail("write failed", n < 0 ? errno : EIO);
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) throw fail("fsync failed", errno);
  if (::close(fd) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    throw output_error(file, "close failed", error_number);
  }
  if (::rename(temporary.c_str(), file.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    throw output_error(file, "rename failed", error_number);
  }
}

}  // namespace gf
