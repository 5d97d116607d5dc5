// libFuzzer target for the map blob reader (MapView::open) and everything that trusts it after
// a successful open (routes, legs, lookup). The first input byte picks the mode:
//   even: the rest is a whole blob (exercises the container checks and the hashes);
//   odd:  the rest is a list of sections {u8 tag index, u32 little-endian size, bytes}, wrapped
//         by BlobWriter with correct hashes, so the fuzzer reaches the map's own index checks.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "blob/writer.hpp"
#include "map/destination_lookup.hpp"
#include "map/legs.hpp"
#include "map/map_view.hpp"
#include "map/route_finder.hpp"

namespace {

using namespace kiosk::map;

struct TagInfo {
  std::uint32_t tag;
  std::size_t record_size;
};
constexpr TagInfo kTags[] = {{kTagBoard, sizeof(BoardRecord)},
                             {kTagNodes, sizeof(NodeRecord)},
                             {kTagEdgeOffsets, 4},
                             {kTagEdges, sizeof(EdgeRecord)},
                             {kTagDestinations, sizeof(DestinationRecord)},
                             {kTagAliases, 4},
                             {kTagRegistration, sizeof(RegistrationMark)},
                             {kTagStrings, 1}};

std::vector<std::byte> wrap_sections(const std::uint8_t* data, std::size_t size) {
  kiosk::blob::BlobWriter w(kMapKind);
  bool used[8] = {};
  std::size_t at = 0;
  while (at + 5 <= size) {
    const std::size_t which = data[at] % 8;
    std::uint32_t len = 0;
    std::memcpy(&len, data + at + 1, 4);
    at += 5;
    len = std::uint32_t(std::min<std::size_t>(len, size - at));
    if (!used[which]) {
      used[which] = true;
      const auto* bytes = reinterpret_cast<const std::byte*>(data + at);
      w.add_section(kTags[which].tag, {bytes, len}, len / kTags[which].record_size);
    }
    at += len;
  }
  auto out = w.finish();
  return out.ok() ? std::move(*out) : std::vector<std::byte>{};
}

// Everything the runtime does with an opened map, on a few node pairs.
void exercise(const MapView& map) {
  RouteFinder finder(map);
  LegBuilder builder;
  Route route;
  std::vector<Leg> legs;
  const auto n = std::uint32_t(map.nodes().size());
  const auto d = std::uint32_t(map.destinations().size());
  for (std::uint32_t i = 0; i < 4 && i < n; ++i) {
    const std::uint32_t to = d > 0 ? map.destinations()[i % d].node : (i * 7919u) % n;
    if (finder.find(map.here_node(), to, route).ok())
      (void)builder.build(map, route, kNone, d > 0 ? i % d : kNone, legs);
  }
  if (d > 0) (void)find_destination(map, map.text(map.destinations()[0].name_en));
  (void)find_destination(map, "library");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::vector<std::byte> bytes;
  if (data[0] % 2 == 0) {
    // Copied so the blob starts aligned, as a mapped file does.
    bytes.resize(size - 1);
    if (size > 1) std::memcpy(bytes.data(), data + 1, size - 1);
  } else {
    bytes = wrap_sections(data + 1, size - 1);
  }
  auto map = MapView::open(bytes, "fuzz.blob");
  if (map) exercise(*map);
  return 0;
}
