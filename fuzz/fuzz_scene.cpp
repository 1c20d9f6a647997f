// libFuzzer harness of the scene reader: cases::load_scene on arbitrary file contents. A bad
// scene must be a SceneError (naming file, line, key); anything else escaping (another
// exception type, a crash, a sanitizer report) is a finding. The scene is written into a
// scratch folder whose psd/ links to cases/psd, so relative class-table paths resolve.
// Build and run: fuzz/run_fuzz.sh SECONDS.
#include <unistd.h>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "polyseg/cases/scene.hpp"
#include "polyseg/cases/scene_reader.hpp"

namespace {

std::filesystem::path scratch_scene() {
  namespace fs = std::filesystem;
  fs::path folder = fs::temp_directory_path() / ("polyseg_fuzz_scene_" + std::to_string(getpid()));
  fs::create_directories(folder);
  fs::path psd = folder / "psd";
  if (!fs::exists(psd))
    fs::create_directory_symlink(fs::path(POLYSEG_SOURCE_DIR) / "cases" / "psd", psd);
  return folder / "scene.toml";
}

/// True when a non-ASCII byte stands outside a comment or a basic string: toml++ 3.3.0
/// (Debian bookworm) then reaches __builtin_unreachable in is_non_ascii_horizontal_whitespace
/// (e.g. the 5-byte file "x \xc2\xa7\n"; docs/stability.md). Such inputs are skipped so
/// that the fuzzer keeps looking for other findings.
bool reaches_known_toml_unreachable(const std::uint8_t* data, std::size_t size) {
  bool in_string = false, in_comment = false;
  for (std::size_t i = 0; i < size; ++i) {
    const std::uint8_t c = data[i];
    if (c == '\n') {
      in_string = in_comment = false;
    } else if (in_comment) {
      continue;
    } else if (c == '"' || c == '\'') {
      in_string = !in_string;
    } else if (c == '#' && !in_string) {
      in_comment = true;
    } else if (c >= 0x80 && !in_string) {
      return true;
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (reaches_known_toml_unreachable(data, size)) return 0;
  static const std::filesystem::path file = scratch_scene();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    polyseg::cases::Scene scene = polyseg::cases::load_scene(file);
    (void)scene;
  } catch (const polyseg::cases::SceneError&) {
    // the documented outcome of a bad scene
  }
  return 0;
}
