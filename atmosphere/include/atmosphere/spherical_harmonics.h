// Spherical harmonics of bands 0-2 (9 coefficients per colour channel) for
// diffuse image-based lighting: the projection of an environment map's radiance,
// its convolution with the clamped cosine into irradiance (Ramamoorthi and
// Hanrahan, "An efficient representation for irradiance environment maps",
// SIGGRAPH 2001), and the irradiance for a surface normal.
//
// Basis: the real, orthonormal spherical harmonics (integral over the sphere of
// Y_i Y_j = delta_ij), with no Condon-Shortley phase, of a unit direction (x, y,
// z), in the order index = l (l + 1) + m:
//   0: Y00  = 0.282095 (1 / (2 sqrt(pi)))
//   1: Y1-1 = 0.488603 y      2: Y10 = 0.488603 z      3: Y11 = 0.488603 x
//   4: Y2-2 = 1.092548 x y    5: Y2-1 = 1.092548 y z   6: Y20 = 0.315392 (3 z^2 - 1)
//   7: Y21  = 1.092548 x z    8: Y22 = 0.546274 (x^2 - y^2)
// The functions take directions in whatever frame the caller uses;
// project_environment_map() says which frame it projects in.
#pragma once

#include <array>
#include <glm/vec3.hpp>

#include "atmosphere/camera.h"
#include "atmosphere/image.h"
#include "atmosphere/result.h"

namespace atmosphere {

constexpr int kShCoefficientCount = 9;

// Nine coefficients, each per linear sRGB channel (r, g, b).
using ShCoefficients = std::array<glm::dvec3, kShCoefficientCount>;

// The basis functions at a unit direction, in the order above.
std::array<double, kShCoefficientCount> sh_basis(const glm::dvec3& direction);

// The band of coefficient k (0, 1 or 2) and the clamped cosine's factor for it:
// A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4.
int sh_band(int k);
double sh_cosine_factor(int band);

// A quadrature over the sphere: each sample adds value * Y_k(direction) *
// solid angle to coefficient k. For radiance L in cd m^-2, the coefficients are
// in cd m^-2 sr.
class ShProjection {
 public:
  void add(const glm::dvec3& unit_direction, double solid_angle_sr, const glm::dvec3& value);
  const ShCoefficients& coefficients() const { return coefficients_; }
  double solid_angle_sr() const { return solid_angle_sr_; }  // the samples' sum (4 pi when whole)

 private:
  ShCoefficients coefficients_{};
  double solid_angle_sr_ = 0.0;
};

// The irradiance's coefficients from the radiance's: band l times A_l. The
// irradiance of a surface with unit normal n is E(n) = integral of L(w) max(0,
// n . w) dw, in cd m^-2 sr = lm m^-2 (lux, for the luminance-like channels); a
// Lambertian surface of albedo rho then reflects radiance rho E / pi.
ShCoefficients sh_irradiance_from_radiance(const ShCoefficients& radiance);

// The sum of c_k Y_k(direction): the irradiance for a normal when `c` is
// irradiance coefficients, the band-limited radiance when it is radiance ones.
glm::dvec3 evaluate_sh(const ShCoefficients& c, const glm::dvec3& unit_direction);

// Which frame an environment map is projected in.
enum class ShFrame {
  kWorld,     // the module's world frame: +z zenith, azimuth from +x toward +y
  kCubeAxes,  // GL's cube axes (environment_map.h): +y zenith; what a GL engine
              // samples its cube map with
};

// The radiance coefficients of an equirect or cubemap camera's image (linear sRGB,
// cd m^-2), each pixel the radiance along its centre's view direction over its
// exact solid angle (pixel_solid_angle); pixels with alpha 0 (a cross's empty
// cells) add nothing. An error for other camera models or a size that does not
// match the camera.
Result<ShCoefficients> project_environment_map(const Image& image, const Camera& camera,
                                               ShFrame frame);

}  // namespace atmosphere
