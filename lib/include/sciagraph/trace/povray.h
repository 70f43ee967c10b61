// trace/povray.h — the ray tracer's scene as a POV-Ray 3.7 scene (SDL) and its .ini, for the
// comparison benchmark (bench/trace.sh) and for checking pictures against an independent tracer.
//
// Input: the scene, the exact camera and the ray tracer's options (trace/tracer.h TraceOptions).
// Output: `pov_path` (the SDL, `#version 3.7`, assumed_gamma 1: every colour is linear light as in
// the scene) and next to it the same name with `.ini` (Width, Height, Antialias…, Version=3.7,
// PNG output with sRGB file gamma, the same name with `.png`). What is written:
//  * Faces as one mesh2 per mesh (vertex_vectors, texture_list, face_indices; coordinates printed
//    with 17 significant digits; POV-Ray keeps mesh vertices in single precision): the triangles
//    of trace/accel.h make_geometry, the ray tracer's own (convex faces fanned, the others
//    Face::triangles; the tessellations of algebraic surfaces, Mesh::surface ≥ 0, left out — the
//    surface itself is written). A closed mesh gets an inside_vector (POV
//    refracts only through objects with an inside).
//  * Algebraic surfaces: a "sphere" preset as `sphere` (centre and radius read back from its
//    terms), every other one as `poly { n, <c…> } sturm` with the coefficients in POV-Ray's order
//    (pov_poly_order), clipped_by (and bounded_by) what the tracer traces of them: their bound
//    (box or sphere), else the scene's box (of the faces and the surfaces' own bounds; [−1, 1]³
//    when empty), as trace/tracer.cpp gives SurfaceSet.
//  * Materials as textures: pigment rgbt <C, kp> (transmit: POV's non-filtering transparency),
//    finish ambient kt·It, diffuse kr, phong kz phong_size m, the local terms scaled by (1 − μ)
//    (POV adds reflection on top of them; the lecture's tree mixes (1 − μ)·I0 + μ·I_r), phong also
//    by (1 − kp) (POV does not fade highlights with transmit, the tracer's (1 − kp)·I0 does);
//    reflection { (1 − kp)·μ, (1 − kp)·μ + kp fresnel on } for a refracting material (ior ≠ 1: POV's
//    Fresnel blend min + (max − min)·F gives the tree's (1 − kp)·μ + kp·F) with conserve_energy,
//    else reflection (1 − kp)·μ; interior ior r. A planar checker colour texture becomes POV's
//    checker (point-sampled: the tracer's is box-filtered). Not exported: other textures,
//    Torrance–Sparrow and k(ψ) (written as Phong), specular_color (POV's highlight is the light's
//    colour), one-sidedness (POV lights both sides of a face).
//  * Lights: a sun as a parallel light_source 100 scene diagonals away toward the sun, pointed at
//    the scene's centre; a point light with fade_power p and fade_distance f, POV's attenuation
//    2 / (1 + (d/f)^p), its colour IZ·C / (2 f^p): Linear (1/(d + d0)): p = 1, f = d0 — exactly
//    1/(d + d0); InverseSquare (1/r²) or d0 = 0: f = 10⁻⁶ of the scene's diagonal, 2f^p/(f^p + d^p)
//    ≈ 2f^p/d^p with relative error (f/d)^p. global_settings: ambient_light 1 (It is folded into
//    each finish), max_trace_level max_depth + 1 (POV counts the primary ray as level 1),
//    adc_bailout min_weight; background the options' sRGB bytes converted to linear.
//  * The camera: POV's perspective ray through pixel (i, j) is direction + x0·right + y0·up with
//    x0 = (i + ½)/W − ½, y0 = ½ − (j + ½)/H (POV 3.7 tracepixel.cpp), which is
//    shade/pixel_camera.h's base + px·ex + py·ey at the pixel centre (px, py) = (i + ½, j + ½)
//    when direction = base + (W/2)·ex + (H/2)·ey, right = W·ex, up = −H·ey. These vectors are
//    written in scene coordinates, no look_at (which would renormalize them): POV's left-handed
//    convention then plays no part — the pixel rays are the tracer's. A parallel camera is POV's
//    orthographic one with those vectors and the location moved back along the view direction by
//    two scene diagonals past the scene (POV's orthographic rays start at the location; the
//    tracer's parallel lines of sight are whole lines).
//  * Supersampling: samples n > 1 as Sampling_Method 1, Antialias_Depth n, Antialias_Threshold 0
//    (every pixel n×n), no jitter; POV places its subsamples on its own grid.
// \throws InputError (file pov_path) when a file cannot be written or the options are invalid.
#pragma once

#include "sciagraph/core/scene.h"
#include "sciagraph/trace/tracer.h"

#include <array>
#include <string>
#include <vector>

namespace sciagraph {
struct Camera;
}

namespace sciagraph::trace {

/// Write `pov_path` and its .ini (see the contract).
void write_povray(const std::string& pov_path, const Scene& scene, const Camera& camera, const TraceOptions& opt);

/// The exponents (i, j, k) of x^i y^j z^k in the order of POV-Ray's `poly { n, <A1, A2, …> }`:
/// descending in i, then j, then k, over i + j + k ≤ n ((n+1)(n+2)(n+3)/6 of them; x⁴, x³y, x³z,
/// x³, x²y², … for n = 4, as POV-Ray's quartic table).
std::vector<std::array<int, 3>> pov_poly_order(int n);

}  // namespace sciagraph::trace
