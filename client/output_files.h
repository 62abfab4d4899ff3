// The files a plan is written as: which exports the output flags ask the server for, and writing
// what it returns. Several Slocum goto files (a plan longer than one file holds) are written
// beside -o's path under the server's names.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "mission_cli/mission_flags.h"
#include "zermelo/v1/mission.pb.h"

namespace zermelo::client {

using mission_cli::kStandardStream;
using mission_cli::OutputFlags;

// One export format per set output flag (mission_cli/mission_flags.h).
using mission_cli::RequestedExports;

// Whether an output flag is "-" (standard output).
bool WritesStandardOutput(const OutputFlags& outputs);

// UsageError naming the flag when two outputs are "-", or one is and `document_flag` (such as
// "--json"; empty for none) asks for a document on standard output too.
void CheckStandardOutput(const OutputFlags& outputs, const std::string& document_flag);

// Writes the result's exports to the paths the flags give and returns the paths written, in
// the order written ("standard output" for "-"). One goto file goes to -o's path; several go
// into -o's directory under the server's file names (a name with a directory part or ".." is
// refused; with "-", several files are an error). Throws std::runtime_error naming the path
// when a file cannot be written, or when an asked-for export is missing from the result.
std::vector<std::string> WriteExports(const zermelo::v1::PlanResult& result,
                                      const OutputFlags& outputs, std::ostream& standard_output);

}  // namespace zermelo::client
