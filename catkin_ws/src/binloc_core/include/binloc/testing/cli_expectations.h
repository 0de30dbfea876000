// The tests of the command-line tools (binloc/io/cli.h): a command run as a user would (its exit
// status, stdout and stderr), and the expectations every tool's command line meets.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace binloc_test {

struct CommandRun {
  int status = -1;  // the exit status; -1 when killed by a signal
  std::string out, err;
};

inline std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline CommandRun runCommand(const std::string& command) {
  const std::string stem = "/tmp/binloc_command_" + std::to_string(::getpid());
  const int rc = std::system((command + " >" + stem + ".out 2>" + stem + ".err </dev/null").c_str());
  CommandRun r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, fileText(stem + ".out"), fileText(stem + ".err")};
  std::remove((stem + ".out").c_str());
  std::remove((stem + ".err").c_str());
  return r;
}

/// --help exits 0 listing every option, `shown` (a default as "=VALUE", a column list, ...) and
/// the exit statuses.
inline void expectHelp(const std::string& exe, const std::vector<std::string>& options,
                       const std::vector<std::string>& shown) {
  const CommandRun r = runCommand(exe + " --help");
  EXPECT_EQ(r.status, 0) << exe << ": " << r.err;
  for (const std::string& option : options) EXPECT_NE(r.out.find(option), std::string::npos) << exe << " " << option;
  for (const std::string& text : shown) EXPECT_NE(r.out.find(text), std::string::npos) << exe << ":\n" << r.out;
  EXPECT_NE(r.out.find("--version"), std::string::npos) << exe;
  EXPECT_NE(r.out.find("Exit status: 0 "), std::string::npos) << exe;
}

/// --version prints the version of `package_xml`, read here from the file.
inline void expectPackageVersion(const std::string& exe, const std::string& package_xml) {
  std::smatch m;
  const std::string xml = fileText(package_xml);
  ASSERT_TRUE(std::regex_search(xml, m, std::regex("<version>([^<]+)</version>"))) << package_xml;
  const CommandRun r = runCommand(exe + " --version");
  EXPECT_EQ(r.status, 0) << exe;
  EXPECT_EQ(r.out, m[1].str() + "\n") << exe;
}

/// An unknown option exits 2, named on one line of stderr.
inline void expectUnknownOptionNamed(const std::string& exe) {
  const CommandRun r = runCommand(exe + " --no-such-option 3");
  EXPECT_EQ(r.status, 2) << exe;
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << exe << ": " << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << exe << ": one line, got " << r.err;
  EXPECT_EQ(r.out, "") << exe;
}

/// A tool and what its --help must show.
struct CliTool {
  std::string exe;
  std::vector<std::string> options;  // every option it takes
  std::vector<std::string> shown;    // defaults ("=VALUE"), the CSV headers it writes, ...
};

/// All three of the above: --help, --version of `package_xml`, an unknown option.
inline void expectStandardCommandLine(const CliTool& tool, const std::string& package_xml) {
  expectHelp(tool.exe, tool.options, tool.shown);
  expectPackageVersion(tool.exe, package_xml);
  expectUnknownOptionNamed(tool.exe);
}

}  // namespace binloc_test
