// The summaries' JSON text (summary.json, the workshop summary): nlohmann's
// layout (dump(2): two spaces a level, an array's items a line each) with
// every double in the shortest form that reads back to the same double
// (std::to_chars; nlohmann's own Grisu2 printing is sometimes a digit
// longer: 390.35202691104263 for 390.3520269110426), ".0" added to a whole
// number as nlohmann does. A non-finite double is null.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace marsim {

std::string json_text(const nlohmann::ordered_json& j);

// A double in the shortest round-trip form, as json_text writes it.
std::string shortest_number(double x);

}  // namespace marsim
