// The fastest graph route the departure search's evaluations found, kept so that a search cut
// short by its StopCondition still has a route to fly (an APPROXIMATE outcome).
//
// Every evaluation of a departure searches every leg; the winner's path would otherwise be thrown
// away and searched again. Routes are kept per grid spacing (the sampling graph may be coarser
// than the plan's), the best by (travel time, departure) as the departure search ranks them, so
// the kept route of the best departure is the one the search names. Thread-safe.
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "core/search/search.h"

namespace zermelo::core {

struct KeptRoute {
  double depart_time = 0.0;
  double travel_time = 0.0;
  double spacing = 0.0;                 // the grid spacing of its searches
  std::vector<PathPoint> path;          // start to the last goal, the legs' graph paths joined
  std::vector<std::size_t> goal_index;  // path's index of each goal, in order
  SearchStats stats;                    // summed over its legs' searches
  std::size_t searches = 0;
};

class KeptRoutes {
 public:
  // Keeps `route` when it is the fastest of its spacing so far.
  void Offer(KeptRoute route) {
    const std::lock_guard lock(mutex_);
    auto [it, inserted] = best_.try_emplace(route.spacing, route);
    if (!inserted && std::pair(route.travel_time, route.depart_time) <
                         std::pair(it->second.travel_time, it->second.depart_time)) {
      it->second = std::move(route);
    }
  }
  // The kept route that leaves at `depart_time`, if one does.
  std::optional<KeptRoute> Leaving(double depart_time) const {
    const std::lock_guard lock(mutex_);
    for (const auto& [spacing, route] : best_) {
      if (route.depart_time == depart_time) return route;
    }
    return std::nullopt;
  }

 private:
  mutable std::mutex mutex_;
  std::map<double, KeptRoute> best_;  // by spacing
};

}  // namespace zermelo::core
