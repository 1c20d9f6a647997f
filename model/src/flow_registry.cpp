// The explicit factory of flow models: one registration line each.
#include "flow_plugins.hpp"
#include "polyseg/model/scene_reader.hpp"

namespace polyseg::model {

namespace {

struct Entry {
  const FlowModelInfo& (*info)();
  std::unique_ptr<FlowModel> (*make)(const FlowSetup&);
};

const Entry kEntries[] = {
    {&detail::prescribed_flow_info, &detail::make_prescribed_flow},
    {&detail::fully_developed_flow_info, &detail::make_fully_developed_flow},
    {&detail::transient_flow_info, &detail::make_transient_flow},
    {&detail::free_surface_2d_flow_info, nullptr},
};

const Entry& entry(const std::string& name) {
  for (const auto& candidate : kEntries)
    if (candidate.info().name == name) return candidate;
  std::string valid;
  for (const auto& known : flow_model_names()) valid += (valid.empty() ? "" : ", ") + known;
  throw SceneError("unknown flow model '" + name + "'; valid: " + valid);
}

}  // namespace

void FlowModel::add_rhs(std::span<const double>, std::span<const double>, std::span<double>) const {
}

FieldGradient FlowModel::face_shear_rate_gradient(std::span<const double>, int) const {
  return {};
}

FieldGradient FlowModel::cell_shear_rate_gradient(std::span<const double>, int) const {
  return {};
}

void FlowModel::add_jacobian(std::span<const double>, std::span<const double>,
                             FlowJacobianSink&) const {}

std::unique_ptr<FlowModel> make_flow_model(const FlowSetup& setup) {
  const Entry& model = entry(setup.scene.flow.type);
  if (model.make == nullptr)
    throw SceneError("flow model '" + setup.scene.flow.type +
                     "' is two-dimensional: it is not a column flow (run it with polyseg run)");
  return model.make(setup);
}

const FlowModelInfo& flow_model_info(const std::string& name) {
  return entry(name).info();
}

std::vector<FlowModelInfo> flow_model_catalog() {
  std::vector<FlowModelInfo> catalog;
  for (const auto& known : kEntries) catalog.push_back(known.info());
  return catalog;
}

std::vector<std::string> flow_model_names() {
  std::vector<std::string> names;
  for (const auto& known : kEntries) names.push_back(known.info().name);
  return names;
}

}  // namespace polyseg::model
