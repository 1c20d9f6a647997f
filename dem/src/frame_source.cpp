#include "frame_source.hpp"

#include "polyseg/dem/errors.hpp"
#include "polyseg/dem/reader.hpp"

namespace polyseg::dem::detail {

namespace fs = std::filesystem;

std::vector<FrameFile> collect_frame_files(const PostprocessSettings& settings) {
  std::vector<FrameFile> files;
  auto is_csv = [&](const fs::path& path) {
    if (settings.format == InputFormat::csv) return true;
    if (settings.format == InputFormat::liggghts_dump) return false;
    return path.extension() == ".csv";
  };
  for (const auto& input : settings.inputs) {
    if (fs::is_directory(input)) {
      const bool csv = settings.format == InputFormat::csv;
      for (auto& path :
           csv ? list_numbered_files(input, "", ".csv")
               : list_numbered_files(input, settings.dump_prefix, settings.dump_suffix))
        files.push_back({std::move(path), csv});
    } else if (fs::is_regular_file(input)) {
      files.push_back({input, is_csv(input)});
    } else {
      throw SettingsError("inputs: '" + input.string() + "' is neither a file nor a directory");
    }
  }
  if (files.empty())
    throw SettingsError("inputs: no particle file found (dump files are matched as '" +
                        settings.dump_prefix + "<step>" + settings.dump_suffix + "')");
  return files;
}

void for_each_frame(const std::vector<FrameFile>& files, const PostprocessSettings& settings,
                    const std::function<void(const ParticleFrame&)>& visit) {
  std::size_t csv_index = 0;
  for (const auto& file : files) {
    std::vector<ParticleFrame> frames;
    if (file.csv)
      frames.push_back(read_particle_csv(
          file.path, static_cast<double>(csv_index++) * settings.csv_frame_interval));
    else
      frames = read_liggghts_dump(file.path, settings.time_step);
    for (const auto& frame : frames)
      if (!settings.first_time || frame.time >= *settings.first_time - 1e-12) visit(frame);
  }
}

}  // namespace polyseg::dem::detail
