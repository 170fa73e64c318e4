// `poecal report`: re-draws the report of an earlier run from its result.json.
#include "commands.hpp"

#include "poecal/pipeline/report.hpp"

#include <fmt/format.h>

namespace poecal::cli {

namespace {

struct ReportArgs {
  pipeline::ReportCommandOptions options;
  std::vector<record::Reference> references;  // --reference: replace the file's
};

int run(ReportArgs& a) {
  if (!a.references.empty()) a.options.references = a.references;
  const pipeline::ReportRun run = pipeline::run_report(a.options, console_log());
  fmt::print("wrote {}/report.pdf and {} figure files\n", run.folder.string(), run.files - 1);
  return 0;
}

}  // namespace

Command add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  ReportArgs& a = *args;
  pipeline::ReportCommandOptions& o = a.options;
  CLI::App* c = app.add_subcommand("report", "Draw report.pdf and figures/*.png from a result.json");
  c->add_option("--result", o.result, "result.json written by calibrate or demo")->required()->check(CLI::ExistingFile);
  c->add_option("--out", o.out, "Output folder")->required();
  c->add_option("--dpi", o.report.dpi, "Resolution of the PNG figures")
      ->check(CLI::IsMember({150, 300}))
      ->capture_default_str();
  c->add_flag("--svg", o.report.svg, "Also write each figure as SVG");
  c->add_flag("--force", o.force, std::string(kForceHelp));
  add_reference_option(*c, a.references);
  return {c, [args] { return run(*args); }};
}

}  // namespace poecal::cli
