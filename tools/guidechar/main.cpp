// guidechar: writes the project's own default character (a stylised guide, made from code) as a
// skinned binary glTF with a VRM humanoid map. The build runs it for build/data/guide.glb.
#include <cstdio>
#include <string>

#include "cli/cli.hpp"
#include "guidechar/guide_model.hpp"
#include "guidechar/write_glb.hpp"

int main(int argc, char** argv) {
  using namespace kiosk;
  std::string out, flavour = "vrm1";
  guidechar::GuideOptions options;
  cli::Parser cli("guidechar", "writes the default guide character as a skinned .glb (VRM humanoid)");
  cli.option("-o,--out", out, "guide.glb", "the file to write").required();
  cli.choice("--flavour", flavour, {"vrm1", "vrm0", "gltf"}, "VRM 1.0 (default), VRM 0.x or a plain glTF");
  cli.option("--height", options.height_m, "M", "standing height (default 1.65)", 0.5f, 2.5f);
  cli.option("--segments", options.segments, "N", "around each limb (default 12)", 6, 64);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  const auto model = guidechar::make_guide(options);
  const auto f = flavour == "vrm0"   ? guidechar::GlbFlavour::kVrm0
                 : flavour == "gltf" ? guidechar::GlbFlavour::kPlain
                                     : guidechar::GlbFlavour::kVrm1;
  if (Status s = guidechar::write_glb(model, f, out); !s) return cli.fail(s.error().message);
  std::printf("guidechar: %s: %zu joints, %zu triangles, %s\n", out.c_str(), model.joints.size(),
              model.indices.size() / 3, flavour.c_str());
  return 0;
}
