// PNG output through libpng, written atomically.
#pragma once

#include <string>

#include "render/raster.hpp"

namespace esoc {

void write_png(const std::string& path, const render::Image& image);

}  // namespace esoc
