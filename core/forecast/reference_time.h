// A forecast's reference time: the analysis time its run (cycle) started from, which tells a
// pilot how fresh the file is. Found, in this order, in:
//   1. a variable whose standard_name is forecast_reference_time (CF), e.g. MET Norway's ROMS;
//   2. a global attribute naming it (forecast_reference_time, reference_time, analysis_time,
//      run_time): a CF date or a whole number of seconds since the Unix epoch;
//   3. the time axis' GrADS attribute grads_min, which OPeNDAP servers of GrADS datasets (NOMADS:
//      RTOFS, GFS) set to the run's first time, e.g. "00z28oct2024";
//   4. the origin of the time axis' units ("hours since 2016-02-01", ROMS ocean_time), only when
//      the first time step lies 0..16 days after it: a fixed epoch (1950, 1970, a model's
//      2016-01-01 for data in 2024) says nothing of the run;
//   5. a date in the file name: YYYYMMDD or YYYY-MM-DD, optionally followed by an hour
//      ("20160201", "2016-02-01T12", "20160201_12", "20160201T1200Z");
// else unknown. Pure functions except ReadReferenceTime, which reads through NcFile (it takes
// netCDF-C's turn like every NcFile call).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace zermelo::core {

class NcFile;

enum class ReferenceTimeSource {
  kUnknown,
  kCfVariable,       // variable with standard_name forecast_reference_time
  kGlobalAttribute,  // e.g. :forecast_reference_time
  kGradsStart,       // the time axis' grads_min
  kTimeUnitsOrigin,  // "<unit> since <date>" of the time axis
  kFileName,
};

struct ReferenceTime {
  std::optional<double> unix_s;  // UTC seconds; nullopt when unknown
  ReferenceTimeSource source = ReferenceTimeSource::kUnknown;
  // Which one exactly, for people: "variable forecast_reference_time", "global attribute
  // forecast_reference_time", "ocean_time:units origin", "file name"; empty when unknown.
  std::string detail;

  friend bool operator==(const ReferenceTime&, const ReferenceTime&) = default;
};

// "cf_variable", "global_attribute", "grads_start", "time_units_origin", "file_name", "unknown".
std::string_view ReferenceTimeSourceName(ReferenceTimeSource source);

// A date-time as attributes write one: "YYYY-MM-DD[( |T)hh:mm[:ss]][Z|UTC]" (the reference dates
// of CF units) or a whole number of Unix seconds ("1454371200"). nullopt for anything else.
std::optional<double> ParseAttributeTime(std::string_view text);
// GrADS absolute time "[hh[:mm]z]DDmonYYYY" (month by its English abbreviation, any case), e.g.
// "00z28oct2024", "12:30Z1jan2016", "5feb2016". nullopt for anything else.
std::optional<double> ParseGradsTime(std::string_view text);
// The first date in a file name (see 5. above), digits not part of a longer number: "x20160201"
// counts, "120160201" does not. An hour must be 00..23; a date must exist (20160230 does not).
std::optional<double> ReferenceTimeFromFileName(std::string_view file_name);

// Whether a time axis' units origin can be a run's start: the first step 0..16 days after it.
bool IsPlausibleCycleOrigin(double origin_unix_s, double first_time_unix_s);

// The reference time of an open forecast file named `file_name` (a path: its last component
// only) whose first time step is `first_time_unix_s`; the readers call it with the file open. Never
// fails: what cannot be read or parsed is passed over for the next source.
ReferenceTime ReadReferenceTime(const NcFile& file, std::string_view file_name,
                                double first_time_unix_s);

}  // namespace zermelo::core
