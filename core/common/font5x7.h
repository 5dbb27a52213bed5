#pragma once
// A 5x7 pixel bitmap font for labels in plots: digits, letters (upper case), a few signs.
#include <array>
#include <cstdint>

namespace semgrasp {

// Five columns, bit 0 the top row; all zero for characters the font lacks.
std::array<uint8_t, 5> glyph5x7(char c);

}  // namespace semgrasp
