# balance_image: the RGBA image buffer and the one PNG writer/reader (libpng). Below ui/
# (frames, screenshots, golden images) and figures/ (charts), so both share one writer
# without figures/ needing SDL/GL or ui/ needing cairo.
find_package(PNG REQUIRED)
add_library(balance_image STATIC png_io.cpp)
target_include_directories(balance_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(balance_image PRIVATE PNG::PNG)
balance_warnings(balance_image)
