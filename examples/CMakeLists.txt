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
