#include "estimator/dd/master_selection.h"

#include <map>
#include <utility>

namespace canyon {

int DdGroup(GnssSystem system, bool qzss_with_gps) {
  if (qzss_with_gps && system == GnssSystem::kQzss) return static_cast<int>(GnssSystem::kGps);
  return static_cast<int>(system);
}

std::vector<DdPair> FormDdPairs(const std::vector<SdObservation>& obs,
                                const std::vector<bool>& usable, bool qzss_with_gps) {
  return FormDdPairs(obs, usable, qzss_with_gps, {}, 0.0);
}

std::vector<DdPair> FormDdPairs(const std::vector<SdObservation>& obs,
                                const std::vector<bool>& usable, bool qzss_with_gps,
                                const std::vector<bool>& preferred, double hysteresis_rad) {
  auto rank = [&](int i) {
    const bool p = i < static_cast<int>(preferred.size()) && preferred[i];
    return obs[i].elevation_rad + (p ? hysteresis_rad : 0.0);
  };
  // (group, frequency) -> member indices, in index order.
  std::map<std::pair<int, int>, std::vector<int>> groups;
  for (int i = 0; i < static_cast<int>(obs.size()); ++i) {
    if (i >= static_cast<int>(usable.size()) || !usable[i]) continue;
    groups[{DdGroup(obs[i].sat.system, qzss_with_gps), obs[i].frequency}].push_back(i);
  }
  std::vector<DdPair> pairs;
  for (const auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    int master = members.front();
    for (int i : members) {
      if (rank(i) > rank(master)) master = i;
    }
    for (int i : members) {
      if (i != master) pairs.push_back({i, master});
    }
  }
  return pairs;
}

std::vector<int> MasterOf(const std::vector<DdPair>& pairs, int num_obs) {
  std::vector<int> master(num_obs, -1);
  for (const DdPair& p : pairs) {
    master[p.sat] = p.master;
    master[p.master] = p.master;
  }
  return master;
}

}  // namespace canyon
