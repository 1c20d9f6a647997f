// The explicit factory of diffusivity closures: one registration line each.
#include "plugins.hpp"

namespace polyseg::transport {

namespace {

struct Entry {
  const ClosureInfo& (*info)();
  std::unique_ptr<Diffusivity> (*make)(const ClosureParameters&);
};

const Entry kEntries[] = {
    {&detail::no_diffusivity_info, &detail::make_no_diffusivity},
    {&detail::constant_diffusivity_info, &detail::make_constant_diffusivity},
    {&detail::shear_diffusivity_info, &detail::make_shear_diffusivity},
};

}  // namespace

std::vector<std::string> diffusivity_names() {
  std::vector<std::string> names;
  for (const auto& entry : kEntries) names.push_back(entry.info().name);
  return names;
}

std::vector<ClosureInfo> diffusivity_catalog() {
  std::vector<ClosureInfo> catalog;
  for (const auto& entry : kEntries) catalog.push_back(entry.info());
  return catalog;
}

std::unique_ptr<Diffusivity> make_diffusivity(const std::string& name,
                                              ClosureParameters& parameters) {
  for (const auto& entry : kEntries) {
    const ClosureInfo& info = entry.info();
    if (info.name != name) continue;
    parameters.set_owner("diffusivity '" + name + "'");
    auto closure = entry.make(parameters);
    parameters.check_all_used(info.parameter_names());
    return closure;
  }
  std::string valid;
  for (const auto& known : diffusivity_names()) valid += (valid.empty() ? "" : ", ") + known;
  throw std::invalid_argument("unknown diffusivity '" + name + "'; valid: " + valid);
}

}  // namespace polyseg::transport
