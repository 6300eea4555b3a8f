#include "osc/osc_settings.h"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <algorithm>
#include <cstring>

namespace hatchlight::osc {

namespace {

using util::Range;
using util::TomlReader;

std::string address_field(const TomlReader& fields, const toml::node& node,
                          std::string_view field) {
  const std::optional<std::string> text = node.value_exact<std::string>();
  const std::string address = text ? canonical_address(*text) : std::string();
  if (address.empty()) {
    fields.fail(&node, field,
                "must be a numeric IPv4 or IPv6 address, e.g. \"127.0.0.1\" or \"::1\" (no host "
                "names: the allow-list is checked against each datagram's source address)");
  }
  return address;
}

}  // namespace

std::string canonical_address(const std::string& text) {
  char out[INET6_ADDRSTRLEN] = {};
  in_addr v4{};
  if (inet_pton(AF_INET, text.c_str(), &v4) == 1) {
    return inet_ntop(AF_INET, &v4, out, sizeof out) ? out : "";
  }
  in6_addr v6{};
  if (inet_pton(AF_INET6, text.c_str(), &v6) != 1) return {};
  if (IN6_IS_ADDR_V4MAPPED(&v6)) {
    std::memcpy(&v4, &v6.s6_addr[12], sizeof v4);
    return inet_ntop(AF_INET, &v4, out, sizeof out) ? out : "";
  }
  return inet_ntop(AF_INET6, &v6, out, sizeof out) ? out : "";
}

OscSettings read_osc_section(const TomlReader& root) {
  OscSettings settings;
  const toml::node* section_node = root.node("osc");
  if (!section_node) return settings;
  if (!section_node->is_table()) root.fail(section_node, "osc", "expected an [osc] table");
  const TomlReader fields = *root.section("osc");
  fields.boolean("enabled", settings.enabled);
  if (const toml::node* bind = fields.node("bind")) {
    settings.bind = address_field(fields, *bind, "bind");
  }
  fields.integer("port", Range<int>{1, 65535}, settings.port);
  if (const toml::node* allow = fields.node("allow")) {
    const toml::array* list = allow->as_array();
    if (!list) fields.fail(allow, "allow", "expected a list of addresses, e.g. [\"127.0.0.1\"]");
    if (list->size() > kMaxAllowedSenders) {
      fields.fail(allow, "allow", "more than " + std::to_string(kMaxAllowedSenders) + " senders");
    }
    settings.allow.clear();
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string field = "allow[" + std::to_string(i) + "]";
      std::string address = address_field(fields, *list->get(i), field);
      if (std::find(settings.allow.begin(), settings.allow.end(), address) ==
          settings.allow.end()) {
        settings.allow.push_back(std::move(address));
      }
    }
  }
  if (settings.enabled && settings.allow.empty()) {
    fields.fail(fields.node("allow"), "allow", "empty: no sender could use OSC");
  }
  fields.reject_unknown();
  return settings;
}

}  // namespace hatchlight::osc
