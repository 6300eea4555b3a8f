#include "osc/osc_message.h"

namespace hatchlight::osc {

char type_tag(const OscArgument& argument) {
  struct Tag {
    char operator()(std::int32_t) const { return 'i'; }
    char operator()(std::int64_t) const { return 'h'; }
    char operator()(float) const { return 'f'; }
    char operator()(double) const { return 'd'; }
    char operator()(const std::string&) const { return 's'; }
    char operator()(bool value) const { return value ? 'T' : 'F'; }
  };
  return std::visit(Tag{}, argument);
}

}  // namespace hatchlight::osc
