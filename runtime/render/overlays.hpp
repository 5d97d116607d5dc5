// The route overlays, on plain inputs so that firmware and preview can feed them from the map
// and the planner: the whole route (faint), the leg being explained revealed up to a fraction
// of its length as the finger traces it, a glow at the pointed spot, "you are here" and
// destination markers, the destination list (one item highlighted) and two subtitle lines
// (English, Japanese). Everything is placed in wall metres; drawing is appending to batches.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>

#include "render/overlay_batch.hpp"
#include "render/projection.hpp"
#include "render/text.hpp"

namespace kiosk::render {

struct RouteLeg {
  std::span<const Eigen::Vector3f> polyline_world;  // points on the wall plane, metres
  float reveal_fraction = 1.0f;                     // 0..1 of the polyline's length
};

struct GlowSpot {
  bool visible = false;
  Eigen::Vector3f position_world = Eigen::Vector3f::Zero();
  float strength = 1.0f;  // 0..1, e.g. fading in as the finger arrives
};

enum class MarkerKind { kYouAreHere, kDestination };

struct Marker {
  MarkerKind kind = MarkerKind::kYouAreHere;
  Eigen::Vector3f position_world = Eigen::Vector3f::Zero();
  std::string_view label;  // drawn beside the marker when not empty
};

struct DestinationList {
  std::span<const std::string> items;  // display names, in the visitor's language
  int highlighted = -1;                // index into items, or -1
  std::string_view title;
};

struct Subtitles {
  std::string_view english;
  std::string_view japanese;
};

struct OverlayScene {
  std::span<const Eigen::Vector3f> route_world;  // the whole route, drawn faint
  RouteLeg current_leg;
  GlowSpot glow;
  std::span<const Marker> markers;
  DestinationList list;  // drawn when items is not empty
  Subtitles subtitles;
};

// Where the list and the subtitles go on the wall, metres.
struct OverlayLayout {
  Eigen::Vector2f list_top_left_wall_m{-0.78f, 1.80f};
  float list_width_m = 0.70f;
  float list_row_m = 0.075f;
  Eigen::Vector2f subtitle_centre_wall_m{0.60f, 0.80f};  // baseline of the English line
  float subtitle_em_m = 0.055f;
  float marker_label_em_m = 0.035f;
};

// Left of the board for the list, centred under the board for the subtitles.
OverlayLayout default_overlay_layout(const BoardGeometry& board);

struct OverlayStyle {
  Rgba route_faint{1.0f, 0.78f, 0.25f, 0.40f};
  Rgba route{1.0f, 0.72f, 0.10f, 1.0f};
  float route_width_m = 0.014f;
  Rgba glow{1.0f, 0.95f, 0.65f, 0.95f};
  float glow_radius_m = 0.075f;
  Rgba you_are_here{0.95f, 0.18f, 0.22f, 1.0f};
  Rgba destination{0.18f, 0.85f, 0.45f, 1.0f};
  float marker_radius_m = 0.026f;
  Rgba panel{0.05f, 0.07f, 0.12f, 0.85f};
  Rgba text{1.0f, 1.0f, 1.0f, 1.0f};
  Rgba highlight{1.0f, 0.76f, 0.18f, 1.0f};
  Rgba highlight_text{0.08f, 0.08f, 0.10f, 1.0f};
};

// The point at `fraction` (clamped to 0..1) of the polyline's length, on the wall plane.
Eigen::Vector2f polyline_point_at(std::span<const Eigen::Vector3f> polyline, float fraction);

// Under the character: route, leg, markers, glow. Over the character: list and subtitles.
void draw_route_layer(OverlayBatch& batch, TextRenderer& text, const OverlayScene& scene, const OverlayLayout& layout,
                      const OverlayStyle& style);
void draw_ui_layer(OverlayBatch& batch, TextRenderer& text, const OverlayScene& scene, const OverlayLayout& layout,
                   const OverlayStyle& style);

}  // namespace kiosk::render
