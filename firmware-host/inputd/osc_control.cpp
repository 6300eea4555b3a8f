#include "inputd/osc_control.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "osc/osc_commands.h"
#include "osc/osc_datagram.h"

namespace hatchlight::inputd {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

control::Result<std::unique_ptr<OscControl>> OscControl::open(const osc::OscSettings& settings) {
  control::Result<osc::OscSocket> socket = osc::OscSocket::open(settings.bind, settings.port);
  if (!socket) return control::Error{"osc." + socket.error().field, socket.error().message};
  spdlog::info("osc: listening on {} port {} for {}", settings.bind, socket.value().port(),
               fmt::join(settings.allow, ", "));
  return std::unique_ptr<OscControl>(new OscControl(std::move(socket).value(), settings.allow));
}

void OscControl::append_poll_fd(std::vector<pollfd>& fds) const {
  fds.push_back({socket_.fd(), POLLIN, 0});
}

void OscControl::service(const pollfd& entry, std::uint64_t now_ns, const OscDaemonHooks& hooks) {
  if ((entry.revents & POLLIN) == 0) return;
  for (std::size_t i = 0; i < kMaxOscDatagramsPerTurn; ++i) {
    // One byte over the cap, so a datagram over it is known by its length and refused.
    std::optional<osc::Datagram> datagram = socket_.receive(osc::kMaxOscDatagramBytes + 1);
    if (!datagram) return;
    handle(*datagram, now_ns, hooks);
  }
}

void OscControl::handle(const osc::Datagram& datagram, std::uint64_t now_ns,
                        const OscDaemonHooks& hooks) {
  const osc::OscSenderPolicy::Decision decision = policy_.admit(datagram.sender_address, now_ns);
  using Verdict = osc::OscSenderPolicy::Verdict;
  if (decision.verdict == Verdict::NotAllowed) {
    if (decision.first_of_run) {
      spdlog::warn("osc: {}: not on [osc] allow; its datagrams are dropped", datagram.sender);
    }
    return;
  }
  if (decision.verdict == Verdict::OverRate) {
    if (decision.first_of_run) {
      spdlog::warn("osc: {}: over {:g} messages/s; dropping until it slows down", datagram.sender,
                   osc::kOscMessagesPerSecond);
    }
    return;
  }
  // Read whole up to one byte over the cap: a longer one is refused by its real length.
  control::Result<osc::OscMessage> message =
      datagram.length > datagram.bytes.size()
          ? control::Error{"datagram", fmt::format("{} bytes; at most {} for an OSC message",
                                                   datagram.length, osc::kMaxOscDatagramBytes)}
          : osc::decode_datagram(datagram.bytes);
  if (!message) {
    refuse(datagram, "", message.error());
    return;
  }
  const std::string& address = message.value().address;
  control::Result<osc::OscCommand> command = osc::interpret(message.value());
  if (!command) {
    refuse(datagram, address, command.error());
    return;
  }
  std::visit(Overloaded{
                 [&](const osc::SetCommand& set) { hooks.assign(set.update, now_ns); },
                 [&](const osc::GetCommand& get) {
                   const std::string key(get.spec->key);
                   const std::optional<control::Value> value = hooks.value(key);
                   if (!value) {  // a fair question with no answer here: not a refusal
                     send_error(datagram, address,
                                {key,
                                 "not set by this daemon's inputs or OSC yet; the renderer's "
                                 "value: hatchlight ctl get " +
                                     key});
                     return;
                   }
                   socket_.send_to(datagram, osc::encode_datagram(
                                                 {std::string(osc::kValueAddress),
                                                  {key, osc::to_argument(*get.spec, *value)}}));
                 },
                 [&](const osc::StatusCommand&) {
                   osc::OscMessage reply{std::string(osc::kStatusAddress)};
                   for (std::string& field : hooks.status())
                     reply.arguments.push_back(std::move(field));
                   socket_.send_to(datagram, osc::encode_datagram(reply));
                 },
             },
             command.value());
}

void OscControl::refuse(const osc::Datagram& to, const std::string& address,
                        const control::Error& error) {
  ++rejected_;
  spdlog::warn("{}; nothing changed", osc::describe_rejection(to.sender, address, error));
  send_error(to, address, error);
}

void OscControl::send_error(const osc::Datagram& to, const std::string& address,
                            const control::Error& error) {
  socket_.send_to(to, osc::encode_datagram({std::string(osc::kErrorAddress),
                                            {osc::printable(address), osc::printable(error.field),
                                             osc::printable(error.message)}}));
}

}  // namespace hatchlight::inputd
