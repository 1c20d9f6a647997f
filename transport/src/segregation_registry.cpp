// The explicit factory of segregation-velocity closures: one registration line each.
#include <algorithm>

#include "plugins.hpp"

namespace polyseg::transport {

namespace {

struct Entry {
  const ClosureInfo& (*info)();
  std::unique_ptr<SegregationVelocity> (*make)(const ClosureParameters&);
};

const Entry kEntries[] = {
    {&detail::no_segregation_info, &detail::make_no_segregation},
    {&detail::marks_segregation_info, &detail::make_marks_segregation},
};

}  // namespace

std::vector<std::string> segregation_velocity_names() {
  std::vector<std::string> names;
  for (const auto& entry : kEntries) names.push_back(entry.info().name);
  return names;
}

std::vector<ClosureInfo> segregation_velocity_catalog() {
  std::vector<ClosureInfo> catalog;
  for (const auto& entry : kEntries) catalog.push_back(entry.info());
  return catalog;
}

std::unique_ptr<SegregationVelocity> make_segregation_velocity(const std::string& name,
                                                               ClosureParameters& parameters) {
  for (const auto& entry : kEntries) {
    const ClosureInfo& info = entry.info();
    if (info.name != name) continue;
    parameters.set_owner("segregation velocity '" + name + "'");
    auto closure = entry.make(parameters);
    parameters.check_all_used(info.parameter_names());
    return closure;
  }
  std::string valid;
  for (const auto& known : segregation_velocity_names())
    valid += (valid.empty() ? "" : ", ") + known;
  throw std::invalid_argument("unknown segregation velocity '" + name + "'; valid: " + valid);
}

}  // namespace polyseg::transport
