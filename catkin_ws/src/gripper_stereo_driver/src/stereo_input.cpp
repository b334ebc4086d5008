#include "gripper_stereo_driver/stereo_input.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace gripper_stereo_driver {

namespace fs = std::filesystem;

namespace {

std::string formatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f s", s);
  return buf;
}

std::string sizeString(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

std::string fourccString(int code) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xff);
    s += (c >= 32 && c < 127) ? c : '?';
  }
  return s;
}

bool pathExists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string formatPattern(const std::string& pattern, int index) {
  // The pattern was checked by ReplayInput::validPattern(): exactly one integer conversion, so this is safe.
  const int n = std::snprintf(nullptr, 0, pattern.c_str(), index);
  if (n < 0) return pattern;
  std::string out(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(&out[0], out.size(), pattern.c_str(), index);
  out.resize(static_cast<std::size_t>(n));
  return out;
}

bool isImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  static const char* const kExtensions[] = {".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".pnm", ".tif", ".tiff"};
  for (const char* e : kExtensions) {
    if (ext == e) return true;
  }
  return false;
}

// A driver's buffer timestamp is trusted only if it is on our clock: not in the future and not implausibly old
// (a driver stamping with CLOCK_REALTIME, or OpenCV returning 0 before the first frame, fails this).
bool plausibleStamp(double stamp, double now) { return stamp > 0.0 && stamp <= now + 0.05 && stamp >= now - 2.0; }

}  // namespace

double steadyClockSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* encodingName(PixelEncoding encoding) { return encoding == PixelEncoding::kMono8 ? "mono8" : "bgr8"; }

bool parseEncoding(const std::string& name, PixelEncoding& encoding) {
  if (name == "mono8") {
    encoding = PixelEncoding::kMono8;
  } else if (name == "bgr8") {
    encoding = PixelEncoding::kBgr8;
  } else {
    return false;
  }
  return true;
}

bool convertToEncoding(const cv::Mat& in, PixelEncoding encoding, cv::Mat& out, std::string& error) {
  if (in.empty()) {
    error = "empty image";
    return false;
  }
  const bool mono = encoding == PixelEncoding::kMono8;
  if (in.depth() == CV_8U) {
    switch (in.channels()) {
      case 1:
        if (mono) {
          out = in;
        } else {
          cv::cvtColor(in, out, cv::COLOR_GRAY2BGR);
        }
        return true;
      case 3:
        if (mono) {
          cv::cvtColor(in, out, cv::COLOR_BGR2GRAY);
        } else {
          out = in;
        }
        return true;
      case 4:
        cv::cvtColor(in, out, mono ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGRA2BGR);
        return true;
      default:
        break;
    }
  }
  error = "unsupported pixel type " + cv::typeToString(in.type()) + " (need 8-bit grey, BGR or BGRA)";
  return false;
}

bool StereoInput::reopenIfClosed(Backoff& backoff, std::string& error) {
  if (isOpen()) return true;
  if (!sleepFor(backoff.delay())) {
    error = "interrupted";
    return false;
  }
  if (!open(error)) {
    backoff.failed();
    error += "; retrying in " + formatSeconds(backoff.delay());
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------------------------
// StereoInput

std::vector<std::string> StereoInput::takeWarnings() {
  std::vector<std::string> out;
  out.swap(warnings_);
  return out;
}

bool StereoInput::sleepFor(double seconds) const {
  // Short slices so interrupt() from the destructor ends a long backoff or a slow replay rate promptly.
  const double end = steadyClockSeconds() + seconds;
  while (!interrupted_) {
    const double left = end - steadyClockSeconds();
    if (left <= 0) return true;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left, 0.05)));
  }
  return false;
}

// ---------------------------------------------------------------------------------------------------------------
// Backoff

Backoff::Backoff(double initial_s, double max_s) : initial_(initial_s), max_(max_s) {
  if (!(initial_s > 0) || !(max_s >= initial_s) || !std::isfinite(max_s)) {
    throw std::invalid_argument("Backoff needs 0 < initial <= max < inf");
  }
}

