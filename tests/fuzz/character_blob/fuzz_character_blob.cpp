// libFuzzer target for the character blob reader (CharacterView::open). The first input byte
// picks the mode:
//   even: the rest is a whole blob (the container checks and the hashes);
//   odd:  the rest is a blob whose section table is read leniently and rewrapped by BlobWriter
//         with correct hashes, so mutations reach the character's own checks.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "blob/format.hpp"
#include "blob/writer.hpp"
#include "character/character_view.hpp"

namespace {

using namespace kiosk;

std::vector<std::byte> rewrap(std::span<const std::byte> in) {
  blob::BlobHeader h{};
  if (in.size() < sizeof h) return {};
  std::memcpy(&h, in.data(), sizeof h);
  blob::BlobWriter w(h.kind);
  const std::size_t count = std::min<std::size_t>(h.section_count, 64);
  for (std::size_t i = 0; i < count; ++i) {
    blob::SectionEntry e{};
    const std::size_t at = sizeof h + i * sizeof e;
    if (at + sizeof e > in.size()) break;
    std::memcpy(&e, in.data() + at, sizeof e);
    if (e.offset > in.size() || e.size > in.size() - e.offset) continue;
    w.add_section(e.tag, in.subspan(e.offset, e.size), e.element_count);
  }
  auto out = w.finish();
  return out ? *out : std::vector<std::byte>{};
}

void use(const character::CharacterView& c) {
  // Touch what the renderer and the retargeting read after a successful open.
  float sum = 0;
  for (const auto& m : c.morphs())
    for (const auto& d : c.deltas(m)) sum += d.delta_position_m[0];
  for (const auto& t : c.textures()) sum += static_cast<float>(c.pixels(t).size());
  for (const auto& s : c.submeshes())
    for (std::uint32_t i = s.first_index; i < s.first_index + s.index_count; ++i)
      sum += c.vertices()[c.indices()[i]].position_model[0];
  (void)c.joint_with_role(0);
  (void)sum;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto rest = std::as_bytes(std::span(data + 1, size - 1));
  std::vector<std::byte> bytes = (data[0] & 1) ? rewrap(rest) : std::vector<std::byte>(rest.begin(), rest.end());
  // The view reads in place with alignment checks: hand it 64-byte aligned memory like a mapping.
  std::vector<std::uint64_t> aligned((bytes.size() + 7) / 8 + 8);
  auto* base = reinterpret_cast<std::byte*>(aligned.data());
  base += (64 - reinterpret_cast<std::uintptr_t>(base) % 64) % 64;
  if (!bytes.empty()) std::memcpy(base, bytes.data(), bytes.size());
  auto view = character::CharacterView::open(std::span<const std::byte>(base, bytes.size()), "fuzz.blob");
  if (view) use(*view);
  return 0;
}
