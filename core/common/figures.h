#pragma once
// Figures as a person reads them (ε, the margin eps/best, robustness): one rounding rule for the
// CLI and the app, so the same value prints the same digits in both.
#include <string>

namespace semgrasp {

// `value` with `decimals` places (0 to 9). Ties go away from zero, the rule a reader applies by
// hand: robustness is k of 16 tries, so ties are common, and 10 of 16 (0.625) reads 0.63 as 6 of
// 16 (0.375) reads 0.38 (printf's round-half-even would give 0.62 and 0.38). The tie is decided
// on the value as stored, exactly. Non-finite values print as printf prints them.
std::string fixedFigure(double value, int decimals);

// A figure that may not have been measured (a robustness of -1): fixedFigure, or `none`.
std::string measuredFigure(double value, int decimals, const char* none = "-");

}  // namespace semgrasp
