// How the guide looked to the visitor over a run (issue 22's measures, runtime/eval's ViewTick):
// the share of the traced leg the body hid, per trace tick, kept as a fixed histogram so a
// tick adds to it without allocating; the torso over the board on explain ticks; the guide
// facing the visitor while it talks between legs and greets.
#pragma once

#include <array>
#include <cstdint>

#include "eval/player_view.hpp"

namespace kiosk::firmware {

class ViewStats {
 public:
  static constexpr int kBins = 200;  // 0.5 % wide

  void add(const eval::ViewTick& t) {
    if (t.explaining) {
      ++explain_ticks;
      if (t.on_board) ++on_board_ticks;
    }
    if (t.tracing) {
      ++trace_ticks;
      occluded_sum += t.occluded_share;
      const int bin = static_cast<int>(t.occluded_share * kBins);
      ++occluded_bins[static_cast<std::size_t>(bin < 0 ? 0 : bin >= kBins ? kBins - 1 : bin)];
    }
    if (t.talking) {
      ++talk_ticks;
      if (t.facing) ++facing_ticks;
    }
  }
  // The share below which `fraction` of the trace ticks lie (the bin's upper edge).
  double occluded_quantile(double fraction) const {
    if (trace_ticks == 0) return 0;
    std::uint64_t seen = 0;
    for (int b = 0; b < kBins; ++b) {
      seen += occluded_bins[static_cast<std::size_t>(b)];
      if (static_cast<double>(seen) >= fraction * static_cast<double>(trace_ticks)) return (b + 1.0) / kBins;
    }
    return 1.0;
  }
  static double share(std::uint64_t n, std::uint64_t d) {
    return d ? static_cast<double>(n) / static_cast<double>(d) : 0;
  }

  std::uint64_t explain_ticks = 0, on_board_ticks = 0;
  std::uint64_t trace_ticks = 0;
  double occluded_sum = 0;
  std::array<std::uint32_t, kBins> occluded_bins{};
  std::uint64_t talk_ticks = 0, facing_ticks = 0;
};

}  // namespace kiosk::firmware