double Backoff::delay() const {
  if (failures_ == 0) return 0.0;
  // 2^(failures-1) overflows nothing here: the exponent is capped well before the double range matters.
  return std::min(max_, initial_ * std::ldexp(1.0, std::min(failures_ - 1, 30)));
}

// ---------------------------------------------------------------------------------------------------------------
// FramePairer

FramePairer::FramePairer(double tolerance_s, std::size_t max_pending)
    : tolerance_(tolerance_s), max_pending_(max_pending) {
  if (!(tolerance_s >= 0) || !std::isfinite(tolerance_s)) {
    throw std::invalid_argument("FramePairer tolerance must be finite and >= 0");
  }
  if (max_pending < 1) throw std::invalid_argument("FramePairer max_pending must be >= 1");
}

void FramePairer::add(std::deque<Stamped>& queue, std::uint64_t& unmatched, const cv::Mat& image, double stamp) {
  if (!queue.empty() && stamp < queue.back().stamp) {
    // Time went backwards: the camera restarted; what is queued belongs to the old stream.
    unmatched += queue.size();
    queue.clear();
  }
  queue.push_back({image, stamp});
  while (queue.size() > max_pending_) {
    queue.pop_front();
    ++unmatched;
  }
}

void FramePairer::addLeft(const cv::Mat& image, double stamp) { add(left_, unmatched_left_, image, stamp); }

void FramePairer::addRight(const cv::Mat& image, double stamp) { add(right_, unmatched_right_, image, stamp); }

bool FramePairer::pop(StereoFrame& frame) {
  while (!left_.empty() && !right_.empty()) {
    const Stamped& l = left_.front();
    const Stamped& r = right_.front();
    const double d = l.stamp - r.stamp;
    if (d < -tolerance_) {
      // Every later right frame is later still: this left frame has no partner.
      left_.pop_front();
      ++unmatched_left_;
      continue;
    }
    if (d > tolerance_) {
      right_.pop_front();
      ++unmatched_right_;
      continue;
    }
    if (left_.size() > 1 && std::abs(left_[1].stamp - r.stamp) < std::abs(d)) {
      left_.pop_front();
      ++unmatched_left_;
      continue;
    }
    if (right_.size() > 1 && std::abs(l.stamp - right_[1].stamp) < std::abs(d)) {
      right_.pop_front();
      ++unmatched_right_;
      continue;
    }
    frame.left = l.image;
    frame.right = r.image;
    frame.stamp = 0.5 * (l.stamp + r.stamp);
    frame.skew = std::abs(d);
    frame.sequence = pairs_++;
    left_.pop_front();
    right_.pop_front();
    return true;
  }
  return false;
}

void FramePairer::clear() {
  left_.clear();
  right_.clear();
}

// ---------------------------------------------------------------------------------------------------------------
// V4l2PairInput

namespace {
const V4l2PairConfig& checked(const V4l2PairConfig& c) {
  if (!(c.fps > 0) || !std::isfinite(c.fps)) throw std::invalid_argument("V4L2 fps must be positive");
  if (c.width < 0 || c.height < 0) throw std::invalid_argument("V4L2 width/height must be >= 0");
  if (!c.fourcc.empty() && c.fourcc.size() != 4) {
    throw std::invalid_argument("V4L2 FOURCC must be empty or 4 characters, not '" + c.fourcc + "'");
  }
  if (c.left_device.empty() || c.right_device.empty()) throw std::invalid_argument("V4L2 device paths are empty");
  return c;
}

// Half a frame period is the widest tolerance that still gives every frame at most one partner.
double effectiveTolerance(const V4l2PairConfig& c) {
  return c.pair_tolerance_s >= 0 ? c.pair_tolerance_s : 0.5 / c.fps;
}
}  // namespace

V4l2PairInput::V4l2PairInput(const V4l2PairConfig& config)
    : config_(checked(config)),
      pairer_(effectiveTolerance(config_)),
      backoff_(config_.backoff_initial_s, config_.backoff_max_s) {}

