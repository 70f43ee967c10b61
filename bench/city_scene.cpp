// A generated city as a scene file, so that the command line can run on it (`sciagraph shadows
// city.json`): one inline mesh per mesh of the generated scene (so closed building parts stay
// closed), vertices as the doubles they were generated from (exact: the generators round to
// multiples of 1/64), and a sun. Faces with holes are refused (scene files carry none).
// Usage: city_scene N [--realistic] [--triangulate] [--one-mesh] [--seed S] [--sun X,Y,Z] -o FILE
#include "sciagraph/core/generate.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

using namespace sciagraph;

int main(int argc, char** argv) {
  int n = 0;
  unsigned seed = 1;
  bool realistic = false, triangulate = false, one_mesh = false;
  Vec3d sun{4, -7, 6};
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--realistic") realistic = true;
    else if (a == "--triangulate") triangulate = true;
    else if (a == "--one-mesh") one_mesh = true;
    else if (a == "--seed" && i + 1 < argc) seed = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (a == "--sun" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%lf,%lf,%lf", &sun[0], &sun[1], &sun[2]) != 3) {
        std::cerr << "city_scene: --sun wants X,Y,Z\n";
        return 2;
      }
    } else if (a == "-o" && i + 1 < argc) out = argv[++i];
    else n = std::atoi(a.c_str());
  }
  if (n <= 0 || out.empty()) {
    std::cerr << "usage: city_scene N [--realistic] [--triangulate] [--one-mesh] [--seed S] [--sun X,Y,Z] -o FILE\n";
    return 2;
  }
  Scene s;
  if (realistic) {
    RealisticCityOptions o;
    o.buildings = n;
    o.seed = seed;
    o.triangulate = triangulate;
    o.one_mesh = one_mesh;
    s = generate_realistic_city(o);
  } else {
    s = generate_city(n, seed);
  }
  std::ofstream f(out);
  if (!f) {
    std::cerr << "city_scene: cannot write " << out << "\n";
    return 1;
  }
  char buf[128];
  auto num = [&](const FT& x) {
    std::snprintf(buf, sizeof buf, "%.17g", nearest_double(x));
    return std::string(buf);
  };
  f << "{\n  \"version\": 1,\n  \"meshes\": [\n";
  for (std::size_t m = 0; m < s.meshes.size(); ++m) {
    const Mesh& M = s.meshes[m];
    f << "    {\"name\": \"" << M.name << "\", \"vertices\": [";
    for (std::size_t v = 0; v < M.vertices.size(); ++v)
      f << (v ? ", " : "") << "[" << num(M.vertices[v].x()) << ", " << num(M.vertices[v].y()) << ", "
        << num(M.vertices[v].z()) << "]";
    f << "],\n     \"faces\": [";
    for (int k = 0; k < M.face_count; ++k) {
      const Face& F = s.faces[static_cast<std::size_t>(M.first_face + k)];
      if (F.has_holes()) {  // scene files carry no inner rings; the generators make none
        std::cerr << "city_scene: face " << M.first_face + k << " has holes, which a scene file cannot carry\n";
        return 1;
      }
      f << (k ? ", " : "") << "[";
      for (std::size_t j = 0; j < F.vidx.size(); ++j) f << (j ? ", " : "") << F.vidx[j];
      f << "]";
    }
    f << "]}" << (m + 1 < s.meshes.size() ? "," : "") << "\n";
  }
  f << "  ],\n  \"lights\": [{\"type\": \"sun\", \"name\": \"sun\", \"direction\": [" << sun[0] << ", " << sun[1]
    << ", " << sun[2] << "]}]\n}\n";
  std::cout << "city_scene: " << s.meshes.size() << " meshes, " << s.faces.size() << " faces; wrote " << out << "\n";
  return 0;
}
