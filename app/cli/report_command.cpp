// `poecal report`: re-draws the report of an earlier run from its result.json.
#include "commands.hpp"
#include "output.hpp"
#include "output_folder.hpp"
#include "report_output.hpp"
#include "reference_option.hpp"

#include "poecal/core/error.hpp"
#include "poecal/record/result_json.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace poecal::app {

std::size_t write_report(OutputDir& dir, const record::ResultRecord& result, const std::vector<reports::ReportImage>& images,
                         const reports::ReportOptions& options) {
  const std::vector<reports::ReportFile> files = reports::make_report(result, images, options);
  for (const reports::ReportFile& f : files) dir.write(f.name, f.content);
  return files.size();
}

void add_report_command(CLI::App& app, ReportCommandOptions& o) {
  CLI::App* c = app.add_subcommand("report", "Draw report.pdf and figures/*.png from a result.json");
  c->add_option("--result", o.result, "result.json written by calibrate or demo")->required()->check(CLI::ExistingFile);
  c->add_option("--out", o.out, "Output folder")->required();
  c->add_option("--dpi", o.dpi, "Resolution of the PNG figures")->check(CLI::IsMember({150, 300}))->capture_default_str();
  c->add_flag("--svg", o.svg, "Also write each figure as SVG");
  c->add_flag("--force", o.force, std::string(kForceHelp));
  add_reference_option(*c, o.references);
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(fmt::format("cannot read '{}'", path));
  return text.str();
}

}  // namespace

/// The renders result.json lists, read from beside it and staged in `dir` too,
/// so the new folder is complete. A render file that is gone is left out.
std::vector<reports::ReportImage> read_renders(const std::string& result_path, const record::ResultRecord& result,
                                               OutputDir& dir) {
  std::vector<reports::ReportImage> images;
  const std::filesystem::path folder = std::filesystem::path(result_path).parent_path();
  for (const record::RenderRecord& r : result.renders) {
    const std::filesystem::path file = folder / r.file;
    if (!std::filesystem::is_regular_file(file)) {
      fmt::print(stderr, "poecal: warning: render '{}' listed in {} is missing\n", file.string(), result_path);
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

int run_report(const ReportCommandOptions& o) {
  std::string json = read_text(o.result);
  OutputDir dir(o.out, o.force);
  // New references replace the file's; the amended result.json goes beside
  // the report, so that the report's numbers are those of a result.json.
  std::size_t count = 0;
  try {
    if (!o.references.empty()) {
      json = record::with_references(json, parse_references(o.references), o.result);
      dir.write("result.json", json);
    }
    const record::ResultRecord result = record::parse_result(json, o.result);
    const std::vector<reports::ReportImage> images = read_renders(o.result, result, dir);
    count = write_report(dir, result, images, {.dpi = o.dpi, .png = true, .svg = o.svg});
  } catch (const record::RecordFormatError& e) {
    throw InputError(e.what());  // a bad result.json is bad input (exit code 3)
  }
  dir.commit();
  fmt::print("wrote {}/report.pdf and {} figure files\n", dir.target().string(), count - 1);
  return 0;
}

}  // namespace poecal::app
