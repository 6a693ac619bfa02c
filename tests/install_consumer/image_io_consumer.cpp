// Built against the installed package: an image written and read back through the image codec
// module, which the package config tells this program where to find (core/module_loader.h).
// Usage: image_io_consumer DIR
#include <campelo/campelo.h>

#include <cmath>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  campelo::Image image(4, 3, 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(i % 256) / 255.0f;
  const std::string path = std::string(argv[1]) + "/consumer.png";
  campelo::WriteImage(image, path);
  const campelo::Image back = campelo::ReadImage(path);
  bool same = back.width == 4 && back.height == 3 && back.channels == 3;
  for (size_t i = 0; same && i < image.pixels.size(); ++i)
    same = std::abs(back.pixels[i] - image.pixels[i]) < 1e-6f;  // 8-bit values survive exactly
  std::printf("image codec from the installed package: %s\n",
              same ? "8-bit round trip exact" : "FAIL");
  return same ? 0 : 1;
}
