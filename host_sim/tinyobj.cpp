// SPDX-License-Identifier: MIT
// host_sim/tinyobj.cpp — tinyobjloader's implementation (Debian libtinyobjloader-dev is
// header-only), compiled once, here, with the flag host_sim/CMakeLists.txt gives this file:
// -fwrapv. The parser adds an exponent's digits into an int and checks for overflow one digit
// too late ("1e2147483648" overflows, undefined behaviour that UBSan reports); with -fwrapv the
// sum wraps, a defined reading that the loader then checks like any other value
// (docs/scene-format.md, "OBJ and MTL").
#define TINYOBJLOADER_IMPLEMENTATION
#define TINYOBJLOADER_USE_DOUBLE
#include <tiny_obj_loader.h>
