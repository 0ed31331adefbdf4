// aerial_volume.glsl -- the aerial-perspective volume: the in-scattering and
// transmittance (linear sRGB) between the camera and points at a set of
// distances along the view rays of a coarse grid over the image (froxels,
// Hillaire 2020's idea), built when the view or what it sees changes, so that
// the composite is a lookup per pixel instead of a march. Rules of the shared
// source: see geometry.glsl.
//
// The volume is width x height x depth texels: texel (i, j) stands for the view
// ray through image position ((i + 0.5) / width, (j + 0.5) / height) of the
// camera's image (rows from the bottom, as gl_FragCoord counts them), and slice
// k for the distance d_k = d_0 (d_last / d_0)^(k / (depth - 1)) along it
// (ViewParameters::aerial_volume: x depth, y d_0, z d_last, in m). Slices in
// geometric progression keep the interpolation error the same at every
// distance: a point between slices interpolates linearly in ln d, where the
// in-scattering and the transmittance of a uniform medium, 1 - exp(-sigma d)
// and exp(-sigma d), have a second derivative of at most 0.25 in units of their
// range, so that the error is at most (ln ratio)^2 / 32 of it (0.6% at the
// default's ratio of 1.55). Nearer than d_0, which the renderer puts where the
// densest medium's optical depth is 0.01, the in-scattering and the opacity
// 1 - T grow from 0 in proportion to the distance (their first-order
// behaviour, off by at most half that optical depth, 0.5%); beyond d_last they
// take its values.
#ifndef ATMOSPHERE_AERIAL_VOLUME_GLSL
#define ATMOSPHERE_AERIAL_VOLUME_GLSL

#include "params.glsl"

// The distance (m) of slice k of `volume` (ViewParameters::aerial_volume).
float get_aerial_volume_slice_distance(vec4 volume, int k) {
  return volume.y * pow(volume.z / volume.y, float(k) / (volume.x - 1.0f));
}

// Where a point at `distance` (m) is looked up: the texture coordinate along
// the slices (clamped to the first and last) and the fraction of d_0 it is at
// (1 from d_0 on).
void get_aerial_volume_lookup(vec4 volume, float distance, OUT(float) slice_coordinate,
                              OUT(float) near_fraction) {
  float d = max(distance, volume.y);
  float slice = (volume.x - 1.0f) * log(d / volume.y) / log(volume.z / volume.y);
  slice_coordinate = (min(slice, volume.x - 1.0f) + 0.5f) / volume.x;
  near_fraction = clamp(distance / volume.y, 0.0f, 1.0f);
}

#endif  // ATMOSPHERE_AERIAL_VOLUME_GLSL
