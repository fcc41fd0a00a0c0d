# figures/: the figure library and the chart figures. The tick-label test reads the labels
# back with Debian's tesseract-ocr (scripts/deps.sh); without it the test fails and says so.
find_program(BALANCE_TESSERACT tesseract)
if(NOT BALANCE_TESSERACT)
  set(BALANCE_TESSERACT "")
endif()
balance_test(figures_test SOURCES figure_test.cpp stability_figures_test.cpp ticks_test.cpp
             identify_figure_test.cpp psychometric_figure_test.cpp
             tick_label_ocr_test.cpp LIBS balance_figures balance_image)
target_compile_definitions(figures_test PRIVATE BALANCE_TESSERACT="${BALANCE_TESSERACT}")
