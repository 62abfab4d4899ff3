#include "client/output_files.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "client/shown_text.h"
#include "mission_cli/usage_error.h"

namespace zermelo::client {

using mission_cli::UsageError;

namespace {

namespace v1 = zermelo::v1;

void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << content;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string Directory(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace

bool WritesStandardOutput(const OutputFlags& outputs) {
  return std::ranges::any_of(
      mission_cli::ExportTargets(outputs),
      [](const mission_cli::ExportTarget& target) { return target.path == kStandardStream; });
}

void CheckStandardOutput(const OutputFlags& outputs, const std::string& document_flag) {
  std::string taken;  // the flag that has standard output
  for (const mission_cli::ExportTarget& target : mission_cli::ExportTargets(outputs)) {
    if (target.path != kStandardStream) continue;
    if (!taken.empty()) {
      throw UsageError(target.flag + ": standard output (-) is " + taken +
                       "'s already; give a file name");
    }
    taken = target.flag;
  }
  if (!document_flag.empty() && !taken.empty()) {
    throw UsageError(document_flag + ": standard output is " + taken + "'s file (" + taken + " -)");
  }
}

std::vector<std::string> WriteExports(const v1::PlanResult& result, const OutputFlags& outputs,
                                      std::ostream& standard_output) {
  std::vector<std::string> written;
  for (const auto& [format, flag, path] : mission_cli::ExportTargets(outputs)) {
    std::vector<const v1::ExportedFile*> files;
    for (const v1::ExportedFile& file : result.exports()) {
      if (file.format() == format) files.push_back(&file);
    }
    if (files.empty()) {
      throw std::runtime_error("the server returned no " + v1::ExportFormat_Name(format) +
                               " file for " + path);
    }
    if (path == kStandardStream) {
      if (files.size() > 1) {
        throw std::runtime_error(flag + " -: the plan needs " + std::to_string(files.size()) +
                                 " files; give a file name to write them beside");
      }
      standard_output << files.front()->content();
      standard_output.flush();
      written.emplace_back("standard output");
      continue;
    }
    if (files.size() == 1) {
      WriteFile(path, files.front()->content());
      written.push_back(path);
      continue;
    }
    for (const v1::ExportedFile* file : files) {
      const std::string& name = file->file_name();
      // Beside the user's file, under a name the user can see: no path, no hidden file, nothing
      // that is not printable (the caller shows the message escaped).
      if (name.empty() || name.find('/') != std::string::npos || name.front() == '.' ||
          Shown(name) != name) {
        throw std::runtime_error("the server named a goto file " + std::string("'") + name +
                                 "', which is not a plain file name");
      }
      const std::string beside = Directory(path) + name;
      WriteFile(beside, file->content());
      written.push_back(beside);
    }
  }
  return written;
}

}  // namespace zermelo::client
