// The RGB mode's colour fit (rgb_weights.h) with its training spectra marched
// on the GPU: the CPU fit (fit_sky_xyz_weights, marched_spectra.h) marches
// its 880 training rays one by one (15.0 ms on one core, bench_gpu_tables);
// here a full-screen pass (shaders/passes/colour_fit.frag.glsl) marches them
// all at once (the whole fit 10.5 ms on llvmpipe on one thread), twice per
// ray:
//  - the full spectrum (SkyColourFitOptions::reference_wavelengths_nm, 12
//    bands) with its CIE XYZ weights as the bands' colour weights: the march's
//    colour sum is then the spectrum's XYZ, in one march;
//  - the fit's wavelengths (one band of at most three) with unit weights: their
//    radiance.
// Both read one transmittance table of their own (MarchedSpectraOptions'
// size, built by TransmittanceTablePass: layer 0 the fit's band, then the full
// spectrum's), as the CPU twin does. The spectra are read back (which waits for
// the GPU), and the fit itself (sky_colour_fit.h, a few 3x3 least-squares
// solves) runs on the CPU, as for the CPU march.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "atmosphere/params.h"
#include "atmosphere/result.h"
#include "atmosphere/rgb_weights.h"
#include "gl/core/gl_api.h"
#include "gl/core/gl_objects.h"
#include "gl/passes/full_screen_pass.h"
#include "gl/passes/transmittance_table_pass.h"
#include "marched_spectra.h"
#include "sky_colour_fit.h"

namespace atmosphere::gl {

class ColourFitPass {
 public:
  // Whether this pass fits weights for `wavelengths_nm`: at most three (one
  // band of samples; the RGB mode's 680, 550, 440 nm), with the full spectrum
  // in at most kMaxBands - 1 bands. Other fits take the CPU's.
  static bool handles(const std::vector<double>& wavelengths_nm,
                      const SkyColourFitOptions& options = {});

  // The training rays' texture, the output and the buffers; programs and the
  // table are made on the first fit. The table is built on `path`.
  static Result<ColourFitPass> create(const GlApi& gl, const PassBindings& bindings, TablePath path,
                                      const SkyColourFitOptions& options = {});

  // The fit for `params` (valid) at `wavelengths_nm` (handles() true). The
  // caller's GL state is restored (renderer.h, "Atmosphere tables"). `built_program`
  // is set when a program was compiled for it.
  Result<SkyColourFit> fit(const AtmosphereParams& params,
                           const std::vector<double>& wavelengths_nm, bool& built_program);

  // The training spectra of the last fit, as read back (for tests: they match
  // the CPU march's, sky_colour_fit.h's order).
  const std::vector<SkyColourTrainingSpectrum>& spectra() const { return spectra_; }
  const std::vector<SkyColourTrainingRay>& rays() const { return rays_; }

 private:
  ColourFitPass() = default;
  struct Programs {
    GlName spectrum;  // the full spectrum's XYZ (1 + its bands)
    GlName samples;   // the fit's wavelengths (1 band)
  };
  Result<const Programs*> programs(bool fog_medium, bool& built_program);

  const GlApi* gl_ = nullptr;
  PassBindings bindings_;
  TablePath path_ = TablePath::kFragment;
  SkyColourFitOptions options_;
  MarchedSpectraOptions march_options_;
  std::vector<SkyColourTrainingRay> rays_;
  // Where each ray's texel is, in row order: the rays without the sun disk
  // first (texels [0, sky_rays_)), then the disk rays.
  std::vector<int> texel_of_ray_;
  int sky_rays_ = 0;
  int disk_rays_ = 0;
  int rows() const;
  double ray_texture_bottom_radius_m_ = -1.0;  // the radius the ray texture was made for
  GlName ray_texture_;
  GlName output_;  // two layers: the XYZ, the samples
  GlName framebuffers_[2];
  GlName atmosphere_buffers_[2];  // the full spectrum's block, the samples' block
  GlName view_buffers_[2];        // the sky rays' view, the disk rays' view
  GlName vertex_array_;
  GlName sampler_;
  std::map<bool, Programs> programs_;  // by fog medium
  std::optional<TransmittanceTablePass> table_;
  std::vector<SkyColourTrainingSpectrum> spectra_;
};

}  // namespace atmosphere::gl
