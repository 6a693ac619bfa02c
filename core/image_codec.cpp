// The image codec from its module (core/image_codec.h, core/module_loader.h).
#include "core/image_codec.h"

#include "core/module_loader.h"

namespace campelo {

const ImageCodec& LoadedImageCodec() {
  static const ImageCodec& codec =
      LoadModuleTable<ImageCodec>("campelo_image_io.so", "campelo_image_codec");
  return codec;
}

}  // namespace campelo
