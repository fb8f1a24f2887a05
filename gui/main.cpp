// quatviz: the command-line interface when given a subcommand.
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && !quatviz::cli::isCommand(args[0])) {
    std::cerr << "quatviz: unknown command '" << args[0] << "' (try quatviz --help)\n";
    return quatviz::cli::kExitBadInput;
  }
  if (args.empty()) {
    std::cout << quatviz::cli::usage();
    return quatviz::cli::kExitOk;
  }
  return quatviz::cli::run(args, std::cin, std::cout, std::cerr);
}
