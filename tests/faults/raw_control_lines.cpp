// Test helper: sends each argument as one raw request line to a control socket and prints the
// reply line to each, byte for byte — what a client that skips `hatchlight ctl`'s own checks
// would send (NaN, Inf, out-of-range values).
// usage: raw_control_lines SOCKET LINE...
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SOCKET LINE...\n", argv[0]);
    return 2;
  }
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, argv[1], sizeof address.sun_path - 1);
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0 || connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    std::perror(argv[1]);
    return 1;
  }
  for (int i = 2; i < argc; ++i) {
    const std::string line = std::string(argv[i]) + "\n";
    if (write(fd, line.data(), line.size()) != ssize_t(line.size())) return 1;
    std::string reply;
    char c = 0;
    while (read(fd, &c, 1) == 1 && c != '\n') reply += c;  // one reply line per request
    std::printf("%s\n", reply.c_str());
  }
  close(fd);
  return 0;
}
