#include "components/road/road_file.hpp"

#include <filesystem>

#include "components/common/config/config_error.hpp"
#include "components/road/road_yaml.hpp"

namespace leanguard::road {

Road load_road_file(const std::string& path, const OpenDriveSelection& selection,
                    LoadWarnings* warnings) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".xodr") return load_opendrive(path, selection, warnings);
  if (extension == ".yaml" || extension == ".yml") {
    if (!selection.road_ids.empty()) {
      throw config::ConfigError(path, 0, 0, "road_id", "road ids apply to OpenDRIVE files only");
    }
    return load_road_yaml(path);
  }
  throw config::ConfigError(path, 0, 0, "",
                            "unknown road file type '" + extension + "' (expected .yaml or .xodr)");
}

}  // namespace leanguard::road
