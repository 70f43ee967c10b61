// core/select.h — faces of a scene chosen by their city attributes or a region: the receivers
// of a study (`--receivers`).
//
// Input: selectors, written `id:ID` (the faces of the mesh named ID — for city models the
// CityObject ID — and of every mesh with ID among its parents, so a Building's id selects its
// BuildingParts), `type:T` (the faces of meshes whose object type is T, literally: on 3DBAG the
// geometry is on the BuildingParts, so `type:Building` matches nothing), `semantic:S` (faces
// whose semantic surface type is S, "RoofSurface", …) and `box:XMIN,YMIN,XMAX,YMAX` (faces whose
// extent in x and y meets the closed box, in scene coordinates — relative to Scene::origin for
// city models; exact comparisons of the exact vertices with the doubles given).
// Output: a mask over Scene::faces. Selectors of one kind are alternatives (any may hold), those
// of different kinds must all hold: `type:BuildingPart,semantic:RoofSurface` is the roofs of
// building parts. A triangulated input face's pieces share their mesh and semantic, so they are
// chosen together (a box is tested per piece).
// Errors (InputError, element = the option and the selector): an unknown kind, a malformed box,
// and a selector that matches no face of the scene (the message lists what the scene has), or
// selectors that together match none.
#pragma once

#include "sciagraph/core/scene.h"

#include <array>
#include <string>
#include <vector>

namespace sciagraph {

struct FaceSelector {
  enum class Kind { Id, Type, Semantic, Box };
  Kind kind = Kind::Id;
  std::string value;            ///< Id, Type, Semantic: the name
  std::array<double, 4> box{};  ///< Box: xmin, ymin, xmax, ymax
  std::string text;             ///< as written, for messages
};

/// Parses comma-separated selectors ("id:a,semantic:RoofSurface,box:0,0,10,10": a box takes the
/// four numbers after it). `option` names the source in messages ("--receivers").
/// \throws InputError on an empty or unknown selector or a malformed box.
std::vector<FaceSelector> parse_face_selectors(const std::string& text, const std::string& option);

/// The faces chosen by `selectors` (1 = chosen), see the contract above.
/// \throws InputError when a selector, or all of them together, match no face.
std::vector<char> select_faces(const Scene& scene, const std::vector<FaceSelector>& selectors,
                               const std::string& option);

}  // namespace sciagraph
