# The library: C++17, no heap, no float, no exceptions or RTTI. Consumers link
# fixshade::fixshade (add_subdirectory or find_package after cmake --install).
file(GLOB fixshade_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fixshade STATIC ${fixshade_sources})
add_library(fixshade::fixshade ALIAS fixshade)
target_include_directories(fixshade PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>)
target_compile_features(fixshade PUBLIC cxx_std_17)
target_compile_options(fixshade PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(fixshade PRIVATE $<BUILD_INTERFACE:fixshade_warnings>)
