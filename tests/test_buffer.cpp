// SPDX-License-Identifier: MIT
// fixshade/buffer.hpp: views and the Target check, over every band origin including the
// extremes of int32.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "fixshade/buffer.hpp"

using fixshade::Status;
using fixshade::Target;

TEST_CASE("Target::validate: the band lies inside the frame for every band origin, without overflow") {
  std::vector<uint16_t> c(8 * 4), d(8 * 4);
  Target t{{c.data(), 8, 4, 8}, {d.data(), 8, 4, 8}, 8, 16, 0};
  std::vector<int64_t> origins = {INT32_MIN,     INT32_MIN + 1, -4096,         -1,
                                  INT32_MAX - 4, INT32_MAX - 3, INT32_MAX - 1, INT32_MAX};
  for (int64_t y = -20; y <= 40; ++y) origins.push_back(y);
  for (int64_t y : origins) {
    t.band_y = static_cast<int32_t>(y);
    const bool inside = y >= 0 && y + 4 <= 16;
    CAPTURE(y);
    CHECK((t.validate() == Status::kOk) == inside);
    if (!inside) CHECK(t.validate() == Status::kBufferMismatch);
  }
  // A frame as high as the limit and a band at its bottom.
  std::vector<uint16_t> c2(8 * 4096), d2(8 * 4096);
  Target full{{c2.data(), 8, 4096, 8}, {d2.data(), 8, 4096, 8}, 8, 4096, 0};
  CHECK(full.validate() == Status::kOk);
  full.band_y = 1;
  CHECK(full.validate() == Status::kBufferMismatch);
  full.frame_height = INT32_MAX;
  full.band_y = INT32_MAX - 4096;
  CHECK(full.validate() == Status::kBufferMismatch);  // frame higher than kMaxBufferDim
}
