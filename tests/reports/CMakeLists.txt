# The report library: the plotting layer (through its
# internal headers, to check pixel positions), and whole reports checked with
# pdftotext (poppler-utils).
find_program(POECAL_PDFTOTEXT pdftotext REQUIRED)
poecal_add_test(reports_tests
  SOURCES
    test_plots.cpp
    test_report.cpp
    test_compare_report.cpp
    test_format.cpp
    test_pdf_png_images.cpp
  LIBS poecal::reports poecal::image PkgConfig::POECAL_CAIRO fmt::fmt)
target_include_directories(reports_tests PRIVATE ${PROJECT_SOURCE_DIR}/reports/src)
target_compile_definitions(reports_tests PRIVATE POECAL_PDFTOTEXT="${POECAL_PDFTOTEXT}")
