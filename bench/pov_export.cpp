// The POV-Ray export (trace/povray.h) of any input, for bench/trace.sh while `sciagraph trace
// --povray` writes none: the scene's camera (else the "perspective" preset) at the given size, the
// scene's lights plus --sun-angles, the ray tracer's default depth and weight threshold.
// Usage: pov_export INPUT OUT.pov [--width W] [--height H] [--camera PRESET] [--sun-angles AZ,ALT]...
//                   [--depth N] [--min-weight W] [--samples N]
#include "sciagraph/io/load.h"
#include "sciagraph/trace/povray.h"
#include "sciagraph/view/camera.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

using namespace sciagraph;

int main(int argc, char** argv) try {
  if (argc < 3) {
    std::cerr << "usage: pov_export INPUT OUT.pov [--width W] [--height H] [--camera PRESET] "
                 "[--sun-angles AZ,ALT]... [--depth N] [--min-weight W] [--samples N]\n";
    return 2;
  }
  const std::string input = argv[1], out = argv[2];
  int width = 1024, height = 768;
  std::string preset;
  trace::TraceOptions opt;
  io::SceneFile sf = io::load_input(input);
  Scene& scene = sf.scene;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--width") width = std::atoi(v.c_str());
    else if (a == "--height") height = std::atoi(v.c_str());
    else if (a == "--camera") preset = v;
    else if (a == "--depth") opt.max_depth = std::atoi(v.c_str());
    else if (a == "--min-weight") opt.min_weight = std::atof(v.c_str());
    else if (a == "--samples") opt.samples = std::atoi(v.c_str());
    else if (a == "--sun-angles") {
      double az = 0, alt = 0;
      if (std::sscanf(v.c_str(), "%lf,%lf", &az, &alt) != 2) throw InputError("", a, "wants AZ,ALT");
      scene.lights.push_back(sun_from_angles(az, alt, "sun" + std::to_string(scene.lights.size())));
    } else {
      throw InputError("", a, "unknown option");
    }
  }
  CameraSpec spec = !preset.empty() || !scene.camera ? camera_preset(preset.empty() ? "perspective" : preset, scene, width, height)
                                                     : *scene.camera;
  spec.width = width;
  spec.height = height;
  opt.attenuation = sf.shading.attenuation == "inverse-square" ? shade::Attenuation::InverseSquare
                                                                : shade::Attenuation::Linear;
  trace::write_povray(out, scene, make_camera(spec, &scene), opt);
  std::cout << "pov_export: " << scene.faces.size() << " faces, " << scene.surfaces.size() << " surfaces, "
            << scene.lights.size() << " lights, " << width << "x" << height << " -> " << out << "\n";
  return 0;
} catch (const std::exception& e) {
  std::cerr << "pov_export: " << e.what() << "\n";
  return 1;
}
