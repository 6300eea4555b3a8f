// Test helper: publishes the bytes of a file, exactly, retained, to one topic of a broker, and
// waits for the broker's ack. The room test uses it to send payloads no Hatchlight program
// would (garbage, oversized, out of range, the wrong command).
// usage: room_publish_raw HOST PORT TOPIC PAYLOAD_FILE [CA_FILE USERNAME PASSWORD_FILE]
#include <poll.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "control/util/monotonic_clock.h"
#include "control/room/mosquitto_link.h"

int main(int argc, char** argv) {
  using namespace hatchlight::control;
  if (argc != 5 && argc != 8) {
    std::cerr << "usage: room_publish_raw HOST PORT TOPIC PAYLOAD_FILE [CA_FILE USERNAME "
                 "PASSWORD_FILE]\n";
    return 2;
  }
  std::ifstream in(argv[4], std::ios::binary);
  const std::string payload((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  room::LinkSettings settings;
  settings.host = argv[1];
  settings.port = std::stoi(argv[2]);
  settings.client_id = "hatchlight-test-publish-raw";
  if (argc == 8) {
    settings.ca_file = argv[5];
    settings.username = argv[6];
    std::ifstream password(argv[7]);
    std::getline(password, settings.password);
  }
  room::MosquittoLink link(settings);
  link.publish_retained(argv[3], payload);
  constexpr std::uint64_t kTimeoutNs = 10'000'000'000;
  const std::uint64_t deadline = monotonic_ns() + kTimeoutNs;
  while (!(link.connected() && link.idle()) && monotonic_ns() < deadline) {
    std::vector<pollfd> fds;
    link.append_poll_fds(fds);
    poll(fds.data(), fds.size(), 50);
    link.service(fds);
  }
  if (!(link.connected() && link.idle())) {
    std::cerr << "room_publish_raw: not acknowledged within 10 s\n";
    return 1;
  }
  return 0;
}
