// The uniform blocks' one field list (shaders/shared/params.glsl): the offset
// GL gives every member of the two std140 blocks equals the offset of the same
// member in the C++ twin that the renderer uploads byte for byte, and the
// blocks' sizes equal the structs'. A struct that broke the rows-of-16-bytes
// rule would differ here (and the renderer would refuse to link the pass).
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "gl/core/gl_api.h"
#include "gl/core/gl_program.h"
#include "gl/core/shader_library.h"
#include "shader_types.h"
#include "support/gpu_support.h"

namespace atmosphere {
namespace {

namespace sh = atmosphere::shader;
using testing::shared_context;

// Offset of a member in bytes: pointer difference on an object.
template <class T, class M>
std::ptrdiff_t offset(const T& object, const M& member) {
  return reinterpret_cast<const char*>(&member) - reinterpret_cast<const char*>(&object);
}

struct Member {
  std::string name;  // GL's name of it
  std::ptrdiff_t offset;
};

void add_profile(std::vector<Member>& m, const std::string& path, std::ptrdiff_t base) {
  const sh::DensityProfile p{};
  m.push_back({path + ".type", base + offset(p, p.type)});
  m.push_back({path + ".scale_height", base + offset(p, p.scale_height)});
  m.push_back({path + ".center", base + offset(p, p.center)});
  m.push_back({path + ".half_width", base + offset(p, p.half_width)});
}

std::vector<Member> atmosphere_members() {
  static const sh::AtmosphereUniforms u{};
  const std::string b = "u_atmosphere.";  // a member of a block without an instance name
  std::vector<Member> m;
  const sh::AtmosphereParameters& a = u.atmosphere;
  m.push_back({b + "atmosphere.bottom_radius", offset(u, a.bottom_radius)});
  m.push_back({b + "atmosphere.top_radius", offset(u, a.top_radius)});
  m.push_back({b + "atmosphere.mie_g", offset(u, a.mie_g)});
  m.push_back({b + "atmosphere.sun_angular_radius", offset(u, a.sun_angular_radius)});
  add_profile(m, b + "atmosphere.rayleigh_density", offset(u, a.rayleigh_density));
  add_profile(m, b + "atmosphere.mie_density", offset(u, a.mie_density));
  add_profile(m, b + "atmosphere.ozone_density", offset(u, a.ozone_density));
  m.push_back({b + "atmosphere.mie_phase_model", offset(u, a.mie_phase_model)});
  m.push_back({b + "atmosphere.transmittance_width", offset(u, a.transmittance_width)});
  m.push_back({b + "atmosphere.transmittance_height", offset(u, a.transmittance_height)});
  m.push_back({b + "atmosphere.band_count", offset(u, a.band_count)});
  m.push_back({b + "atmosphere.multiple_scattering_width", offset(u, a.multiple_scattering_width)});
  m.push_back(
      {b + "atmosphere.multiple_scattering_height", offset(u, a.multiple_scattering_height)});
  const sh::FogParameters& f = u.fog;
  m.push_back({b + "fog.mode", offset(u, f.mode)});
  m.push_back({b + "fog.distance", offset(u, f.distance)});
  m.push_back({b + "fog.start", offset(u, f.start)});
  m.push_back({b + "fog.end", offset(u, f.end)});
  m.push_back({b + "fog.density", offset(u, f.density)});
  m.push_back({b + "fog.g", offset(u, f.g)});
  m.push_back({b + "fog.start_distance", offset(u, f.start_distance)});
  m.push_back({b + "fog.cutoff_column", offset(u, f.cutoff_column)});
  m.push_back({b + "fog.max_extinction", offset(u, f.max_extinction)});
  add_profile(m, b + "fog.profile", offset(u, f.profile));
  m.push_back({b + "fog.colour", offset(u, f.colour)});
  for (int k : {0, 1, sh::kMaxBands - 1}) {
    const std::string band = b + "bands[" + std::to_string(k) + "].";
    const sh::AtmosphereBand& x = u.bands[k];
    m.push_back({band + "rayleigh_scattering", offset(u, x.rayleigh_scattering)});
    m.push_back({band + "mie_scattering", offset(u, x.mie_scattering)});
    m.push_back({band + "mie_extinction", offset(u, x.mie_extinction)});
    m.push_back({band + "ozone_absorption", offset(u, x.ozone_absorption)});
    m.push_back({band + "solar_irradiance", offset(u, x.solar_irradiance)});
    m.push_back({band + "ground_albedo", offset(u, x.ground_albedo)});
    m.push_back({band + "fog_extinction", offset(u, x.fog_extinction)});
    m.push_back({band + "fog_scattering", offset(u, x.fog_scattering)});
    m.push_back({band + "fog_ambient_radiance", offset(u, x.fog_ambient_radiance)});
    const std::string colour = b + "colours[" + std::to_string(k) + "].";
    const sh::BandColour& c = u.colours[k];
    m.push_back({colour + "radiance_to_red", offset(u, c.radiance_to_red)});
    m.push_back({colour + "radiance_to_green", offset(u, c.radiance_to_green)});
    m.push_back({colour + "radiance_to_blue", offset(u, c.radiance_to_blue)});
    m.push_back({colour + "transmittance_to_red", offset(u, c.transmittance_to_red)});
    m.push_back({colour + "transmittance_to_green", offset(u, c.transmittance_to_green)});
    m.push_back({colour + "transmittance_to_blue", offset(u, c.transmittance_to_blue)});
  }
  return m;
}

std::vector<Member> view_members() {
  static const sh::ViewParameters v{};
  const std::string b = "u_view.";
  return {
      {b + "clip_to_view", offset(v, v.clip_to_view)},
      {b + "view_to_world", offset(v, v.view_to_world)},
      {b + "camera", offset(v, v.camera)},
      {b + "sun_direction", offset(v, v.sun_direction)},
      {b + "forward", offset(v, v.forward)},
      {b + "right", offset(v, v.right)},
      {b + "up", offset(v, v.up)},
      {b + "viewport", offset(v, v.viewport)},
      {b + "image", offset(v, v.image)},
      {b + "camera_model", offset(v, v.camera_model)},
      {b + "scene_depth", offset(v, v.scene_depth)},
      {b + "view_samples", offset(v, v.view_samples)},
      {b + "shadow_samples", offset(v, v.shadow_samples)},
      {b + "shadow_march", offset(v, v.shadow_march)},
      {b + "sun_disk", offset(v, v.sun_disk)},
      {b + "ground", offset(v, v.ground)},
      {b + "output_mode", offset(v, v.output_mode)},
      {b + "exposure", offset(v, v.exposure)},
      {b + "metres_per_unit", offset(v, v.metres_per_unit)},
      {b + "near_depth", offset(v, v.near_depth)},
      {b + "far_depth", offset(v, v.far_depth)},
      {b + "aerial_perspective", offset(v, v.aerial_perspective)},
      {b + "sky_view_width", offset(v, v.sky_view_width)},
      {b + "sky_view_height", offset(v, v.sky_view_height)},
      {b + "aerial_volume_slice", offset(v, v.aerial_volume_slice)},
      {b + "multiple_scattering", offset(v, v.multiple_scattering)},
  };
}

TEST(GpuUniformLayout, EveryMemberIsWhereItsCppTwinIs) {
  const gl::GlApi gl = gl::GlApi::load(shared_context().loader()).value();
  // Members of std140 blocks are all active, used or not.
  const gl::ShaderSource vertex{
      "v.glsl", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n", {}, {}};
  const gl::ShaderSource fragment{"layout.frag.glsl",
                                  "#version 330 core\n#include \"uniforms.glsl\"\nout vec4 c;\n"
                                  "void main() { c = vec4(u_atmosphere.atmosphere.bottom_radius + "
                                  "u_view.exposure); }\n",
                                  {},
                                  gl::embedded_shader_files()};
  Result<GLuint> program = gl::build_program(gl, "layout", vertex, fragment);
  ASSERT_TRUE(program.ok()) << program.message();
  for (const auto& [block, size, members] :
       {std::tuple{"AtmosphereBlock", sizeof(sh::AtmosphereUniforms), atmosphere_members()},
        std::tuple{"ViewBlock", sizeof(sh::ViewParameters), view_members()}}) {
    const GLuint index = gl.GetUniformBlockIndex(*program, block);
    ASSERT_NE(index, GL_INVALID_INDEX) << block;
    GLint data_size = 0;
    gl.GetActiveUniformBlockiv(*program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &data_size);
    EXPECT_EQ(static_cast<std::size_t>(data_size), size) << block;
    for (const Member& member : members) {
      const char* name = member.name.c_str();
      GLuint uniform = GL_INVALID_INDEX;
      gl.GetUniformIndices(*program, 1, &name, &uniform);
      ASSERT_NE(uniform, GL_INVALID_INDEX) << member.name;
      GLint gl_offset = -1;
      gl.GetActiveUniformsiv(*program, 1, &uniform, GL_UNIFORM_OFFSET, &gl_offset);
      EXPECT_EQ(gl_offset, member.offset) << member.name;
    }
  }
  gl.DeleteProgram(*program);
}

}  // namespace
}  // namespace atmosphere
