#pragma once
// A texture a draw binds, described (not made): the renderer or a CPU
// reference makes it.

#include <cstddef>
#include <string>

namespace prism::runtime {

struct TextureSource {
  enum class Kind { File, Default, Falloff, DefaultSpotCookie, LightCookie2D, LightCookieCube, ReflectionProbe };
  Kind kind = Kind::Default;
  std::string name;  // file path, default name ("white", ...), or the light's cookie path
  size_t light = 0;  // for light cookies: index into Scene::lights
  bool repeat = true;
};

}  // namespace prism::runtime
