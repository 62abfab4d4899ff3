// Geographic positions as pilots type them: decimal degrees "LON,LAT" (-125.0,48.0), the Slocum
// goto file's Webb DDMM "LON,LAT" (-12500.000,4800.000: a number with four or more digits before
// its point is degrees * 100 + minutes; decimal degrees never have more than three), or DDMM with
// hemisphere letters in either order (4800.000N,12500.000W). Pure functions, thread-safe.
#pragma once

#include <string>

namespace zermelo::mission_cli {

struct LonLat {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
};

// The position `text` gives, in decimal degrees, checked to -180..180 and -90..90. Throws
// UsageError naming `flag` and what is wrong ("--start: latitude 95 is outside -90..90 degrees").
LonLat ParseLonLat(const std::string& flag, const std::string& text);

// Whether `text` is written in DDMM (hemisphere letters, or four or more digits before a point),
// which is always geographic.
bool IsDdmmText(const std::string& text);

}  // namespace zermelo::mission_cli
