#include "apps/options/tool_options.h"

#include <cstdio>
#include <vector>

namespace po = boost::program_options;

namespace marsim::tools {

int parse_tool_options(int argc, char** argv, int first, const std::string& program,
                       const po::options_description& options, const po::positional_options_description& positional,
                       po::variables_map& vm) {
  const std::vector<std::string> args(argv + first, argv + argc);
  try {
    // Long options only ("--lat -5" takes -5 as the value), no abbreviations.
    const int style = po::command_line_style::allow_long | po::command_line_style::long_allow_next |
                      po::command_line_style::long_allow_adjacent;
    const po::parsed_options parsed =
        po::command_line_parser(args).options(options).positional(positional).style(style).run();
    // With long options only, "-x" comes back positional: an option still.
    for (const po::option& o : parsed.options)
      if (o.position_key >= 0 && !o.value.empty() && o.value[0].size() > 1 && o.value[0][0] == '-') {
        std::fprintf(stderr, "%s: unknown argument %s\n", program.c_str(), o.value[0].c_str());
        return 2;
      }
    po::store(parsed, vm);
    po::notify(vm);
  } catch (const po::error& e) {
    const auto* unknown = dynamic_cast<const po::unknown_option*>(&e);
    const auto* syntax = dynamic_cast<const po::invalid_command_line_syntax*>(&e);
    if (unknown)
      std::fprintf(stderr, "%s: unknown argument %s\n", program.c_str(), unknown->get_option_name().c_str());
    else if (syntax && syntax->kind() == po::invalid_syntax::missing_parameter)
      std::fprintf(stderr, "%s: %s needs a value\n", program.c_str(), syntax->get_option_name().c_str());
    else
      std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 2;
  }
  return -1;
}

}  // namespace marsim::tools