V4l2PairInput::~V4l2PairInput() { release(); }

std::string V4l2PairInput::description() const {
  char buf[64];
  std::snprintf(buf, sizeof(buf), " %g Hz, pair tolerance %.1f ms", config_.fps, 1e3 * pairer_.tolerance());
  const std::string size =
      (config_.width > 0 && config_.height > 0) ? sizeString({config_.width, config_.height}) : "driver-default size";
  return "V4L2 " + config_.left_device + " + " + config_.right_device + " " + size + " " +
         (config_.fourcc.empty() ? "driver-default format" : config_.fourcc) + buf;
}

void V4l2PairInput::release() {
  left_.release();
  right_.release();
  pairer_.clear();
  open_ = false;
}

void V4l2PairInput::close() {
  release();
  backoff_.reset();
}

bool V4l2PairInput::openDevice(cv::VideoCapture& capture, const std::string& side, const std::string& device,
                               cv::Size& size, std::string& error) {
  struct stat st;
  if (::stat(device.c_str(), &st) != 0) {
    error = side + " camera device '" + device + "' does not exist (" + std::strerror(errno) + "): not plugged in?";
    return false;
  }
  if (!S_ISCHR(st.st_mode)) {
    error = side + " camera '" + device + "' is not a character device, so not a V4L2 camera";
    return false;
  }
  if (::access(device.c_str(), R_OK | W_OK) != 0) {
    error = side + " camera '" + device + "': no read/write permission (is the user in group 'video'?)";
    return false;
  }
  if (!capture.open(device, cv::CAP_V4L2)) {
    error = side + " camera '" + device +
            "' cannot be opened with V4L2 (busy in another program, or not a capture "
            "device; OpenCV's log says more with OPENCV_LOG_LEVEL=DEBUG)";
    return false;
  }
  // Format first, then size, then rate: OpenCV's V4L2 backend restarts the stream on each, and the rates a UVC
  // camera offers depend on the format and size.
  if (!config_.fourcc.empty()) {
    const int code =
        cv::VideoWriter::fourcc(config_.fourcc[0], config_.fourcc[1], config_.fourcc[2], config_.fourcc[3]);
    capture.set(cv::CAP_PROP_FOURCC, code);
  }
  if (config_.width > 0) capture.set(cv::CAP_PROP_FRAME_WIDTH, config_.width);
  if (config_.height > 0) capture.set(cv::CAP_PROP_FRAME_HEIGHT, config_.height);
  capture.set(cv::CAP_PROP_FPS, config_.fps);
  // V4L2_CID_EXPOSURE_AUTO menu: 1 = manual, 3 = aperture priority (what UVC cameras call auto). Set explicitly both
  // ways because V4L2 controls persist across opens: a previous manual run would otherwise stick.
  if (config_.exposure_ms < 0) {
    if (!capture.set(cv::CAP_PROP_AUTO_EXPOSURE, 3)) warn(side + " camera '" + device + "' refused auto exposure");
  } else {
    // V4L2_CID_EXPOSURE_ABSOLUTE is in units of 100 us.
    if (!capture.set(cv::CAP_PROP_AUTO_EXPOSURE, 1) || !capture.set(cv::CAP_PROP_EXPOSURE, config_.exposure_ms * 10)) {
      warn(side + " camera '" + device + "' refused manual exposure of " + std::to_string(config_.exposure_ms) +
           " ms; the two cameras may now expose differently");
    }
  }
  const cv::Size actual(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)),
                        static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)));
  const std::string actual_fourcc = fourccString(static_cast<int>(capture.get(cv::CAP_PROP_FOURCC)));
  if ((config_.width > 0 && actual.width != config_.width) || (config_.height > 0 && actual.height != config_.height)) {
    error = side + " camera '" + device + "' does not offer " + sizeString({config_.width, config_.height}) + " in " +
            (config_.fourcc.empty() ? actual_fourcc : config_.fourcc) + " (the driver chose " + sizeString(actual) +
            "); pick a mode `v4l2-ctl --list-formats-ext` lists";
    capture.release();
    return false;
  }
  if (!config_.fourcc.empty() && actual_fourcc != config_.fourcc) {
    warn(side + " camera '" + device + "' does not offer " + config_.fourcc + "; it streams " + actual_fourcc);
  }
  const double fps = capture.get(cv::CAP_PROP_FPS);
  if (fps > 0 && std::abs(fps - config_.fps) > 0.01 * config_.fps) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), " runs at %.2f Hz, not the requested %.2f Hz", fps, config_.fps);
    warn(side + " camera '" + device + "'" + buf);
  }
  size = actual;
  return true;
}

