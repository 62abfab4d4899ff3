#include "mission_cli/position_text.h"

#include <cctype>
#include <cmath>
#include <optional>
#include <vector>

#include "core/formats/webb_ddmm.h"
#include "mission_cli/time_text.h"
#include "mission_cli/usage_error.h"

namespace zermelo::mission_cli {
namespace {

std::string Quoted(const std::string& text) {
  return "'" + text + "'";
}

// The text before and after the one comma, or nullopt.
std::optional<std::pair<std::string, std::string>> SplitPair(const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    return std::nullopt;
  }
  return std::pair{text.substr(0, comma), text.substr(comma + 1)};
}

// The letter ending a number ("4800.000N"), else '\0' ("nan" ends in a letter, not a number).
char Hemisphere(const std::string& part) {
  if (part.size() < 2 || (std::isdigit(static_cast<unsigned char>(part[part.size() - 2])) == 0 &&
                          part[part.size() - 2] != '.')) {
    return '\0';
  }
  const char last = static_cast<char>(std::toupper(static_cast<unsigned char>(part.back())));
  return last == 'N' || last == 'S' || last == 'E' || last == 'W' ? last : '\0';
}

// Digits before the decimal point, sign left out.
std::size_t IntegerDigits(const std::string& part) {
  std::size_t begin = part.find_first_not_of("+-");
  if (begin == std::string::npos) return 0;
  std::size_t count = 0;
  while (begin + count < part.size() &&
         std::isdigit(static_cast<unsigned char>(part[begin + count])) != 0) {
    ++count;
  }
  return count;
}

// Webb DDMM text (core/formats/webb_ddmm.h) into degrees; UsageError with its reason.
double Webb(const std::string& flag, const std::string& text, core::WebbAxis axis) {
  const core::Result<double> degrees =
      core::ParseWebbDdmm(text, axis, axis == core::WebbAxis::kLatitude ? "latitude" : "longitude");
  if (!degrees.ok()) throw UsageError(flag + ": " + degrees.status().message());
  return *degrees;
}

// "4800.000N": unsigned DDMM, the letter giving the axis and the sign.
double Lettered(const std::string& flag, const std::string& part, char hemisphere) {
  const std::string number = part.substr(0, part.size() - 1);
  if (number.empty() || number.front() == '-' || number.front() == '+') {
    throw UsageError(flag + ": " + Quoted(part) + ": a hemisphere letter takes an unsigned DDMM");
  }
  if (IntegerDigits(number) < 3) {
    throw UsageError(flag + ": " + Quoted(part) +
                     ": with a hemisphere letter give degrees and minutes, DDMM.MMM (4830.000N); "
                     "decimal degrees go without a letter (48.5)");
  }
  const bool latitude = hemisphere == 'N' || hemisphere == 'S';
  const double degrees =
      Webb(flag, number, latitude ? core::WebbAxis::kLatitude : core::WebbAxis::kLongitude);
  return hemisphere == 'S' || hemisphere == 'W' ? -degrees : degrees;
}

double Decimal(const std::string& flag, const std::string& text, const std::string& what) {
  const std::optional<double> value = ParseNumber(text);
  if (!value) {
    throw UsageError(flag + ": " + Quoted(text) + " is not a finite number (" + what + ")");
  }
  return *value;
}

}  // namespace

bool IsDdmmText(const std::string& text) {
  const auto pair = SplitPair(text);
  if (!pair) return false;
  return Hemisphere(pair->first) != '\0' || Hemisphere(pair->second) != '\0' ||
         IntegerDigits(pair->first) >= 4 || IntegerDigits(pair->second) >= 4;
}

LonLat ParseLonLat(const std::string& flag, const std::string& text) {
  const auto pair = SplitPair(text);
  if (!pair) {
    throw UsageError(flag + ": " + Quoted(text) +
                     " is not LON,LAT (decimal degrees, DDMM as in goto files, or 4800.000N,"
                     "12500.000W)");
  }
  const auto& [first, second] = *pair;
  const char first_letter = Hemisphere(first);
  const char second_letter = Hemisphere(second);
  LonLat position;
  if (first_letter != '\0' || second_letter != '\0') {
    if (first_letter == '\0' || second_letter == '\0') {
      throw UsageError(flag + ": " + Quoted(text) + ": give both hemisphere letters or neither");
    }
    const bool first_is_lat = first_letter == 'N' || first_letter == 'S';
    const bool second_is_lat = second_letter == 'N' || second_letter == 'S';
    if (first_is_lat == second_is_lat) {
      throw UsageError(flag + ": " + Quoted(text) + ": one of N/S and one of E/W, please");
    }
    const double a = Lettered(flag, first, first_letter);
    const double b = Lettered(flag, second, second_letter);
    position.lat_deg = first_is_lat ? a : b;
    position.lon_deg = first_is_lat ? b : a;
    return position;
  }
  if (IsDdmmText(text)) {
    position.lon_deg = Webb(flag, first, core::WebbAxis::kLongitude);
    position.lat_deg = Webb(flag, second, core::WebbAxis::kLatitude);
    return position;
  }
  position.lon_deg = Decimal(flag, first, "longitude, degrees");
  position.lat_deg = Decimal(flag, second, "latitude, degrees");
  if (std::fabs(position.lon_deg) > 180.0) {
    throw UsageError(flag + ": longitude " + first + " is outside -180..180 degrees");
  }
  if (std::fabs(position.lat_deg) > 90.0) {
    throw UsageError(flag + ": latitude " + second + " is outside -90..90 degrees");
  }
  return position;
}

}  // namespace zermelo::mission_cli
