#include "client/output_files.h"

#include <fstream>
#include <stdexcept>
#include <utility>

#include "client/shown_text.h"

namespace zermelo::client {
namespace {

namespace v1 = zermelo::v1;

// (format, path) for each set flag.
std::vector<std::pair<v1::ExportFormat, std::string>> Targets(const OutputFlags& outputs) {
  std::vector<std::pair<v1::ExportFormat, std::string>> targets;
  const std::vector<std::pair<v1::ExportFormat, const std::string*>> all = {
      {v1::EXPORT_FORMAT_SLOCUM_GOTO, &outputs.goto_file},
      {v1::EXPORT_FORMAT_GEOJSON, &outputs.geojson},
      {v1::EXPORT_FORMAT_KML, &outputs.kml},
      {v1::EXPORT_FORMAT_GPX, &outputs.gpx},
      {v1::EXPORT_FORMAT_CSV, &outputs.csv},
      {v1::EXPORT_FORMAT_SEAGLIDER_TARGETS, &outputs.targets},
      {v1::EXPORT_FORMAT_SVG, &outputs.svg}};
  for (const auto& [format, path] : all) {
    if (!path->empty()) targets.emplace_back(format, *path);
  }
  return targets;
}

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

std::vector<v1::ExportFormat> RequestedExports(const OutputFlags& outputs) {
  std::vector<v1::ExportFormat> formats;
  for (const auto& target : Targets(outputs)) formats.push_back(target.first);
  return formats;
}

std::vector<std::string> WriteExports(const v1::PlanResult& result, const OutputFlags& outputs) {
  std::vector<std::string> written;
  for (const auto& [format, path] : Targets(outputs)) {
    std::vector<const v1::ExportedFile*> files;
    for (const v1::ExportedFile& file : result.exports()) {
      if (file.format() == format) files.push_back(&file);
    }
    if (files.empty()) {
      throw std::runtime_error("the server returned no " + v1::ExportFormat_Name(format) +
                               " file for " + path);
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