bool V4l2PairInput::open(std::string& error) {
  release();
  cv::Size ls, rs;
  if (!openDevice(left_, "left", config_.left_device, ls, error) ||
      !openDevice(right_, "right", config_.right_device, rs, error)) {
    release();
    return false;
  }
  if (ls != rs) {
    error = "left camera '" + config_.left_device + "' delivers " + sizeString(ls) + " but right camera '" +
            config_.right_device + "' delivers " + sizeString(rs) + "; configure a size both offer";
    release();
    return false;
  }
  left_size_ = ls;
  right_size_ = rs;
  open_ = true;
  if (backoff_.failures() > 0) ++stats_.reopens;
  return true;
}

GrabStatus V4l2PairInput::lost(const std::string& side, const std::string& device, std::string& error) {
  release();
  backoff_.failed();
  error = side + " camera '" + device + "' stopped delivering frames (" +
          (pathExists(device) ? "stream stalled or device error" : "device gone: unplugged?") + "); reopening in " +
          formatSeconds(backoff_.delay());
  return GrabStatus::kError;
}

GrabStatus V4l2PairInput::grab(StereoFrame& frame, std::string& error) {
  if (!reopenIfClosed(backoff_, error)) return GrabStatus::kError;
  // Enough frames to fill both pairer queues and drain them again; beyond that the cameras are not pairable.
  const int attempts = 10;
  double last_left = 0, last_right = 0;
  for (int i = 0; i < attempts; ++i) {
    if (interrupted()) {
      error = "interrupted";
      return GrabStatus::kError;
    }
    // Only the side without a waiting frame is read, so a camera that runs a frame ahead is caught up with instead
    // of both being read in lockstep and never pairing.
    const bool need_left = pairer_.pendingLeft() == 0;
    const bool need_right = pairer_.pendingRight() == 0;
    if (need_left && !left_.grab()) return lost("left", config_.left_device, error);
    const double left_dequeued = steadyClockSeconds();
    if (need_right && !right_.grab()) return lost("right", config_.right_device, error);
    const double right_dequeued = steadyClockSeconds();

    std::string bad;
    auto take = [&](cv::VideoCapture& cap, const std::string& side, const std::string& device, const cv::Size& size,
                    double dequeued, bool is_left) {
      cv::Mat raw, out;
      std::string why;
      if (!cap.retrieve(raw) || raw.empty()) {
        why = side + " camera '" + device + "' delivered an undecodable frame (corrupt MJPG on a busy USB bus?)";
      } else if (raw.size() != size) {
        why = side + " camera '" + device + "' delivered " + sizeString(raw.size()) + " instead of the negotiated " +
              sizeString(size);
      } else if (!convertToEncoding(raw, config_.encoding, out, why)) {
        why = side + " camera '" + device + "': " + why;
      }
      if (!why.empty()) {
        ++stats_.bad_frames;
        if (bad.empty()) bad = why;
        return;
      }
      const double driver = cap.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
      const double stamp = plausibleStamp(driver, steadyClockSeconds()) ? driver : dequeued;
      if (is_left) {
        last_left = stamp;
        pairer_.addLeft(out, stamp);
      } else {
        last_right = stamp;
        pairer_.addRight(out, stamp);
      }
    };
    if (need_left) take(left_, "left", config_.left_device, left_size_, left_dequeued, true);
    if (need_right) take(right_, "right", config_.right_device, right_size_, right_dequeued, false);
    stats_.unmatched_left = pairer_.unmatchedLeft();
    stats_.unmatched_right = pairer_.unmatchedRight();
    if (!bad.empty()) {
      error = bad;
      return GrabStatus::kError;
    }
    if (pairer_.pop(frame)) {
      stats_.unmatched_left = pairer_.unmatchedLeft();
      stats_.unmatched_right = pairer_.unmatchedRight();
      ++stats_.pairs;
      backoff_.reset();
      return GrabStatus::kOk;
    }
  }
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "no left/right pair within %.1f ms in %d frames (last left-right difference %.1f ms): are both "
                "cameras streaming at %g Hz?",
                1e3 * pairer_.tolerance(), attempts, 1e3 * (last_left - last_right), config_.fps);
  error = buf;
  return GrabStatus::kError;
}

