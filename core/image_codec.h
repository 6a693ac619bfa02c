// The image-file codec behind ReadImage and WriteImage: OpenImageIO, built as its own loadable
// module (campelo_image_io.so) and opened on the first image read or write. Debian's
// OpenImageIO brings about 260 shared libraries (OpenVDB, GDAL, FFmpeg, Qt through OpenCV's
// codecs ...) that take ~130 MB resident and ~0.4 s to map and relocate; linked directly, every
// `campelo` process paid that before main(), even `campelo --version` or a survey table. The
// interface is C++ because both sides are always built together by this project.
#pragma once

#include <memory>
#include <string>

namespace campelo {

struct ImageFileSpec {
  int width = 0, height = 0, channels = 0;
};

class ImageCodec {
 public:
  class Reader {
   public:
    virtual ~Reader() = default;
    virtual const ImageFileSpec& Spec() const = 0;
    // All pixels as floats, interleaved, width × height × channels. false + *error on failure.
    virtual bool ReadFloats(float* pixels, std::string* error) = 0;
  };
  class Writer {
   public:
    virtual ~Writer() = default;
    // Rows [y0, y1): floats when the writer was opened for floats, bytes otherwise.
    virtual bool WriteRows(int y0, int y1, const void* pixels, std::string* error) = 0;
    virtual bool Close(std::string* error) = 0;
    // The errno of the first failed write to the file (a full disk, a read-only mount), 0 when
    // none failed: such a failure is the environment's, not the user's image.
    virtual int SystemError() const { return 0; }
  };

  virtual ~ImageCodec() = default;
  // The header only (nothing is decoded): nullptr + *error when it cannot be read.
  virtual std::unique_ptr<Reader> OpenForReading(const std::string& path,
                                                 std::string* error) const = 0;
  // The format follows the extension of `path`; floats are written as float samples (EXR),
  // otherwise as 8-bit samples.
  virtual std::unique_ptr<Writer> OpenForWriting(const std::string& path, const ImageFileSpec& spec,
                                                 bool floats, std::string* error) const = 0;
};

// The module's codec, loaded once. Throws EnvironmentError naming every place looked in when
// the module is missing (a broken installation, not the user's file).
const ImageCodec& LoadedImageCodec();

}  // namespace campelo

// The module's one entry point.
extern "C" const campelo::ImageCodec* campelo_image_codec();
