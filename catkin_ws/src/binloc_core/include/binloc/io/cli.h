#pragma once
// The command-line tools' one argument parser (CLI11, Debian's libcli11-dev): `--help` lists
// every option with its default and then the footer (the files written, their CSV columns, the
// exit statuses); `--version` prints the package's version (package.xml, through CMake as
// BINLOC_VERSION); a bad or missing option is named on stderr with exit status 2.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

namespace binloc {
namespace cli {

/// Exit statuses of every tool.
constexpr int kOk = 0, kBadInput = 1, kBadUsage = 2;

/// The footer's lines on exit statuses, `bad_input` saying what makes the input bad.
inline std::string exitStatuses(const std::string& bad_input) {
  return "Exit status: 0 on success; 1 on bad input (" + bad_input +
         "; one line on stderr says which); 2 on bad usage (the option is named on stderr).";
}

/// --version and the defaults shown in --help: call it before adding the options.
inline void setUp(CLI::App* app, const std::string& version) {
  app->set_version_flag("--version", version);
  app->option_defaults()->always_capture_default();
}

/// One line on stderr naming what is wrong with the command line; returns kBadUsage.
inline int usageError(const CLI::App& app, const std::string& what) {
  std::cerr << app.get_name() << ": " << what << " (--help lists the options)\n";
  return kBadUsage;
}

/// Parses argv: -1 to go on, else the status to exit with (0 after --help or --version, which
/// print to stdout; kBadUsage after an error, named on stderr).
inline int parse(CLI::App* app, int argc, char** argv) {
  try {
    app->parse(argc, argv);
    return -1;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app->exit(e);  // --help, --version
    // An unknown option is the mistake to name, though CLI11 reports a missing required one first.
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const std::string name = arg.substr(0, arg.find('='));
      if (name.rfind("--", 0) == 0 && app->get_option_no_throw(name) == nullptr)
        return usageError(*app, "unknown option " + name);
    }
    return usageError(*app, e.what());
  }
}

}  // namespace cli
}  // namespace binloc
