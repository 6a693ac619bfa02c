// campelo_image_io.so: the ImageCodec over OpenImageIO (https://openimageio.readthedocs.io).
// The only file that includes OpenImageIO; see core/image_codec.h for why it is a module.
#include <OpenImageIO/imageio.h>

#include "core/image_codec.h"

namespace campelo {
namespace {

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
  OiioWriter(std::unique_ptr<OIIO::ImageOutput> out, bool floats)
      : out_(std::move(out)), type_(floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8) {}
  bool WriteRows(int y0, int y1, const void* pixels, std::string* error) override {
    if (out_->write_scanlines(y0, y1, 0, type_, pixels)) return true;
    *error = out_->geterror();
    return false;
  }
  bool Close(std::string* error) override {
    if (out_->close()) return true;
    *error = out_->geterror();
    return false;
  }

 private:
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
    const OIIO::ImageSpec oiio_spec(spec.width, spec.height, spec.channels,
                                    floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    if (!out->open(path, oiio_spec)) {
      *error = "cannot open for writing: " + out->geterror();
      return nullptr;
    }
    return std::make_unique<OiioWriter>(std::move(out), floats);
  }
};

}  // namespace
}  // namespace campelo

extern "C" __attribute__((visibility("default"))) const campelo::ImageCodec* campelo_image_codec() {
  static const campelo::OiioCodec codec;
  return &codec;
}
