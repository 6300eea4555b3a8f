#include "hid/hid_inputs.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hatchlight::hid {

using mapping::InputEvent;
using mapping::TimedInput;

namespace {

bool field_has_usage(const ReportField& field, ExtendedUsage usage) {
  if (field.kind != ReportKind::input || field.is_constant) return false;
  return std::any_of(field.usages.begin(), field.usages.end(), [&](const UsageRange& range) {
    return usage >= range.first && usage <= range.last;
  });
}

}  // namespace

bool declares_input_usage(const ReportDescriptor& descriptor, ExtendedUsage usage) {
  return std::any_of(descriptor.fields.begin(), descriptor.fields.end(),
                     [&](const ReportField& field) { return field_has_usage(field, usage); });
}

HidInputs::HidInputs(const ReportDescriptor& descriptor, std::vector<HidRoute> routes) {
  for (HidRoute& route : routes) {
    RouteState state{.route = std::move(route)};
    for (const ReportField& field : descriptor.fields) {
      if (!field_has_usage(field, state.route.usage)) continue;
      if (state.report_ids.empty()) {
        state.is_relative = field.is_relative;
        state.logical_minimum = field.logical_minimum;
        state.logical_maximum = field.logical_maximum;
        state.counts_per_detent = state.route.counts_per_detent > 0.0
                                      ? state.route.counts_per_detent
                                      : std::max(1.0, field.resolution_multiplier);
      }
      state.report_ids.insert(field.report_id);
    }
    routes_.push_back(std::move(state));
  }
}

std::vector<TimedInput> HidInputs::on_report(const DecodedReport& report, std::int64_t t_ns) {
  std::vector<TimedInput> out;
  for (RouteState& state : routes_) {
    if (state.report_ids.contains(report.report_id)) route_report(state, report, t_ns, out);
  }
  return out;
}

void HidInputs::route_report(RouteState& state, const DecodedReport& report, std::int64_t t_ns,
                             std::vector<TimedInput>& out) {
  const HidRoute& route = state.route;
  const bool is_button = usage_page_of(route.usage) == usage_pages::button;
  std::optional<std::int64_t> value;
  std::int64_t relative_sum = 0;
  for (const DecodedField& field : report.fields) {
    if (extended_usage(field.page, field.usage) != route.usage || field.is_null) continue;
    if (state.is_relative) {
      relative_sum += field.value;
    } else {
      value = field.value;
    }
  }
  if (state.is_relative) {
    state.pending_counts += static_cast<double>(relative_sum);
    const double detents = std::trunc(state.pending_counts / state.counts_per_detent);
    if (detents == 0.0) return;
    state.pending_counts -= detents * state.counts_per_detent;
    out.push_back({t_ns, InputEvent{.input = route.input,
                                    .kind = InputEvent::Kind::Turn,
                                    .detents = static_cast<std::int64_t>(detents)}});
    return;
  }
  // An array lists only the buttons that are down; a button missing from its report is up.
  if (!value && is_button) value = 0;
  if (!value || value == state.last) return;
  const std::optional<std::int64_t> previous = std::exchange(state.last, value);
  if (is_button) {
    const bool down = *value != 0;
    if (!previous && !down) return;  // first report, button up: nothing happened
    out.push_back(
        {t_ns, InputEvent{.input = route.input,
                          .kind = down ? InputEvent::Kind::Press : InputEvent::Kind::Release}});
  } else if (route.wrap_modulus > 0) {
    if (!previous) return;  // the first reading only sets where the counter is
    const std::int64_t m = route.wrap_modulus;
    std::int64_t delta = ((*value - *previous) % m + m) % m;  // 0..m-1
    if (delta >= (m + 1) / 2) delta -= m;                     // the shorter way round
    out.push_back(
        {t_ns, InputEvent{.input = route.input, .kind = InputEvent::Kind::Turn, .detents = delta}});
  } else {
    out.push_back({t_ns, InputEvent{.input = route.input,
                                    .kind = InputEvent::Kind::Position,
                                    .position = *value,
                                    .position_min = state.logical_minimum,
                                    .position_max = state.logical_maximum}});
  }
}

}  // namespace hatchlight::hid
