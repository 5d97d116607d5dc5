// What the preview writes: numbered PNG frames, a contact sheet of evenly spaced frames, an
// MP4 through ffmpeg when it is installed, and a progress line when stderr is a terminal.
#pragma once

#include <string>
#include <vector>

#include "core/result.hpp"
#include "render/image_io/png_image.hpp"

namespace kiosk::preview {

std::string frame_path(const std::string& dir, int index);

// Keeps a downscaled copy of every `keep_every`-th frame and tiles them `columns` wide.
class ContactSheet {
 public:
  ContactSheet(int columns, int thumb_width_px) : columns_(columns), thumb_width_(thumb_width_px) {}
  void add(const render::Image& frame);
  Status write(const std::string& path) const;

 private:
  int columns_, thumb_width_;
  std::vector<render::Image> thumbs_;
};

// Makes the output folder (and its parents) and checks that files can be created in it, before
// any work: an unwritable --out is an error naming it, not an exception after the rendering.
Status prepare_output_folder(const std::string& dir);

// Runs ffmpeg (exec'd with an argv, no shell: any path is safe) on DIR/frame_%05d.png if ffmpeg
// is on PATH, with `audio_wav` muxed in as AAC when given (as long as the frames); says what
// happened ("ffmpeg not installed: no MP4" is not an error). An error when ffmpeg fails (its
// output is in DIR/ffmpeg.log): the preview then fails too.
Result<std::string> encode_mp4(const std::string& dir, double fps, const std::string& audio_wav = {});

void progress(int done, int total);

}  // namespace kiosk::preview
