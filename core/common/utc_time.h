// RFC 3339 date-times (UTC) <-> seconds since the Unix epoch, for the times pilots type and read.
// Pure functions on the proleptic Gregorian calendar (std::chrono), safe from any thread.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace zermelo::core {

// "YYYY-MM-DDThh:mm:ss[.f...](Z|+hh:mm|-hh:mm)", as RFC 3339 section 5.6 (a lower-case t or z and
// a space in place of T are accepted, as the RFC allows). nullopt for anything else, including
// out-of-range fields (month 13, 24:00, second 61).
std::optional<double> ParseRfc3339(std::string_view text);

// "2024-10-28T03:00:00Z", or with milliseconds ("...:00.250Z") when the time is not a whole second
// (rounded to the millisecond).
// Outside the years 0000..9999 that RFC 3339 can write, and for NaN, the number itself:
// "3e+300 s since 1970-01-01T00:00:00Z (outside years 0000..9999)".
std::string FormatRfc3339(double unix_s);

}  // namespace zermelo::core
