// SPDX-License-Identifier: MIT
// fixshade/requirements.hpp — what fixshade needs of the compiler and the target, checked
// before anything else is parsed (config.hpp includes this first; so does the Arduino
// entry header fixshade.h).
//
//   C++17      if constexpr, inline variables, [[nodiscard]], constexpr lambdas.
//              GCC and Clang: -std=gnu++17 or -std=c++17; MSVC: /std:c++17.
//   32 bits    int of at least 32 bits: the fixed-point arithmetic is written for 32-bit
//              int promotion (8- and 16-bit targets such as AVR are not supported).
//
// A compiler that fails a check gets one #error per missing requirement, naming it, and
// then stops (the include of a file that does not exist is a fatal error), instead of
// dozens of errors from the headers that follow. Needs nothing but the preprocessor and
// <limits.h>, which every C++ implementation has, freestanding ones too.
#pragma once

#include <limits.h>

#if defined(_MSVC_LANG)
#define FIXSHADE_CPLUSPLUS _MSVC_LANG
#else
#define FIXSHADE_CPLUSPLUS __cplusplus
#endif

#if FIXSHADE_CPLUSPLUS < 201703L
#error "fixshade needs C++17, and this compiler runs an older standard: compile with -std=gnu++17 (MSVC: /std:c++17)"
#define FIXSHADE_REQUIREMENTS_MISSING 1
#endif

#if INT_MAX < 2147483647
#error "fixshade needs a 32-bit target: int has fewer than 32 bits here (AVR and other 8/16-bit cores cannot run it)"
#define FIXSHADE_REQUIREMENTS_MISSING 1
#endif

#ifdef FIXSHADE_REQUIREMENTS_MISSING
// Stop here: the headers after this one would add only follow-on errors.
#include "fixshade: stopped after the #error above"
#endif
