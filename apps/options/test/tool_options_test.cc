// parse_tool_options: what the tools' command lines rely on, each case
// with the message a user sees (stderr) and the code the tool returns.
#include "apps/options/tool_options.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace po = boost::program_options;

namespace marsim::tools {
namespace {

struct Parsed {
  int rc = 0;
  std::string err;
  po::variables_map vm;
  std::vector<std::string> rest;
};

// The options of marsim-atmosphere ask, in small: one number, one text, positional rest.
Parsed parse(std::vector<std::string> args) {
  args.insert(args.begin(), "tool");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  Parsed p;
  po::options_description opts;
  opts.add_options()("lat", po::value<std::string>())("lcm-url", po::value<std::string>())(
      "args", po::value(&p.rest));
  po::positional_options_description pos;
  pos.add("args", -1);
  testing::internal::CaptureStderr();
  p.rc = parse_tool_options(static_cast<int>(argv.size()), argv.data(), 1, "tool", opts, pos, p.vm);
  p.err = testing::internal::GetCapturedStderr();
  return p;
}

TEST(ToolOptions, TakesValuesNextOrAdjacentNegativeNumbersIncluded) {
  Parsed p = parse({"--lat", "-5", "--lcm-url=udpm://x", "a", "b"});
  EXPECT_EQ(p.rc, -1) << p.err;
  EXPECT_EQ(p.vm["lat"].as<std::string>(), "-5");
  EXPECT_EQ(p.vm["lcm-url"].as<std::string>(), "udpm://x");
  EXPECT_EQ(p.rest, (std::vector<std::string>{"a", "b"}));
  p = parse({"--lat", ""});  // an empty value is a value (the tool says it is not a number)
  EXPECT_EQ(p.rc, -1) << p.err;
  EXPECT_EQ(p.vm["lat"].as<std::string>(), "");
}

TEST(ToolOptions, NamesWhatItRefuses) {
  for (auto [args, msg] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--latt", "5"}, "tool: unknown argument --latt\n"},
           {{"--la", "5"}, "tool: unknown argument --la\n"},  // no abbreviations
           {{"-x"}, "tool: unknown argument -x\n"},         // long options only: -x is no value
           {{"a", "-l"}, "tool: unknown argument -l\n"},
           {{"--lat"}, "tool: --lat needs a value\n"},
       }) {
    const Parsed p = parse(args);
    EXPECT_EQ(p.rc, 2) << args[0];
    EXPECT_EQ(p.err, msg) << args[0];
  }
  const Parsed twice = parse({"--lat", "1", "--lat", "2"});
  EXPECT_EQ(twice.rc, 2);
  EXPECT_NE(twice.err.find("--lat"), std::string::npos) << twice.err;
}

}  // namespace
}  // namespace marsim::tools
