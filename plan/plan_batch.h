// Batch planning: the missions of a missions file (plan/missions_file.h) that one shard owns,
// each planned as its own zermelo-plan run, each result written as <out_dir>/<id>.json. Shards
// let a Kubernetes Indexed Job split a fleet's missions or a long sweep across pods
// (--shard-index $JOB_COMPLETION_INDEX --shard-count N).
#pragma once

#include <cstddef>
#include <ostream>
#include <string>

namespace zermelo::plan {

struct BatchFlags {
  std::string missions_file;
  std::string out_dir;
  std::size_t shard_index = 0;
  std::size_t shard_count = 1;
  bool resume = false;  // keep the result files already written (a restarted pod)
};

// Plans the shard's missions in file order. Each result file is
//   {"id", "shard_index", "shard_count", "exit_code", "plan": the --json plan or null,
//    "error": the error line or null}
// written to a temporary name and renamed, so a file that exists is complete. Prints one line
// per mission on `out`, and problems with the batch itself on `err`.
// Exit code: 0 when every mission has a plan (reached, approximate, unreachable or stopped: see
// each file's exit_code); 2 when the flags or the missions file are bad, or any mission's arguments
// are (retrying cannot help); 1 when a result could not be written or a plan failed internally.
int RunBatch(const BatchFlags& flags, std::ostream& out, std::ostream& err);

}  // namespace zermelo::plan
