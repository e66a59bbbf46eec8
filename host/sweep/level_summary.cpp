#include "host/sweep/level_summary.hpp"

#include "host/io/atomic_file.hpp"

#include <algorithm>
#include <cmath>

namespace mixdem::sweep {

namespace {

nlohmann::json level_json(const AxisValue& v) {
  return v.text ? nlohmann::json(*v.text) : nlohmann::json(v.number);
}

bool same_level(const AxisValue& a, const AxisValue& b) {
  return a.text == b.text && (a.text || a.number == b.number);
}

nlohmann::json spread(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  double mean = 0.0;
  for (double v : x)
    mean += v / n;
  double ss = 0.0;
  for (double v : x)
    ss += (v - mean) * (v - mean);
  const double sd = x.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
  return {{"mean", mean},
          {"std", sd},
          {"least", *std::min_element(x.begin(), x.end())},
          {"greatest", *std::max_element(x.begin(), x.end())}};
}

} // namespace

nlohmann::json level_summary(const SweepDeck& deck, const std::vector<CaseRecord>& records) {
  nlohmann::json axes = nlohmann::json::array();
  for (std::size_t k = 0; k < deck.axes.size(); ++k) {
    // Levels as the cases applied them (a gradation axis: the passing used), in first-seen order.
    std::vector<AxisValue> levels;
    std::vector<std::vector<const CaseRecord*>> members;
    for (const CaseRecord& r : records) {
      if (r.status != CaseStatus::ok || r.metrics.size() != deck.metrics.size()) continue;
      if (deck.plan == Plan::one_at_a_time) {
        const std::optional<std::size_t> varied = one_at_a_time_axis(deck.axes, r.index);
        if (varied && *varied != k) continue;
      }
      const auto at = std::find_if(levels.begin(), levels.end(),
                                   [&](const AxisValue& v) { return same_level(v, r.axes[k]); });
      if (at == levels.end()) {
        levels.push_back(r.axes[k]);
        members.push_back({&r});
      } else {
        members[static_cast<std::size_t>(at - levels.begin())].push_back(&r);
      }
    }
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t l = 0; l < levels.size(); ++l) {
      nlohmann::json metrics = nlohmann::json::object();
      for (std::size_t m = 0; m < deck.metrics.size(); ++m) {
        std::vector<double> x;
        for (const CaseRecord* r : members[l])
          if (r->metrics[m]) x.push_back(*r->metrics[m]);
        if (!x.empty()) metrics[deck.metrics[m].name] = spread(x);
      }
      rows.push_back(
          {{"level", level_json(levels[l])}, {"count", members[l].size()}, {"metrics", metrics}});
    }
    axes.push_back({{"axis", deck.axes[k].name}, {"levels", rows}});
  }
  return {{"axes", axes}};
}

void write_level_summary(const SweepDeck& deck, const std::vector<CaseRecord>& records,
                         const std::filesystem::path& output) {
  io::write_file_atomically((output / "summary.json").string(),
                            level_summary(deck, records).dump(2) + "\n");
}

} // namespace mixdem::sweep
