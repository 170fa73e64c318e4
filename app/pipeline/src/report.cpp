#include "poecal/pipeline/report.hpp"

#include "poecal/core/error.hpp"
#include "poecal/record/result_json.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace poecal::pipeline {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(fmt::format("cannot read '{}'", path));
  return text.str();
}

/// The renders result.json lists, read from beside it and staged in `dir` too,
/// so the new folder is complete. A render file that is gone is left out.
std::vector<reports::ReportImage> read_renders(const std::string& result_path, const record::ResultRecord& result,
                                               OutputDir& dir, const Log& log) {
  std::vector<reports::ReportImage> images;
  const std::filesystem::path folder = std::filesystem::path(result_path).parent_path();
  for (const record::RenderRecord& r : result.renders) {
    const std::filesystem::path file = folder / r.file;
    if (!std::filesystem::is_regular_file(file)) {
      log.warn(fmt::format("render '{}' listed in {} is missing", file.string(), result_path));
      continue;
    }
    const std::string png = read_text(file.string());
    dir.write(r.file, png);
    reports::ReportImage& image = images.emplace_back();
    image.title = r.title;
    image.caption = r.caption;
    image.png.assign(png.begin(), png.end());
    image.legend = r.legend;
  }
  return images;
}

}  // namespace

std::size_t write_report(OutputDir& dir, const record::ResultRecord& result,
                         const std::vector<reports::ReportImage>& images, const reports::ReportOptions& options) {
  const std::vector<reports::ReportFile> files = reports::make_report(result, images, options);
  for (const reports::ReportFile& f : files) dir.write(f.name, f.content);
  return files.size();
}

ReportRun run_report(const ReportCommandOptions& o, const Log& log) {
  std::string json = read_text(o.result);
  OutputDir dir(o.out, o.force);
  std::size_t count = 0;
  try {
    if (o.references) {
      json = record::with_references(json, *o.references, o.result);
      dir.write("result.json", json);
    }
    const record::ResultRecord result = record::parse_result(json, o.result);
    const std::vector<reports::ReportImage> images = read_renders(o.result, result, dir, log);
    count = write_report(dir, result, images, o.report);
  } catch (const record::RecordFormatError& e) {
    throw InputError(e.what());  // a bad result.json is bad input (exit code 3)
  }
  dir.commit();
  return {dir.target(), count};
}

}  // namespace poecal::pipeline
