#pragma once
// Iteration over the frames named by PostprocessSettings::inputs (internal header).
#include <functional>

#include "polyseg/dem/postprocess.hpp"

namespace polyseg::dem::detail {

struct FrameFile {
  std::filesystem::path path;
  bool csv = false;
};

/// The input files in order; throws SettingsError when there are none.
std::vector<FrameFile> collect_frame_files(const PostprocessSettings& settings);

/// Calls `visit` for each frame in order, with its time set (dump: step * time_step; CSV
/// file k: k * csv_frame_interval), skipping frames before settings.first_time.
void for_each_frame(const std::vector<FrameFile>& files, const PostprocessSettings& settings,
                    const std::function<void(const ParticleFrame&)>& visit);

}  // namespace polyseg::dem::detail
