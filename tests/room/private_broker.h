#pragma once
// A real, private Mosquitto broker for the room's tests: a free loopback port, its own config
// in a temp dir, started and killed by the test. available() is false without the binary.
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace hatchlight::control::room {

inline constexpr std::uint64_t kPatienceNs = 20'000'000'000;  // generous: a loaded CI machine

inline std::string broker_binary() {
  for (const char* path :
       {"/usr/sbin/mosquitto", "/usr/bin/mosquitto", "/usr/local/sbin/mosquitto"}) {
    if (access(path, X_OK) == 0) return path;
  }
  return "";
}

inline int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(fd);
  return ntohs(address.sin_port);
}

class PrivateBroker {
 public:
  PrivateBroker() : binary_(broker_binary()), port_(free_port()) {
    char pattern[] = "/tmp/hatchlight-broker-XXXXXX";
    dir_ = mkdtemp(pattern);
    std::ofstream config(dir_ + "/mosquitto.conf");
    config << "listener " << port_ << " 127.0.0.1\nallow_anonymous true\n";
    // Started as root, mosquitto would drop to user mosquitto, which cannot read our temp dir.
    if (getuid() == 0) config << "user root\n";
  }
  ~PrivateBroker() {
    stop();
    std::filesystem::remove_all(dir_);
  }
  bool available() const { return !binary_.empty(); }
  int port() const { return port_; }
  void start() {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string log = dir_ + "/broker.log";
      freopen(log.c_str(), "a", stdout);
      freopen(log.c_str(), "a", stderr);
      const std::string config = dir_ + "/mosquitto.conf";
      execl(binary_.c_str(), binary_.c_str(), "-c", config.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  std::string binary_;
  int port_;
  std::string dir_;
  pid_t pid_ = -1;
};

}  // namespace hatchlight::control::room