// ---------------------------------------------------------------------------------------------------------------
// ReplayInput

ReplayInput::ReplayInput(const ReplayConfig& config)
    : config_(config), backoff_(config.backoff_initial_s, config.backoff_max_s) {
  if (!(config_.rate_hz > 0) || !std::isfinite(config_.rate_hz)) {
    throw std::invalid_argument("replay rate must be positive");
  }
}

bool ReplayInput::validPattern(const std::string& pattern, std::string& error) {
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && std::strchr("-+ #0", pattern[j]) != nullptr) ++j;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    if (j < pattern.size() && pattern[j] == '.') {
      ++j;
      while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    }
    if (j >= pattern.size() || std::strchr("diu", pattern[j]) == nullptr) {
      error = "pattern '" + pattern + "' has an unsupported conversion at position " + std::to_string(i) +
              " (only one integer conversion such as %04d is allowed; write %% for a literal %)";
      return false;
    }
    ++conversions;
    i = j;
  }
  if (conversions != 1) {
    error = "pattern '" + pattern + "' needs exactly one integer conversion such as %04d, it has " +
            std::to_string(conversions);
    return false;
  }
  return true;
}

bool ReplayInput::naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])), db = std::isdigit(static_cast<unsigned char>(b[j]));
    if (da && db) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      // Compare by value without overflow: strip leading zeros, then longer means larger.
      std::size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) return ie - is < je - js;
      const int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) return c < 0;
      if (ie - i != je - j) return ie - i < je - j;  // "01" after "1": fewer leading zeros first, deterministic
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

bool ReplayInput::classify(const std::string& side, Source& source, std::string& error) const {
  source.paths.clear();
  if (source.spec.empty()) {
    error = side + " replay source is empty (give a pattern like " + side + "_%04d.png, a directory or a video file)";
    return false;
  }
  std::error_code ec;
  if (source.spec.find('%') != std::string::npos) {
    source.kind = Kind::kPattern;
    if (!validPattern(source.spec, error)) {
      error = side + " replay " + error;
      return false;
    }
    return true;
  }
  if (fs::is_directory(source.spec, ec)) {
    source.kind = Kind::kDirectory;
    for (const fs::directory_entry& e : fs::directory_iterator(source.spec, ec)) {
      if (e.is_regular_file(ec) && isImageFile(e.path())) source.paths.push_back(e.path().string());
    }
    if (ec) {
      error = side + " replay directory '" + source.spec + "' cannot be listed: " + ec.message();
      return false;
    }
    std::sort(source.paths.begin(), source.paths.end(), naturalLess);
    if (source.paths.empty()) {
      error = side + " replay directory '" + source.spec + "' holds no image files (.png, .jpg, .bmp, .pgm, .tif)";
      return false;
    }
    return true;
  }
  if (fs::is_regular_file(source.spec, ec)) {
    source.kind = Kind::kVideo;
    return true;
  }
  error = side + " replay source '" + source.spec + "' does not exist (expected a printf pattern such as " + side +
          "_%04d.png, a directory or a video file)";
  return false;
}

