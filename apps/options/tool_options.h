// The command line of the tools that take a mode first (marsim-atmosphere
// fit/query/ask, marsim-log): Boost.Program_options as the processes use it
// (lockstep/process_options.h), with the tools' own messages: an unknown
// option is "PROGRAM: unknown argument X", an option without its value
// "PROGRAM: X needs a value", anything else the library's words; all exit 2.
#pragma once

#include <boost/program_options.hpp>
#include <string>

namespace marsim::tools {

// Parses argv[first..] against `options` and `positional` into `vm` (give
// the positional arguments one vector option, -1, and check their count:
// the library does not name the one too many).
// Returns -1 to go on, else 2 (the message printed on stderr).
int parse_tool_options(int argc, char** argv, int first, const std::string& program,
                       const boost::program_options::options_description& options,
                       const boost::program_options::positional_options_description& positional,
                       boost::program_options::variables_map& vm);

}  // namespace marsim::tools
