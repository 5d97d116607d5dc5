#include "frame_output.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "cli/progress.hpp"
#include "core/file_io.hpp"
#include "core/run_program.hpp"

namespace kiosk::preview {

std::string frame_path(const std::string& dir, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%05d.png", index);
  return dir + name;
}

void ContactSheet::add(const render::Image& frame) {
  const int w = thumb_width_, h = std::max(1, frame.height * w / frame.width);
  render::Image t{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  const int step = std::max(1, frame.width / w);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int sum[4] = {0, 0, 0, 0}, count = 0;
      for (int dy = 0; dy < step; ++dy)
        for (int dx = 0; dx < step; ++dx) {
          const int sx = std::min(frame.width - 1, x * frame.width / w + dx);
          const int sy = std::min(frame.height - 1, y * frame.height / h + dy);
          const std::uint8_t* p = &frame.rgba[(static_cast<std::size_t>(sy) * frame.width + sx) * 4];
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
          ++count;
        }
      for (int c = 0; c < 4; ++c)
        t.rgba[(static_cast<std::size_t>(y) * w + x) * 4 + c] = static_cast<std::uint8_t>(sum[c] / count);
    }
  thumbs_.push_back(std::move(t));
}

Status ContactSheet::write(const std::string& path) const {
  if (thumbs_.empty()) return make_error(path + ": no frames for the contact sheet");
  const int tw = thumbs_[0].width, th = thumbs_[0].height, gap = 4;
  const int cols = std::min<int>(columns_, static_cast<int>(thumbs_.size()));
  const int rows = (static_cast<int>(thumbs_.size()) + cols - 1) / cols;
  render::Image sheet{cols * (tw + gap) + gap, rows * (th + gap) + gap, {}};
  sheet.rgba.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 4, 60);
  for (std::size_t i = 0; i < thumbs_.size(); ++i) {
    const int ox = gap + static_cast<int>(i) % cols * (tw + gap);
    const int oy = gap + static_cast<int>(i) / cols * (th + gap);
    for (int y = 0; y < th; ++y)
      std::copy_n(&thumbs_[i].rgba[static_cast<std::size_t>(y) * tw * 4], tw * 4,
                  &sheet.rgba[(static_cast<std::size_t>(oy + y) * sheet.width + ox) * 4]);
  }
  return render::write_png(path, sheet);
}

Status prepare_output_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return make_error(dir + ": cannot create the output folder: " + ec.message());
  if (!std::filesystem::is_directory(dir, ec)) return make_error(dir + ": not a folder");
  return check_output_path(frame_path(dir, 0));
}

Result<std::string> encode_mp4(const std::string& dir, double fps, const std::string& audio_wav) {
  if (!program_available("ffmpeg")) return std::string("ffmpeg not installed: no MP4");
  const std::string out = dir + "/preview.mp4";
  std::vector<std::string> argv = {
      "ffmpeg", "-y", "-loglevel", "error", "-framerate", std::to_string(fps), "-i", dir + "/frame_%05d.png"};
  if (!audio_wav.empty()) argv.insert(argv.end(), {"-i", audio_wav});
  argv.insert(argv.end(), {"-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
  if (!audio_wav.empty()) argv.insert(argv.end(), {"-c:a", "aac", "-b:a", "96k", "-shortest"});
  argv.push_back(out);
  if (Status s = run_program(argv, dir + "/ffmpeg.log"); !s) return make_error(out + ": " + s.error().message);
  return "wrote " + out;
}

void progress(int done, int total) {
  static cli::Progress line("preview: frames");  // drawn only when stderr is a terminal
  line.update(done, total);
  if (done >= total) line.finish();
}

}  // namespace kiosk::preview
