// The fit report as the thesis's tables 3.1 and 3.3 give it, as text and JSON.
#pragma once

#include <ostream>
#include <string>

#include "atmosphere/fit.h"

namespace marsim::atmosphere {

void print_report(std::ostream& out, const std::string& table, const FitReport& r);
void write_report_json(std::ostream& out, const std::string& table, const FitReport& r,
                       const FitOptions& opt);

}  // namespace marsim::atmosphere
