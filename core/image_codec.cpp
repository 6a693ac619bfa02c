// The image codec from its module (core/image_codec.h, core/module_loader.h).
#include "core/image_codec.h"

#include "core/module_loader.h"

namespace campelo {

const ImageCodec& LoadedImageCodec() {
  using Entry = const ImageCodec* (*)();
  static const ImageCodec* const codec =
      reinterpret_cast<Entry>(LoadModuleEntry("campelo_image_io.so", "campelo_image_codec"))();
  return *codec;
}

}  // namespace campelo
