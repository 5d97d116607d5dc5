// save_calibration: temp + fsync + rename + folder fsync, with the tests' hook before the rename.
#include <unistd.h>

#include "firmware/calibration/calibration_file.hpp"
#include "firmware/update/durable_fs.hpp"

namespace kiosk::firmware {

Status save_calibration(const std::filesystem::path& file, const CalibrationRecord& record,
                        const std::function<void()>& before_rename) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) return make_error(file.parent_path().string() + ": " + ec.message());
  const std::string text = calibration_text(record);
  const std::filesystem::path tmp = file.string() + ".tmp";
  auto out = update::DurableWriter::create(tmp);
  if (!out) return out.error();
  Status s = out->write(std::as_bytes(std::span(text.data(), text.size())));
  if (s) s = out->finish();
  if (s && before_rename) before_rename();
  if (s) s = update::rename_durably(tmp, file);
  if (!s) ::unlink(tmp.c_str());
  return s;
}

}  // namespace kiosk::firmware