bool ReplayInput::openVideo(const std::string& side, Source& source, std::string& error) const {
  source.video.release();
  if (!source.video.open(source.spec) || !source.video.isOpened()) {
    error = side + " replay video '" + source.spec + "' cannot be opened (not a video any OpenCV backend decodes)";
    return false;
  }
  return true;
}

long ReplayInput::frameCount() const {
  if (!open_ || left_.kind == Kind::kVideo || right_.kind == Kind::kVideo) return -1;
  return static_cast<long>(std::min(left_.paths.size(), right_.paths.size()));
}

std::string ReplayInput::description() const {
  char buf[48];
  std::snprintf(buf, sizeof(buf), " at %g Hz%s", config_.rate_hz, config_.loop ? ", looping" : "");
  return "replay " + config_.left_source + " + " + config_.right_source + buf;
}

void ReplayInput::release() {
  left_.video.release();
  right_.video.release();
  left_.paths.clear();
  right_.paths.clear();
  open_ = false;
}

void ReplayInput::close() {
  release();
  backoff_.reset();
}

bool ReplayInput::open(std::string& error) {
  release();
  left_.spec = config_.left_source;
  right_.spec = config_.right_source;
  if (!classify("left", left_, error) || !classify("right", right_, error)) {
    release();
    return false;
  }
  const bool lp = left_.kind == Kind::kPattern, rp = right_.kind == Kind::kPattern;
  if (lp || rp) {
    auto exists = [&](const Source& s, int i) {
      return s.kind == Kind::kPattern && pathExists(formatPattern(s.spec, i));
    };
    int start = config_.start_index;
    if (start < 0) start = (exists(left_, 0) || exists(right_, 0)) ? 0 : 1;
    // A pattern sequence runs while a file exists on a pattern side (both, when both are patterns): a file missing
    // on one side then shows up as a per-frame error instead of silently shortening the recording.
    for (int i = start; exists(left_, i) || exists(right_, i); ++i) {
      if (lp) left_.paths.push_back(formatPattern(left_.spec, i));
      if (rp) right_.paths.push_back(formatPattern(right_.spec, i));
    }
    if ((lp && left_.paths.empty()) || (rp && right_.paths.empty())) {
      error = "no replay files match " + std::string(lp ? "left pattern '" + left_.spec + "'" : "") +
              (lp && rp ? " or " : "") + (rp ? "right pattern '" + right_.spec + "'" : "") + " from index " +
              std::to_string(start);
      release();
      return false;
    }
  }
  if (left_.kind != Kind::kVideo && right_.kind != Kind::kVideo && left_.paths.size() != right_.paths.size()) {
    error = "replay left has " + std::to_string(left_.paths.size()) + " frames but right has " +
            std::to_string(right_.paths.size()) + "; frames pair by position, so the counts must match";
    release();
    return false;
  }
  if ((left_.kind == Kind::kVideo && !openVideo("left", left_, error)) ||
      (right_.kind == Kind::kVideo && !openVideo("right", right_, error))) {
    release();
    return false;
  }
  index_ = 0;
  sequence_ = 0;
  ended_ = false;
  start_time_ = steadyClockSeconds();
  next_due_ = start_time_;
  open_ = true;
  if (backoff_.failures() > 0) ++stats_.reopens;
  backoff_.reset();
  return true;
}

bool ReplayInput::endReached() const {
  if (left_.kind != Kind::kVideo && index_ >= left_.paths.size()) return true;
  return right_.kind != Kind::kVideo && index_ >= right_.paths.size();
}

bool ReplayInput::rewind(std::string& error) {
  index_ = 0;
  if ((left_.kind == Kind::kVideo && !openVideo("left", left_, error)) ||
      (right_.kind == Kind::kVideo && !openVideo("right", right_, error))) {
    release();
    return false;
  }
  return true;
}

std::string ReplayInput::frameName(const Source& source, std::size_t index) {
  if (source.kind == Kind::kVideo) return "'" + source.spec + "' frame " + std::to_string(index);
  return "'" + source.paths[index] + "'";
}

