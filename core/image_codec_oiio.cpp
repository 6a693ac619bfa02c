// campelo_image_io.so: the ImageCodec over OpenImageIO (https://openimageio.readthedocs.io).
// The only file that includes OpenImageIO; see core/image_codec.h for why it is a module.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/image_codec.h"

namespace campelo {
namespace {

// The file under every writer: OpenImageIO's own stdio proxy returns short counts that some
// plugins ignore (a PNG cut at 8 kB on a full disk was called written) and libjpeg ends the
// process on a failed write. This proxy checks every write itself, records the first failure's
// errno and then reports each write as done, so that the plugin finishes normally and the
// caller reads the failure after Close (core/image.cpp).
class CheckedFileProxy final : public OIIO::Filesystem::IOProxy {
 public:
  explicit CheckedFileProxy(const std::string& path) : IOProxy(path, Write) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) errno_ = errno, m_mode = Closed;
  }
  ~CheckedFileProxy() override { close(); }
  const char* proxytype() const override { return "campelo-checked-file"; }
  void close() override {
    if (fd_ >= 0 && ::close(fd_) != 0 && errno_ == 0) errno_ = errno;
    fd_ = -1;
    m_mode = Closed;
  }
  bool seek(int64_t offset) override {
    m_pos = offset;
    return true;
  }
  size_t write(const void* buf, size_t size) override {
    const size_t n = pwrite(buf, size, m_pos);
    m_pos += int64_t(n);
    return n;
  }
  size_t pwrite(const void* buf, size_t size, int64_t offset) override {
    const char* p = static_cast<const char*>(buf);
    size_t left = size;
    while (left > 0 && errno_ == 0 && fd_ >= 0) {
      const ssize_t n = ::pwrite(fd_, p, left, offset);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        errno_ = n < 0 ? errno : ENOSPC;
        break;
      }
      p += n, left -= size_t(n), offset += n;
    }
    end_ = std::max(end_, offset + int64_t(left));
    return size;  // see the class comment: the failure is read after Close
  }
  size_t pread(void* buf, size_t size, int64_t offset) override {
    const ssize_t n = fd_ >= 0 ? ::pread(fd_, buf, size, offset) : -1;
    return n < 0 ? 0 : size_t(n);
  }
  size_t size() const override { return size_t(end_); }
  int failure() const { return errno_; }

 private:
  int fd_ = -1;
  int errno_ = 0;
  int64_t end_ = 0;
};

class OiioReader final : public ImageCodec::Reader {
 public:
  explicit OiioReader(std::unique_ptr<OIIO::ImageInput> in) : in_(std::move(in)) {
    const OIIO::ImageSpec& s = in_->spec();
    spec_ = {s.width, s.height, s.nchannels};
  }
  const ImageFileSpec& Spec() const override { return spec_; }
  bool ReadFloats(float* pixels, std::string* error) override {
    if (!in_->read_image(0, 0, 0, spec_.channels, OIIO::TypeDesc::FLOAT, pixels)) {
      *error = in_->geterror();
      return false;
    }
    in_->close();
    return true;
  }

 private:
  std::unique_ptr<OIIO::ImageInput> in_;
  ImageFileSpec spec_;
};

class OiioWriter final : public ImageCodec::Writer {
 public:
  OiioWriter(std::unique_ptr<CheckedFileProxy> file, std::unique_ptr<OIIO::ImageOutput> out,
             bool floats)
      : file_(std::move(file)),
        out_(std::move(out)),
        type_(floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8) {}
  bool WriteRows(int y0, int y1, const void* pixels, std::string* error) override {
    if (file_->failure()) return Failed(error);
    if (out_->write_scanlines(y0, y1, 0, type_, pixels)) return true;
    *error = out_->geterror();
    return false;
  }
  bool Close(std::string* error) override {
    const bool closed = out_->close();
    file_->close();
    if (file_->failure()) return Failed(error);
    if (closed) return true;
    *error = out_->geterror();
    return false;
  }
  int SystemError() const override { return file_->failure(); }

 private:
  bool Failed(std::string* error) const {
    *error = std::strerror(file_->failure());
    return false;
  }
  std::unique_ptr<CheckedFileProxy> file_;  // outlives out_ (declared first)
  std::unique_ptr<OIIO::ImageOutput> out_;
  OIIO::TypeDesc type_;
};

class OiioCodec final : public ImageCodec {
 public:
  std::unique_ptr<Reader> OpenForReading(const std::string& path,
                                         std::string* error) const override {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
      *error = OIIO::geterror();
      return nullptr;
    }
    return std::make_unique<OiioReader>(std::move(in));
  }
  std::unique_ptr<Writer> OpenForWriting(const std::string& path, const ImageFileSpec& spec,
                                         bool floats, std::string* error) const override {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
      *error = "OpenImageIO cannot write this format: " + OIIO::geterror();
      return nullptr;
    }
    if (!out->supports("ioproxy")) {
      *error = "OpenImageIO's " + std::string(out->format_name()) +
               " writer cannot write through a checked file";
      return nullptr;
    }
    auto file = std::make_unique<CheckedFileProxy>(path);
    if (file->failure()) {
      *error = std::string("cannot open for writing: ") + std::strerror(file->failure());
      return nullptr;
    }
    if (!out->set_ioproxy(file.get())) {
      *error = "cannot open for writing: " + out->geterror();
      return nullptr;
    }
    const OIIO::ImageSpec oiio_spec(spec.width, spec.height, spec.channels,
                                    floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    if (!out->open(path, oiio_spec)) {
      *error = "cannot open for writing: " + out->geterror();
      return nullptr;
    }
    return std::make_unique<OiioWriter>(std::move(file), std::move(out), floats);
  }
};

}  // namespace
}  // namespace campelo

extern "C" __attribute__((visibility("default"))) const campelo::ImageCodec* campelo_image_codec() {
  static const campelo::OiioCodec codec;
  return &codec;
}
