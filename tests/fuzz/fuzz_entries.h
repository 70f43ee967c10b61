// fuzz_entries.h — the entry functions of the libFuzzer targets (tests/fuzz/fuzz_*.cpp) and of
// the test suite `fuzz_regressions`, which runs the seed corpora and the regression inputs of
// data/fuzz/ through exactly the same code.
//
// Contract of every entry: any byte string is a valid argument. Bad input is an expected outcome
// (InputError is caught, the entry returns 0); anything else is a bug and leaves the entry: an
// exception other than InputError propagates, and a failed exact invariant throws
// FuzzViolation naming the face, the point and the two answers. The fuzz targets turn both into
// abort() (run_or_abort), so that libFuzzer records the input; sanitizer reports abort by
// themselves. Nothing is tolerant: every check is `==` on exact values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace sciagraph::fuzz {

/// A failed exact invariant (a bug in sciagraph, never bad input).
struct FuzzViolation : std::logic_error {
  using std::logic_error::logic_error;
};

/// Mesh readers: the first byte chooses the format (byte % 4: OBJ, OFF, PLY, STL), the rest is
/// the file, written to /dev/shm (or the temp directory) and read by io::read_mesh, then
/// converted by add_mesh into a Scene. Checks: every face of the scene is planar in its plane
/// (every vertex on Face::plane) and has non-zero chart area.
int fuzz_mesh_one(const std::uint8_t* data, std::size_t size);

/// Scene files: the bytes are JSON text for io::parse_scene (mesh paths relative to the source
/// tree's data/scenes, so the bundled mesh files can be named).
int fuzz_scene_one(const std::uint8_t* data, std::size_t size);

/// The light pass: the bytes are decoded into a small scene (decode_light_pass_scene) on the
/// grid of multiples of 1/2 in [-4, 4]³, so coincidences are frequent; then compute_shadows and
/// the exact invariants: per face exposed_area + hidden_area == area, both equal their polygons'
/// areas, lit ∪ shadow = face and lit ∩ shadow has zero area, a face that is not lit has no lit
/// part; at sampled points (sample_face) exactly one of lit and shadow holds and the map agrees
/// with the exact oracle (oracle_in_shadow); and the map with the fast paths (convex-receiver
/// shortcuts, convex hulls, early cover, as the input chooses) equals the generic one face by
/// face (state and exact areas).
int fuzz_light_pass_one(const std::uint8_t* data, std::size_t size);

/// A readable description of the scene the light-pass fuzzer decodes from `data` (for
/// minimized crashes: what the input means).
std::string describe_light_pass_input(const std::uint8_t* data, std::size_t size);

/// Run an entry; print the message of anything that leaves it and abort() (for libFuzzer).
int run_or_abort(int (*entry)(const std::uint8_t*, std::size_t), const std::uint8_t* data,
                 std::size_t size);

}  // namespace sciagraph::fuzz
