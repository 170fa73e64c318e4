// The figures of the comparison report, one per page after the summary.
#pragma once

#include "compare_data.hpp"
#include "figures.hpp"

#include <vector>

namespace poecal::reports {

/// The paper's Fig. 8: calibration-set RMS per iteration, median and quartiles.
Figure compare_convergence_figure(const CompareData& c);
/// The paper's Figs. 9-10: verification RMS per method as box plots, beside
/// the nominal model and the statistical floor.
Figure compare_errors_figure(const CompareData& c);
/// Verification RMS over the trial's floor, per method.
Figure compare_floor_figure(const CompareData& c);
/// Iterations and run time per method.
Figure compare_cost_figure(const CompareData& c);
/// The settings and the table (the summary page).
Figure compare_summary_figure(const CompareData& c);

std::vector<Figure> compare_figures(const CompareData& c);

}  // namespace poecal::reports
