# image/: the one PNG writer and reader.
balance_test(image_png_io_test SOURCES png_io_test.cpp LIBS balance_image)
target_compile_definitions(image_png_io_test PRIVATE
  BALANCE_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/ui/golden")
