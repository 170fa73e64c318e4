# poecal::reports: PDF pages and PNG/SVG figures of a calibration result, drawn
# with cairo and pango. Its input is result.json's record (plus renders as PNG
# bytes), so `poecal report` and `poecal calibrate` draw from the same values.

add_library(poecal_reports
  src/axes.cpp
  src/canvas.cpp
  src/compare_data.cpp
  src/compare_figures.cpp
  src/compare_plots.cpp
  src/compare_report.cpp
  src/compare_summary.cpp
  src/dependency_versions.cpp
  src/error_field.cpp
  src/figures.cpp
  src/image_label.cpp
  src/format.cpp
  src/page_compliance.cpp
  src/page_convergence.cpp
  src/page_distributions.cpp
  src/page_identifiability.cpp
  src/page_parameters.cpp
  src/page_per_pose.cpp
  src/page_renders.cpp
  src/page_summary.cpp
  src/pdf_png_images.cpp
  src/plots.cpp
  src/report.cpp
  src/scale.cpp
  src/summary_comparison.cpp
  src/surfaces.cpp
  src/table.cpp
)
poecal_library(poecal_reports reports)
target_include_directories(poecal_reports PRIVATE src)
target_link_libraries(poecal_reports
  PUBLIC poecal::record
  PUBLIC poecal::image
  PRIVATE PkgConfig::POECAL_CAIRO fmt::fmt)
