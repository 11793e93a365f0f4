# SPDX-License-Identifier: MIT
# The README's example, built with the strict warnings and run as a test; a second test
# checks that the README quotes this file verbatim.
add_executable(hello_sphere hello_sphere.cpp)
target_link_libraries(hello_sphere PRIVATE fixshade fixshade_warnings)
add_test(NAME example.hello_sphere COMMAND hello_sphere)
add_test(NAME example.readme_quotes_it
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DSNIPPET=${CMAKE_CURRENT_SOURCE_DIR}/hello_sphere.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.cmake)
# The board examples' measured frames (examples/README.md) are the ones docs/firmware.md's
# generated report has: ./tools/firmware-report --update-docs writes both.
add_test(NAME example.reports_in_sync
         COMMAND ${CMAKE_COMMAND} -DEXAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/README.md
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/firmware.md -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report_blocks.cmake)

# The ST7789 / ILI9341 driver (examples/st7789) against a model of the panel, on the host. The
# board examples (examples/<board>/app.cpp) are built for their cores and run under QEMU by the
# firmware build (firmware/programs/programs.cmake).
add_library(fixshade_example_display STATIC st7789/st7789.cpp st7789/spi_capture.cpp)
target_include_directories(fixshade_example_display PUBLIC st7789 common)
target_link_libraries(fixshade_example_display PUBLIC fixshade PRIVATE fixshade_warnings)
add_executable(test_st7789 st7789/test_st7789.cpp)
target_link_libraries(test_st7789 PRIVATE fixshade_example_display fixshade_test_main fixshade_warnings)
add_test(NAME example.st7789 COMMAND test_st7789)

# The README's banded example: the benchmark frame streamed in bands (stream.hpp), which must
# equal a full-frame render (the program's exit status); and the README quotes it verbatim.
add_executable(hello_bands hello_bands.cpp)
target_link_libraries(hello_bands PRIVATE fixshade fixshade_warnings)
add_test(NAME example.hello_bands COMMAND hello_bands)
add_test(NAME example.readme_quotes_hello_bands
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DSNIPPET=${CMAKE_CURRENT_SOURCE_DIR}/hello_bands.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.cmake)
