// The explicit factory of advection schemes: one registration line each.
#include "plugins.hpp"

namespace polyseg::transport {

namespace {

using Maker = std::unique_ptr<AdvectionScheme> (*)();

const Maker kSchemes[] = {
    &detail::make_upwind_scheme,
    &detail::make_van_leer_scheme,
    &detail::make_minmod_scheme,
};

}  // namespace

std::vector<SchemeInfo> advection_scheme_catalog() {
  std::vector<SchemeInfo> catalog;
  for (const auto make : kSchemes) catalog.push_back(make()->info());
  return catalog;
}

std::vector<std::string> advection_scheme_names() {
  std::vector<std::string> names;
  for (const auto& info : advection_scheme_catalog()) names.push_back(info.name);
  return names;
}

std::unique_ptr<AdvectionScheme> make_advection_scheme(const std::string& name) {
  for (const auto make : kSchemes) {
    auto scheme = make();
    if (scheme->info().name == name) return scheme;
  }
  std::string valid;
  for (const auto& known : advection_scheme_names()) valid += (valid.empty() ? "" : ", ") + known;
  throw std::invalid_argument("unknown advection scheme '" + name + "'; valid: " + valid);
}

}  // namespace polyseg::transport
