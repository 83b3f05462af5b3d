// Where a data file a scenario names (an atmosphere table) is. A relative
// path is looked for beside the scenario file first, then in the data
// folders: $MARSIM_DATA_DIR, the installed data folder beside the running
// executable (<prefix>/bin/../share/marsim/data), the configured install
// prefix's, and the source tree's data/. In a data folder the path's part
// after its last "data" component is looked up (../data/mars-gram/x.txt ->
// mars-gram/x.txt), and the path as written. docs/scenarios.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace marsim {

// The data folders, in the order they are searched.
std::vector<std::string> data_dirs();

// The first existing file for `path` as written in `scenario_path`; none:
// nullopt, with every place looked at in *tried.
std::optional<std::string> resolve_data_path(const std::string& path, const std::string& scenario_path,
                                             std::vector<std::string>* tried);

}  // namespace marsim
