# Host simulator: scene loading (JSON, OBJ/MTL, primitives), quantisation into the
# library's types, the double reference and the reports. Everything but main.cpp goes
# into fixshade_host, which the tests and tools link; main.cpp is the fixshade_sim CLI.
find_package(nlohmann_json REQUIRED)

file(GLOB fixshade_host_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM fixshade_host_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(fixshade_host STATIC ${fixshade_host_sources})
target_include_directories(fixshade_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# tinyobjloader is used header-only (/usr/include/tiny_obj_loader.h, Debian
# libtinyobjloader-dev): obj_load.cpp defines TINYOBJLOADER_IMPLEMENTATION, so the parser is
# compiled with our flags and sanitizers rather than taken from the shared library.
target_link_libraries(fixshade_host PUBLIC fixshade nlohmann_json::nlohmann_json
                      PRIVATE fixshade_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(fixshade_sim main.cpp)
  target_link_libraries(fixshade_sim PRIVATE fixshade_host fixshade_warnings)
endif()
