// Text pieces of the SVG writer: pixel numbers, colours, and the "nice"
// round steps of scale bars and graticules. Pure functions, safe from any thread.
#pragma once

#include <string>

namespace zermelo::core::svg {

// Appends `px` rounded to 0.1, without a trailing ".0" ("12.3", "-4", "0").
void AppendPx(std::string& out, double px);

// "#rrggbb" of the sequential colour scale (yellow-green to dark blue) at `fraction` in [0, 1]
// (clamped): the current arrows' colour by speed.
std::string SpeedColour(double fraction);

// The largest 1, 2 or 5 times a power of ten that is at most `limit` (> 0).
double NiceStepBelow(double limit);
// The smallest of 1, 2, 2.5 or 5 times a power of ten that is at least `limit` (> 0).
double NiceStepAbove(double limit);
// Digits after the point that show multiples of `step` exactly (0 for 5, 1 for 0.5, 2 for 0.25).
int DecimalsFor(double step);

}  // namespace zermelo::core::svg