ReplayInput::ReadResult ReplayInput::read(const std::string& side, Source& source, std::size_t index, cv::Mat& image,
                                          std::string& error) const {
  cv::Mat raw;
  if (source.kind == Kind::kVideo) {
    if (!source.video.read(raw) || raw.empty()) return ReadResult::kEnd;
  } else {
    const std::string& path = source.paths[index];
    if (!pathExists(path)) {
      error = side + " image '" + path + "' is missing";
      return ReadResult::kBad;
    }
    raw = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (raw.empty()) {
      error = side + " image '" + path + "' cannot be decoded (corrupt or not an image)";
      return ReadResult::kBad;
    }
  }
  std::string why;
  if (!convertToEncoding(raw, config_.encoding, image, why)) {
    error = side + " image " + frameName(source, index) + ": " + why;
    return ReadResult::kBad;
  }
  return ReadResult::kOk;
}

GrabStatus ReplayInput::grab(StereoFrame& frame, std::string& error) {
  if (!reopenIfClosed(backoff_, error)) return GrabStatus::kError;
  if (ended_) {
    error = "replay finished";
    return GrabStatus::kEndOfStream;
  }
  if (endReached()) {
    if (!config_.loop) {
      ended_ = true;
      error = "replay finished";
      return GrabStatus::kEndOfStream;
    }
    if (!rewind(error)) return GrabStatus::kError;
  }
  cv::Mat l, r;
  std::string lerr, rerr;
  // Both sides are always read so two videos stay in step even when one frame is bad.
  ReadResult lr = read("left", left_, index_, l, lerr);
  ReadResult rr = read("right", right_, index_, r, rerr);
  if (lr == ReadResult::kEnd || rr == ReadResult::kEnd) {
    // Only videos end this way; the shorter one sets the loop length so the pair stays in step.
    if (index_ == 0) {
      error = "replay video '" + (lr == ReadResult::kEnd ? left_.spec : right_.spec) + "' has no readable frames";
      release();
      backoff_.failed();
      return GrabStatus::kError;
    }
    if (!config_.loop) {
      ended_ = true;
      error = "replay finished";
      return GrabStatus::kEndOfStream;
    }
    if (!rewind(error)) return GrabStatus::kError;
    lerr.clear();
    rerr.clear();
    lr = read("left", left_, index_, l, lerr);
    rr = read("right", right_, index_, r, rerr);
    if (lr == ReadResult::kEnd || rr == ReadResult::kEnd) {
      error = "replay video '" + (lr == ReadResult::kEnd ? left_.spec : right_.spec) + "' has no readable frames";
      release();
      backoff_.failed();
      return GrabStatus::kError;
    }
  }
  const std::size_t index = index_++;

  // Every frame, good or bad, takes its slot of the configured rate; after an idle spell (nobody grabbing) the
  // schedule restarts from now instead of bursting to catch up.
  const double period = 1.0 / config_.rate_hz;
  double due = next_due_;
  if (config_.realtime) {
    const double now = steadyClockSeconds();
    due = std::max(next_due_, now);
    if (!sleepFor(due - now)) {
      error = "interrupted";
      return GrabStatus::kError;
    }
  }
  next_due_ = due + period;

  if (lr == ReadResult::kBad || rr == ReadResult::kBad) {
    ++stats_.bad_frames;
    error = lr == ReadResult::kBad ? lerr : rerr;
    if (lr == ReadResult::kBad && rr == ReadResult::kBad) error += "; " + rerr;
    return GrabStatus::kError;
  }
  if (l.size() != r.size()) {
    ++stats_.bad_frames;
    error = "left/right size mismatch: left " + frameName(left_, index) + " is " + sizeString(l.size()) + ", right " +
            frameName(right_, index) + " is " + sizeString(r.size());
    return GrabStatus::kError;
  }
  frame.left = l;
  frame.right = r;
  frame.stamp = due;
  frame.skew = 0.0;
  frame.sequence = sequence_++;
  ++stats_.pairs;
  return GrabStatus::kOk;
}

}  // namespace gripper_stereo_driver
