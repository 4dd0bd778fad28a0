// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "commands/diagnostics.h"

#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <streambuf>
#include <unistd.h>

namespace ag_cli {

namespace {

// Unbuffered writes to a file descriptor: each line reaches the terminal when written.
class Fd_buffer : public std::streambuf
{
public:
  void set_fd(int fd) { fd_ = fd; }

protected:
  int_type overflow(int_type c) override
  {
    if(c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return write_all(&ch, 1) ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override { return write_all(s, std::size_t(n)) ? n : 0; }

private:
  bool write_all(const char* s, std::size_t n)
  {
    while(n > 0) {
      const ssize_t w = ::write(fd_, s, n);
      if(w <= 0) return false;
      s += w;
      n -= std::size_t(w);
    }
    return true;
  }
  int fd_ = 2;
};

Fd_buffer& buffer()
{
  static Fd_buffer b;
  return b;
}

} // namespace

std::ostream& diagnostics()
{
  static std::ostream os(&buffer());
  return os;
}

void silence_library_stderr()
{
  if(std::getenv("AG_CLI_LIBRARY_STDERR") != nullptr) return;
  std::fflush(stderr);
  const int saved = ::fcntl(2, F_DUPFD_CLOEXEC, 3);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if(saved < 0 || null < 0) return;  // keep descriptor 2 as it is
  if(::dup2(null, 2) < 0) return;
  ::close(null);
  buffer().set_fd(saved);
}

} // namespace ag_cli
