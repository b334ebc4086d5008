#include "gripper_stereo_driver/projector_sync.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace gripper_stereo_driver {

SerialProjectorBackend::SerialProjectorBackend(std::string device, int baud, double timeout)
    : device_(std::move(device)), baud_(baud), timeout_(timeout) {}

SerialProjectorBackend::~SerialProjectorBackend() {
  if (fd_ >= 0) ::close(fd_);
}

bool SerialProjectorBackend::open(std::string& error) {
  speed_t speed;
  switch (baud_) {
    case 9600:
      speed = B9600;
      break;
    case 19200:
      speed = B19200;
      break;
    case 38400:
      speed = B38400;
      break;
    case 57600:
      speed = B57600;
      break;
    case 115200:
      speed = B115200;
      break;
    default:
      error = "unsupported baud rate " + std::to_string(baud_);
      return false;
  }
  fd_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd_ < 0) {
    error = "cannot open " + device_ + ": " + std::strerror(errno);
    return false;
  }
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    error = device_ + " is not a serial line: " + std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  cfmakeraw(&tio);
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  tio.c_cflag |= CLOCAL | CREAD;
  tcsetattr(fd_, TCSANOW, &tio);
  tcflush(fd_, TCIOFLUSH);
  return true;
}

bool SerialProjectorBackend::setMode(ProjectorModeValue mode, std::string& error) {
  if (fd_ < 0 && !open(error)) return false;
  const std::string command = "MODE " + std::to_string(static_cast<int>(mode)) + "\n";
  if (::write(fd_, command.data(), command.size()) != static_cast<ssize_t>(command.size())) {
    error = "write to " + device_ + " failed: " + std::strerror(errno);
    ::close(fd_);
    fd_ = -1;  // reopened on the next call: the board may have been unplugged
    return false;
  }
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd_, POLLIN, 0};
    const int left_ms = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count());
    if (::poll(&p, 1, std::max(left_ms, 1)) <= 0) continue;
    char c;
    while (::read(fd_, &c, 1) == 1) {
      if (c == '\n') {
        if (line.rfind("OK", 0) == 0) return true;
        error = device_ + " answered '" + line + "'";
        return false;
      }
      if (c != '\r') line += c;
    }
  }
  error = "no answer from " + device_ + " within " + std::to_string(timeout_) + " s";
  return false;
}

}  // namespace gripper_stereo_driver
