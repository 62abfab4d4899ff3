// zermelo-plan: the offline plan command (plan/plan_command.h), or with --missions a batch of
// plans, one shard of a missions file (plan/plan_batch.h).
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include "plan/exit_codes.h"
#include "plan/plan_batch.h"
#include "plan/plan_command.h"

namespace zermelo::plan {
namespace {

bool IsBatch(const std::vector<std::string>& args) {
  return std::ranges::any_of(args, [](const std::string& arg) {
    return arg == "--missions" || arg.starts_with("--missions=");
  });
}

int BatchMain(const std::vector<std::string>& args) {
  CLI::App app("zermelo-plan --missions: plan one shard of a missions file", "zermelo-plan");
  app.set_version_flag("--version", "zermelo-plan " ZERMELO_VERSION);
  BatchFlags flags;
  app.add_option("--missions", flags.missions_file, "the missions file (JSON)")
      ->type_name("FILE")
      ->required();
  app.add_option("--out-dir", flags.out_dir, "where each mission's ID.json goes")
      ->type_name("DIR")
      ->required();
  app.add_option("--shard-index", flags.shard_index, "this shard, 0-based")
      ->type_name("I")
      ->capture_default_str();
  app.add_option("--shard-count", flags.shard_count, "how many shards share the missions")
      ->type_name("N")
      ->capture_default_str();
  app.add_flag("--resume", flags.resume, "keep the result files that exist already");
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "zermelo-plan: " << e.what()
              << " (with --missions, the other flags go in the file's defaults)\n";
    return kExitBadArguments;
  }
  return RunBatch(flags, std::cout, std::cerr);
}

}  // namespace
}  // namespace zermelo::plan

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (zermelo::plan::IsBatch(args)) return zermelo::plan::BatchMain(args);
    return zermelo::plan::RunPlanCommand(args, std::cin, std::cout, std::cerr,
                                         isatty(STDERR_FILENO) == 1);
  } catch (const std::exception& e) {
    std::cerr << "zermelo-plan: internal error: " << e.what() << '\n';
    return zermelo::plan::kExitError;
  }
}
