// Reading the stiff/extreme suite manifest (format in stability.hpp).
#include <toml++/toml.h>
#include <set>

#include "polyseg/cases/scene_reader.hpp"
#include "polyseg/cases/stability.hpp"

namespace polyseg::cases {
namespace {

class ManifestReader {
 public:
  explicit ManifestReader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const toml::node& node, const std::string& what) const {
    std::string line =
        node.source().begin.line > 0 ? ":" + std::to_string(node.source().begin.line) : "";
    throw SceneError(file_.string() + line + ": " + what);
  }

  std::string string(const toml::table& table, const char* key, const std::string& fallback,
                     bool required, const std::string& context) const {
    const toml::node* node = table.get(key);
    if (node == nullptr) {
      if (required) fail(table, context + "key '" + key + "' is required but missing");
      return fallback;
    }
    if (!node->is_string()) fail(*node, context + "key '" + key + "' must be a string");
    return std::string(*node->value<std::string>());
  }

  std::vector<std::string> strings(const toml::table& table, const char* key,
                                   const std::string& context) const {
    std::vector<std::string> out;
    const toml::node* node = table.get(key);
    if (node == nullptr) return out;
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      fail(*node, context + "key '" + key + "' must be an array of \"section.key=value\" strings");
    }
    for (const toml::node& element : *array) {
      if (!element.is_string()) {
        fail(element, context + "key '" + key + "': every entry must be a string");
      }
      out.emplace_back(*element.value<std::string>());
    }
    return out;
  }

  long integer(const toml::table& table, const char* key, long fallback, long min, long max,
               const std::string& context) const {
    const toml::node* node = table.get(key);
    if (node == nullptr) return fallback;
    if (!node->is_integer()) fail(*node, context + "key '" + key + "' must be an integer");
    long value = static_cast<long>(*node->value<std::int64_t>());
    if (value < min || value > max) {
      fail(*node, context + "key '" + key + "' = " + std::to_string(value) + " is outside [" +
                      std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    return value;
  }

 private:
  std::filesystem::path file_;
};

}  // namespace

std::vector<StabilityCase> load_stability_suite(const std::filesystem::path& manifest) {
  toml::table root;
  try {
    root = toml::parse_file(manifest.string());
  } catch (const toml::parse_error& error) {
    throw SceneError(manifest.string() + ":" + std::to_string(error.source().begin.line) + ": " +
                     std::string(error.description()));
  }
  ManifestReader reader(manifest);
  for (auto&& [key, node] : root) {
    if (key.str() != "case") {
      reader.fail(node, "unknown key '" + std::string(key.str()) +
                            "' (a suite holds only [[case]] tables)");
    }
  }
  const toml::array* entries = root["case"].as_array();
  if (entries == nullptr || entries->empty()) {
    throw SceneError(manifest.string() + ": no [[case]] tables found");
  }
  static const std::set<std::string> allowed = {"name",    "scene",       "note",       "set",
                                                "reduced", "expect",      "message",    "start",
                                                "nodes",   "max_clipped", "known_issue"};
  std::vector<StabilityCase> cases;
  std::set<std::string> names;
  for (const toml::node& entry : *entries) {
    const toml::table* table = entry.as_table();
    if (table == nullptr) reader.fail(entry, "every 'case' must be a table ([[case]])");
    StabilityCase c;
    c.name = reader.string(*table, "name", "", true, "[[case]]: ");
    std::string context = "case '" + c.name + "': ";
    if (!names.insert(c.name).second) reader.fail(*table, context + "duplicate case name");
    for (auto&& [key, node] : *table) {
      if (!allowed.contains(std::string(key.str()))) {
        reader.fail(node, context + "unknown key '" + std::string(key.str()) +
                              "' (allowed: name, scene, note, set, reduced, expect, message, "
                              "start, nodes, max_clipped, known_issue)");
      }
    }
    c.scene_file = manifest.parent_path() / reader.string(*table, "scene", "", true, context);
    c.note = reader.string(*table, "note", "", false, context);
    c.overrides = reader.strings(*table, "set", context);
    c.reduced_overrides = reader.strings(*table, "reduced", context);
    std::string expect = reader.string(*table, "expect", "completes", false, context);
    if (expect != "completes" && expect != "refused") {
      reader.fail(*table->get("expect"),
                  context + "expect = '" + expect + "' (allowed: completes, refused)");
    }
    c.expect =
        expect == "completes" ? StabilityExpectation::completes : StabilityExpectation::refused;
    c.expected_message = reader.string(*table, "message", "", false, context);
    if (c.expect == StabilityExpectation::refused && c.expected_message.empty()) {
      reader.fail(*table, context + "expect = 'refused' needs the 'message' it must give");
    }
    std::string start = reader.string(*table, "start", "scene", false, context);
    if (start != "scene" && start != "classes") {
      reader.fail(*table->get("start"),
                  context + "start = '" + start + "' (allowed: scene, classes)");
    }
    c.start = start == "scene" ? StabilityStart::scene : StabilityStart::classes;
    c.start_nodes = static_cast<int>(reader.integer(*table, "nodes", 0, 0, 8, context));
    if (c.start == StabilityStart::scene && table->get("nodes") != nullptr) {
      reader.fail(*table->get("nodes"),
                  context + "'nodes' belongs to start = 'classes'; set psd.nodes in 'set'");
    }
    c.max_clipped = reader.integer(*table, "max_clipped", 0, 0, 1L << 40, context);
    c.known_issue = reader.string(*table, "known_issue", "", false, context);
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace polyseg::cases
