// The glider's dive profile and the forecast it sees: the current averaged over the depths the
// glider passes on its saw-tooth (yo) between a climb-to and a dive-to depth.
//
// Computed once per forecast and dive band at load time: the result is a forecast of the same
// type with a single depth level, which the planner interpolates in 2-D and time as it would a
// surface-only file. Load time only; the result is immutable like any forecast.
//
// Why the average is a plain depth average. The glider dives at vertical speed w and climbs at
// w. On each leg the time it spends in a depth interval dz is dz / w, so the time spent at each
// depth is uniform over the band and the time-weighted mean current over a whole yo is the depth
// mean over [climb_to_m, band floor], whatever w is (it also holds for different dive and climb
// speeds, or for a pitch angle in place of a vertical speed: each leg still crosses every depth
// once at its own constant rate). So the vertical speed drops out of the average. It still
// matters for when the average is valid: an edge that takes much longer than one yo
// (YoDurationS) sees whole yos and thus the depth mean; an edge shorter than a yo sees part of the
// profile, depending on its phase, which a precomputed field cannot know. The speed is validated
// and kept for that check and for a later time-dependent model; it does not change the result.
#pragma once

#include <span>

#include "core/common/status.h"
#include "core/forecast/curvilinear_forecast_data.h"
#include "core/forecast/forecast_data.h"

namespace zermelo::core {

// Defaults suit a Slocum glider: surface to 200 m at 0.2 m/s vertical speed.
struct DiveProfile {
  double climb_to_m = 0.0;          // top of the yo, metres positive down (0 = surfaces)
  double dive_to_m = 200.0;         // bottom of the yo; the glider turns earlier at the sea floor
  double vertical_speed_mps = 0.2;  // on both legs; does not change the average (see above)
  // Where the forecast's bathymetry shows the sea floor, the glider turns this far above it (its
  // altimeter's inflection), as a Slocum does a few metres off the bottom.
  double floor_margin_m = 5.0;

  // INVALID_ARGUMENT naming the field: climb_to_m >= 0, dive_to_m >= climb_to_m, vertical speed
  // positive, floor_margin_m within 0..100; all finite (NaN is rejected).
  Status Validate() const;

  // Seconds for one full yo (down and up) in water deeper than dive_to_m: 2 (dive - climb) / w.
  // Edges much longer than this see the depth average; shorter ones see part of a yo.
  double YoDurationS() const;
};

// The forecast averaged over the dive band, per water column and time step.
//
// Per column the velocity is piecewise linear in depth between the levels (as the gridded field
// interpolates it), constant above the first level. The column's water is the run of water levels
// from the first level down; a water level below a land level is ignored. The sea floor of a
// column whose run ends at a land level is its deepest water level in that run: the files do not
// all carry bathymetry, and below that level the file has no current. The band is
// [climb_to_m, min(dive_to_m, floor)] there: the glider turns at the floor in shallow water. A
// column that is water at the file's deepest level has no floor the file shows (the water goes on
// below the file's levels): its band is the whole [climb_to_m, dive_to_m], with the current below
// the deepest level held at that level's value (the plan warns of this: mission_world.h). The
// result is the exact mean of that profile over the band (trapezoids between the band ends and
// the levels inside it); a band of zero thickness gives the value at that depth. Where the file
// also carries bathymetry (floor_depth_m), the glider turns floor_margin_m above that floor when
// that is shallower than the band's bottom so far (the levels alone cannot show the floor to the
// metre, so no margin is taken from a deepest water level). A column is land when its first level
// is land or climb_to_m is below the depth it turns at.
//
// The result has one level, depth_m = {climb_to_m} (a label: a one-level field is constant in
// depth), a one-level water_mask, and the input's axes, path and variable names. A one-level
// input (a surface-only file) carries no depth information and is
// returned unchanged: the glider sees the surface current.
// `floor_depth_m`, when not empty (one value per cell), is the sea floor used in place of the
// file's own bathymetry (a separate bathymetry file, bathymetry_floor.h); the result carries it.
// INVALID_ARGUMENT when the profile is invalid or the arrays do not match the axes.
Result<ForecastData> AverageOverDiveBand(const ForecastData& data, const DiveProfile& profile,
                                         std::span<const float> floor_depth_m = {});
Result<CurvilinearForecastData> AverageOverDiveBand(const CurvilinearForecastData& data,
                                                    const DiveProfile& profile,
                                                    std::span<const float> floor_depth_m = {});

}  // namespace zermelo::core
