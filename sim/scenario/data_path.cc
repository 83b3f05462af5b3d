#include "sim/scenario/data_path.h"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace marsim {

std::vector<std::string> data_dirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("MARSIM_DATA_DIR"); env && *env) dirs.push_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "share/marsim/data").string());
#ifdef MARSIM_INSTALLED_DATA_DIR
  dirs.push_back(MARSIM_INSTALLED_DATA_DIR);
#endif
#ifdef MARSIM_SOURCE_DATA_DIR
  dirs.push_back(MARSIM_SOURCE_DATA_DIR);
#endif
  return dirs;
}

std::optional<std::string> resolve_data_path(const std::string& path, const std::string& scenario_path,
                                             std::vector<std::string>* tried) {
  const fs::path p(path);
  std::vector<fs::path> candidates;
  if (p.is_absolute()) {
    candidates.push_back(p);
  } else {
    candidates.push_back(fs::path(scenario_path).parent_path() / p);
    // The part under the path's last "data" folder, and the path as written.
    fs::path under_data;
    for (const auto& part : p) under_data = part == "data" ? fs::path() : under_data / part;
    for (const std::string& dir : data_dirs()) {
      if (under_data != p && !under_data.empty()) candidates.push_back(fs::path(dir) / under_data);
      candidates.push_back(fs::path(dir) / p);
    }
  }
  for (const fs::path& c : candidates) {
    const std::string file = c.lexically_normal().string();
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) return file;
    if (tried) tried->push_back(file);
  }
  return std::nullopt;
}

}  // namespace marsim
