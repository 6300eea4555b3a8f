// MosquittoLink in a build without libmosquitto: [mqtt] enabled = true cannot work, and says why.
#include <stdexcept>

#include "control/room/mosquitto_link.h"

namespace hatchlight::control::room {

struct MosquittoLink::Impl {};

MosquittoLink::MosquittoLink(LinkSettings) {
  throw std::runtime_error(
      "mqtt: this build has no MQTT support (libmosquitto-dev was missing when it was configured); "
      "set [mqtt] enabled = false or rebuild with libmosquitto-dev installed");
}
MosquittoLink::~MosquittoLink() = default;
void MosquittoLink::append_poll_fds(std::vector<pollfd>&) {}
std::vector<InboundMessage> MosquittoLink::service(const std::vector<pollfd>&) { return {}; }
int MosquittoLink::poll_timeout_ms() const { return -1; }
void MosquittoLink::publish_retained(const std::string&, std::string) {}
void MosquittoLink::publish_live(const std::string&, std::string) {}
void MosquittoLink::publish(const std::string&, std::string, bool) {}
bool MosquittoLink::idle() const { return true; }
bool MosquittoLink::connected() const { return false; }
const char* MosquittoLink::state_name() const { return "absent"; }
std::uint64_t MosquittoLink::reconnects() const { return 0; }
void MosquittoLink::close(const std::string&, const std::string&, std::chrono::milliseconds) {}

}  // namespace hatchlight::control::room
