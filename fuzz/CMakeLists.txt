# SPDX-License-Identifier: MIT
# libFuzzer harnesses (clang only; top-level option FIXSHADE_FUZZ). Configure the build with
# -DFIXSHADE_SANITIZE=address,undefined so the library, host_sim and the harnesses share one
# sanitizer runtime; here the library and host_sim additionally get libFuzzer's coverage
# instrumentation, and each harness links libFuzzer's main. tools/fuzz drives the runs.
if(NOT FIXSHADE_SANITIZE MATCHES "address")
  message(WARNING "fuzz/: configure with -DFIXSHADE_SANITIZE=address,undefined (tools/fuzz does)")
endif()

foreach(lib fixshade fixshade_host)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

foreach(name raster scene obj)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE fixshade_host fixshade fixshade_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tests)
endforeach()
target_compile_definitions(fuzz_scene PRIVATE
                           FIXSHADE_FUZZ_OBJ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
