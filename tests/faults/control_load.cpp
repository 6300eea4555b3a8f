// Test helper: hostile but legal load on a control socket, as raw request lines.
// usage: control_load hold SOCKET N
//          opens N connections and sends nothing; prints "held N", then every line the server
//          sends on any of them ("I: LINE"), until each was closed or the helper is killed
//        control_load screenshots SOCKET OUTSTANDING SECONDS
//          keeps OUTSTANDING screenshot requests in flight on one connection and reads the
//          replies steadily (16 KiB every 2 ms) for SECONDS; prints "pngs=P errors=E"
//        control_load flood SOCKET SECONDS
//          sends screenshot requests for SECONDS and never reads a reply; prints "sent=N"
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {

int connect_to(const char* path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path, sizeof address.sun_path - 1);
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0 || connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    std::perror(path);
    std::exit(1);
  }
  return fd;
}

std::string screenshot_line(unsigned long seq) {
  return "hatchlight/1 " + std::to_string(seq) + " 0 screenshot\n";
}

int hold(const char* path, int count) {
  std::vector<pollfd> fds;
  std::vector<std::string> partial(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) fds.push_back({connect_to(path), POLLIN, 0});
  std::printf("held %d\n", count);
  std::fflush(stdout);
  for (int open = count; open > 0;) {
    if (poll(fds.data(), fds.size(), -1) < 0) return 1;
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = recv(fds[i].fd, buffer, sizeof buffer, 0);
      if (n <= 0) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
        continue;
      }
      partial[i].append(buffer, static_cast<std::size_t>(n));
      for (std::size_t end; (end = partial[i].find('\n')) != std::string::npos;) {
        std::printf("%zu: %s\n", i, partial[i].substr(0, end).c_str());
        partial[i].erase(0, end + 1);
      }
      std::fflush(stdout);
    }
  }
  return 0;
}

int screenshots(const char* path, int outstanding, double seconds) {
  const int fd = connect_to(path);
  unsigned long seq = 0;
  auto request = [&] {
    const std::string line = screenshot_line(++seq);
    return send(fd, line.data(), line.size(), MSG_NOSIGNAL) == ssize_t(line.size());
  };
  for (int i = 0; i < outstanding; ++i) request();
  std::string input;
  unsigned long payload_left = 0, pngs = 0, errors = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    char buffer[16384];
    const ssize_t n = recv(fd, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n == 0) break;
    if (n < 0) continue;
    input.append(buffer, static_cast<std::size_t>(n));
    for (;;) {  // every reply answered frees a request: send the next one
      if (payload_left > 0) {
        const std::size_t taken = std::min<std::size_t>(payload_left, input.size());
        input.erase(0, taken);
        payload_left -= taken;
        if (payload_left > 0) break;
        ++pngs;
        request();
        continue;
      }
      const std::size_t newline = input.find('\n');
      if (newline == std::string::npos) break;
      const std::string line = input.substr(0, newline);
      input.erase(0, newline + 1);
      if (line.rfind("png ", 0) == 0) {
        payload_left = std::strtoul(line.c_str() + line.rfind(' ') + 1, nullptr, 10);
      } else {
        ++errors;
        request();
      }
    }
  }
  std::printf("pngs=%lu errors=%lu\n", pngs, errors);
  close(fd);
  return 0;
}

int flood(const char* path, double seconds) {
  const int fd = connect_to(path);
  unsigned long seq = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    const std::string line = screenshot_line(seq + 1);
    if (send(fd, line.data(), line.size(), MSG_NOSIGNAL | MSG_DONTWAIT) != ssize_t(line.size())) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // full, or dropped: keep on
      continue;
    }
    ++seq;
  }
  std::printf("sent=%lu\n", seq);
  close(fd);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "hold" && argc == 4) return hold(argv[2], std::atoi(argv[3]));
  if (mode == "screenshots" && argc == 5) {
    return screenshots(argv[2], std::atoi(argv[3]), std::atof(argv[4]));
  }
  if (mode == "flood" && argc == 4) return flood(argv[2], std::atof(argv[3]));
  std::fprintf(stderr,
               "usage: %s hold SOCKET N | screenshots SOCKET OUTSTANDING SECONDS | "
               "flood SOCKET SECONDS\n",
               argv[0]);
  return 2;
}
