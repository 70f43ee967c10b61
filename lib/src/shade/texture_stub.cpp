// TEMPORARY stub (not committed): replaced by the textures branch.
#include "sciagraph/shade/texture.h"
namespace sciagraph::shade {
struct Textures::Impl {};
Textures::Textures(const Scene&) : impl_(std::make_unique<Impl>()) {}
Textures::~Textures() = default;
void Textures::apply(const Material&, const TextureQuery&, SurfacePoint&) const {}
FaceUv fit_face_uv(const Face&) { return {}; }
}  // namespace sciagraph::shade
