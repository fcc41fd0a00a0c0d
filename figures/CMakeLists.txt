# balance_figures: the one figure library (cairo): axes, line/scatter/heat-map/region layers,
# legends, tick labels, titles; PNG (through image/'s one writer), SVG and PDF. Charts of
# sim/analysis results (stability charts, sweeps). Depends on sim/ for the result types and
# on image/; no SDL or GL, so it builds with BALANCE_BUILD_UI=OFF.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-pdf cairo-ft freetype2)
add_library(balance_figures STATIC
  color.cpp
  figure.cpp
  figure_output.cpp
  grid_regions.cpp
  identify_figure.cpp
  psychometric_figure.cpp
  rt_figure.cpp
  session_figures.cpp
  time_series.cpp
  layers.cpp
  stability_figures.cpp
  text.cpp
  ticks.cpp
)
target_include_directories(balance_figures PUBLIC ${PROJECT_SOURCE_DIR})
# cairo is public: Figure::draw takes a cairo context (a caller may draw onto its own surface).
target_link_libraries(balance_figures PUBLIC balance_sim balance_image PkgConfig::CAIRO)
balance_warnings(balance_figures)
